// Exported MPS and LP files are read and solved by independent solvers (cbc and glpsol binaries)
// to the optimum known for the small case (brute force), including demands >= 2, conflicts and a
// fixed column.
#include <gtest/gtest.h>

#include <regex>

#include "instances/formats/instance_io.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::TempDir;

// Objective printed by `cbc FILE solve quit`, nullopt when cbc reports infeasibility.
std::optional<double> cbc_objective(const std::string& file) {
  const auto r = testing::run_command("cbc '" + file + "' solve quit");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("errors on input"), std::string::npos) << r.out;
  std::smatch m;
  if (std::regex_search(r.out, m, std::regex("Objective value:\\s+([-0-9.eE+]+)")))
    return std::stod(m[1]);
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;
  return std::nullopt;
}

std::optional<double> glpsol_objective(const std::string& file, bool mps, const TempDir& dir) {
  const std::string report = dir.file("glpsol.txt");
  const auto r = testing::run_command(std::string("glpsol ") + (mps ? "--freemps '" : "--lp '") +
                                      file + "' -o '" + report + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string text = testing::read_text(report);
  std::smatch m;
  if (text.find("INTEGER OPTIMAL") != std::string::npos &&
      std::regex_search(text, m, std::regex("Objective:\\s+obj = ([-0-9.eE+]+)")))
    return std::stod(m[1]);
  EXPECT_NE((r.out + text).find("PROBLEM HAS NO"), std::string::npos) << r.out << text;
  return std::nullopt;
}

void expect_solvers_agree(const Instance& in, std::optional<double> expected) {
  TempDir dir;
  write_instance(in, dir.file("m.lp"));
  write_instance(in, dir.file("m.mps"));
  const auto a = cbc_objective(dir.file("m.lp"));
  const auto b = cbc_objective(dir.file("m.mps"));
  const auto c = glpsol_objective(dir.file("m.lp"), false, dir);
  const auto d = glpsol_objective(dir.file("m.mps"), true, dir);
  for (const auto& got : {a, b, c, d}) {
    ASSERT_EQ(got.has_value(), expected.has_value()) << in.name;
    if (expected) {
      EXPECT_NEAR(*got, *expected, 1e-6) << in.name;
    }
  }
}

TEST(ExternalSolvers, SolveTheBundledMultiCoverExportToItsOptimum) {
  const Instance in = read_instance(testing::source_path("tests/data/small-multicover.osvp"));
  expect_solvers_agree(in, 7.0);
}

TEST(ExternalSolvers, AgreeWithBruteForceOnRandomMultiCoverWithConflicts) {
  int infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance in = testing::random_instance(
        seed,
        {.rows = 14, .columns = 12, .density = 0.4, .max_demand = 3, .conflicts = 5, .fixed = 1});
    const auto opt = testing::brute_force_optimum(in);
    infeasible += !opt.has_value();
    expect_solvers_agree(in, opt);
  }
  (void)infeasible;
}

TEST(ExternalSolvers, SolveSteiner9) {
  expect_solvers_agree(read_instance(testing::data_path("benchmarks/steiner/data.9")), 5.0);
}

}  // namespace
}  // namespace osvp
