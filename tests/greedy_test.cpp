// Greedy: hand-checked cases, honesty when stuck, and never below a proven optimum.
#include <gtest/gtest.h>

#include "analysis/verification/checked_solve.hpp"
#include "analysis/verification/checker.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/greedy.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

TEST(Greedy, HandCheckedClassicCase) {
  // Elements 0..5; sets A={0,1,2,3} cost 4, B={0,1,4} cost 2, C={2,3,5} cost 2, D={4,5} cost 1.
  // Ratios A 4/4, B 2/3, C 2/3, D 1/2: D first. Then A 4/4, B 2/2, C 2/2 tie at 1 and the larger
  // gain wins: A. {A, D} costs 5 although {B, C} costs 4: the textbook case where greedy errs.
  const Instance in = testing::greedy_trap_instance();
  GreedyBackend greedy;
  const Solution s = solve_checked(greedy, in, {});
  EXPECT_EQ(s.status, SolveStatus::kFeasible);
  EXPECT_EQ(s.objective, 5.0);
  ASSERT_EQ(s.columns.size(), 2u);
  EXPECT_EQ(s.columns[0], ColumnIndex(0));
  EXPECT_EQ(s.columns[1], ColumnIndex(3));
  EXPECT_EQ(testing::brute_force_optimum(in), 4.0);
}

TEST(Greedy, RemovesRedundantColumns) {
  // Picks {0,1} (ratio 1/2 each) then 2 covers the rest; afterwards 0 is redundant.
  Instance in = make_unicost_instance(
      "redundant", CoverageMatrix::from_rows(3, {{ColumnIndex(0), ColumnIndex(2)},
                                                 {ColumnIndex(0), ColumnIndex(1)},
                                                 {ColumnIndex(1), ColumnIndex(2)},
                                                 {ColumnIndex(2)}}));
  in.cost = ColumnVector<double>{1, 1, 1.5};
  GreedyBackend greedy;
  const Solution s = solve_checked(greedy, in, {});
  ASSERT_EQ(s.status, SolveStatus::kFeasible);
  EXPECT_EQ(s.objective, 2.5);  // {1, 2}: 0 was dropped
}

TEST(Greedy, ReportsNoSolutionFoundNeverInfeasible) {
  const Instance in = read_instance(testing::source_path("tests/data/small-multicover.osvp"));
  GreedyBackend greedy;
  const Solution s = solve_checked(greedy, in, {});
  // The instance is feasible (optimum 7) but greedy's first choices block it: it must not
  // claim infeasibility.
  EXPECT_EQ(s.status, SolveStatus::kUnknown);
  EXPECT_TRUE(s.columns.empty());
  EXPECT_NE(s.message.find("no solution found"), std::string::npos);
}

TEST(Greedy, FeasibleOnRandomMultiCoverAndNeverBelowTheOptimum) {
  int feasible = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Instance in = testing::random_instance(
        seed, {.rows = 15, .columns = 12, .density = 0.4, .max_demand = 3, .conflicts = 3});
    GreedyBackend greedy;
    const Solution s = solve_checked(greedy, in, {});
    const auto opt = testing::brute_force_optimum(in);
    if (has_solution(s.status)) {
      ++feasible;
      ASSERT_TRUE(opt.has_value())
          << "greedy found a solution of an infeasible instance, seed " << seed;
      EXPECT_GE(s.objective, *opt) << "seed " << seed;
    }
  }
  EXPECT_GT(feasible, 20);
}

TEST(Greedy, DeterministicAndNeverBelowKnownOptima) {
  for (const auto& k : testing::known_optima()) {
    if (k.name == "rail507") continue;  // large; covered by the benchmark
    const Instance in = read_instance(testing::data_path("benchmarks/" + k.file));
    GreedyBackend greedy;
    const Solution a = solve_checked(greedy, in, {});
    ASSERT_EQ(a.status, SolveStatus::kFeasible) << k.name;
    if (k.proven) {
      EXPECT_GE(a.objective, k.best)
          << k.name << ": below the proven optimum means a reader or checker bug";
    }
    const Solution b = solve_checked(greedy, in, {});
    EXPECT_EQ(a.columns, b.columns) << k.name;
  }
}

}  // namespace
}  // namespace osvp
