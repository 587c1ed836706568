// The formulation flags of `osvp solve`, `osvp export` (before and after presolve), --no-presolve
// and `--solver lp-ipopt` on the command line.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "instances/formats/instance_io.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::run_osvp;
using testing::TempDir;

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

std::string small() {
  return quoted(testing::source_path("tests/data/small-multicover.osvp"));
}
std::string scp41() {
  return quoted(testing::data_path("benchmarks/orlib/scp41.txt"));
}

std::optional<double> cbc_optimum(const std::string& lp_file) {
  const auto r = testing::run_command("cbc " + quoted(lp_file) + " solve quit");
  std::smatch m;
  if (std::regex_search(r.out, m, std::regex("Objective value:\\s+([-0-9.eE+]+)")))
    return std::stod(m[1]);
  return std::nullopt;
}

TEST(FormulationCli, ExportWritesTheFormulatedModel) {
  TempDir dir;
  const auto r =
      run_osvp("export " + scp41() + " " + quoted(dir.file("m.osvp")) + " --alpha 2 --start 7");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
  const Instance m = read_instance(dir.file("m.osvp"));
  EXPECT_EQ(m.num_rows(), 200);
  EXPECT_EQ(m.fixed_columns, std::vector<ColumnIndex>{ColumnIndex(7)});
  for (std::int32_t d : m.demand) EXPECT_EQ(d, 2);
  EXPECT_EQ(m.provenance_value("formulation.alpha"), "2");
  EXPECT_EQ(m.provenance_value("formulation.start_view"), "7");
}

TEST(FormulationCli, SolveUsesTheSameModelAsExport) {
  // A solution of `solve --alpha 2 --filter paper` verifies against the exported model (and
  // `verify` re-checks it independently), but not against the raw file's demands.
  TempDir dir;
  const std::string flags = " --alpha 2 --filter paper --filter-threshold 15";
  ASSERT_EQ(run_osvp("export " + scp41() + " " + quoted(dir.file("m.osvp")) + flags).exit_code, 0);
  const auto s = run_osvp("solve " + scp41() + flags + " --solver lp-ipopt --out " +
                          quoted(dir.file("s.json")));
  ASSERT_EQ(s.exit_code, 0) << s.err << s.out;
  EXPECT_NE(s.out.find("solver     lp-ipopt"), std::string::npos) << s.out;
  EXPECT_EQ(
      run_osvp("verify " + quoted(dir.file("m.osvp")) + " " + quoted(dir.file("s.json"))).exit_code,
      0);
  const Instance m = read_instance(dir.file("m.osvp"));
  EXPECT_LT(m.num_rows(), 200);
}

TEST(FormulationCli, PresolvedExportPlusOffsetHasTheSameOptimum) {
  TempDir dir;
  ASSERT_EQ(run_osvp("export " + small() + " " + quoted(dir.file("full.lp"))).exit_code, 0);
  const auto r =
      run_osvp("export " + small() + " " + quoted(dir.file("reduced.lp")) + " --presolved");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("objective offset ([0-9.]+)"))) << r.out;
  const double offset = std::stod(m[1]);
  const auto full = cbc_optimum(dir.file("full.lp"));
  const auto reduced = cbc_optimum(dir.file("reduced.lp"));
  ASSERT_TRUE(full && reduced);
  EXPECT_EQ(*full, 7.0);  // the hand-checked optimum of the bundled instance
  EXPECT_EQ(*reduced + offset, *full);
}

TEST(FormulationCli, StartPositionAndBetaOnGeometry) {
  TempDir dir;
  const auto r = run_osvp("export " + small() + " " + quoted(dir.file("m.osvp")) +
                          " --start-position -1.4 -2.7 0.1 --beta 1.0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Instance m = read_instance(dir.file("m.osvp"));
  // View 4 at (-1.5, -2.6, 0) is nearest; on the ring of 6 views every neighbour pair is at d_min.
  EXPECT_EQ(m.fixed_columns, (std::vector<ColumnIndex>{ColumnIndex(0), ColumnIndex(4)}));
  EXPECT_EQ(m.conflicts.size(), 6u);
}

TEST(FormulationCli, PresolveLineAndNoPresolve) {
  const auto on = run_osvp("solve " + small() + " --solver lp-ipopt");
  EXPECT_EQ(on.exit_code, 0) << on.err;
  EXPECT_NE(on.out.find("presolve   8 rows, 5 columns left; 1 fixed columns"), std::string::npos)
      << on.out;
  const auto off = run_osvp("solve " + small() + " --solver lp-ipopt --no-presolve");
  EXPECT_EQ(off.exit_code, 0) << off.err;
  EXPECT_NE(off.out.find("presolve   off"), std::string::npos) << off.out;
  EXPECT_NE(off.out.find("objective  7"), std::string::npos) << off.out;
}

TEST(FormulationCli, PresolveProvesInfeasibility) {
  // alpha 3 on rows of 3 views, with view 0 forced and beta 1 excluding its two neighbours.
  const auto r = run_osvp("solve " + small() + " --alpha 3 --beta 1");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_NE(
      r.out.find("status     infeasible (presolve proved the model infeasible: row 0 demands 3"),
      std::string::npos)
      << r.out;
  TempDir dir;
  const auto e = run_osvp("export " + small() + " " + quoted(dir.file("x.lp")) +
                          " --alpha 3 --beta 1 --presolved");
  EXPECT_EQ(e.exit_code, 4);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.lp")));
}

struct FlagCase {
  const char* name;
  const char* args;
  const char* message_part;
};

void PrintTo(const FlagCase& c, std::ostream* os) {
  *os << c.name;
}

class FormulationFlagErrorTest : public ::testing::TestWithParam<FlagCase> {};

TEST_P(FormulationFlagErrorTest, OneLineExitOne) {
  const FlagCase& c = GetParam();
  TempDir dir;
  std::string args = c.args;
  for (auto p = args.find("{S}"); p != std::string::npos; p = args.find("{S}"))
    args.replace(p, 3, scp41());
  for (auto p = args.find("{M}"); p != std::string::npos; p = args.find("{M}"))
    args.replace(p, 3, small());
  for (auto p = args.find("{D}"); p != std::string::npos; p = args.find("{D}"))
    args.replace(p, 3, dir.path());
  const auto r = run_osvp(args);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(c.message_part), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

INSTANTIATE_TEST_SUITE_P(
    Flags, FormulationFlagErrorTest,
    ::testing::Values(
        FlagCase{"beta_without_geometry", "solve {S} --beta 2", "beta 2 needs view positions"},
        FlagCase{"bad_filter", "solve {S} --filter magic", "--filter 'magic' is not a row filter"},
        FlagCase{"alpha_zero", "solve {S} --alpha 0", "--alpha must be at least 1"},
        FlagCase{"start_out_of_range", "solve {S} --start 1000",
                 "start view 1000 is out of range [0, 1000)"},
        FlagCase{"alpha_too_large", "export {M} {D}/m.lp --alpha 4", "use the 'stated' row filter"},
        FlagCase{"position_without_geometry", "export {S} {D}/m.lp --start-position 0 0 1",
                 "needs view positions"}),
    [](const ::testing::TestParamInfo<FlagCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace osvp
