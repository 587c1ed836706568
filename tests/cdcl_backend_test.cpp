// The CDCL back end: its feasibility decisions and optima agree with brute force and with the own
// branch-and-bound; "infeasible" only with a proof, "unknown" when stopped.
#include <gtest/gtest.h>

#include <atomic>

#include "analysis/verification/checked_solve.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/cdcl_backend.hpp"
#include "solvers/feasibility_decision.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

// p pigeons, h holes: column p*h + k puts pigeon p in hole k; every pigeon (a row) needs a hole,
// two pigeons in one hole conflict. Infeasible for p > h, and hard for resolution (so for CDCL).
Instance pigeonhole(int pigeons, int holes) {
  std::vector<std::vector<ColumnIndex>> rows;
  for (int p = 0; p < pigeons; ++p) {
    rows.emplace_back();
    for (int k = 0; k < holes; ++k) rows.back().emplace_back(p * holes + k);
  }
  Instance in =
      make_unicost_instance("pigeonhole", CoverageMatrix::from_rows(pigeons * holes, rows));
  for (int k = 0; k < holes; ++k)
    for (int p = 0; p < pigeons; ++p)
      for (int q = p + 1; q < pigeons; ++q)
        in.conflicts.push_back({ColumnIndex(p * holes + k), ColumnIndex(q * holes + k)});
  normalize_and_validate(in);
  return in;
}

TEST(Cdcl, MatchesBruteForceOnRandomUnicostMultiCoverWithConflicts) {
  CdclBackend cdcl;
  int infeasible = 0, optimal = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Instance in = testing::random_instance(seed, {.rows = 18,
                                                        .columns = 14,
                                                        .density = 0.35,
                                                        .max_demand = 3,
                                                        .conflicts = 6,
                                                        .fixed = 1,
                                                        .unit_costs = true});
    const auto opt = testing::brute_force_optimum(in);
    const Solution s = solve_checked(cdcl, in, {});
    if (opt) {
      ASSERT_EQ(s.status, SolveStatus::kOptimal) << "seed " << seed << " " << s.message;
      EXPECT_DOUBLE_EQ(s.objective, *opt) << "seed " << seed;
      EXPECT_DOUBLE_EQ(s.lower_bound, *opt) << "seed " << seed;
      ++optimal;
    } else {
      EXPECT_EQ(s.status, SolveStatus::kInfeasible) << "seed " << seed;
      EXPECT_EQ(s.message, kCdclProvedInfeasible);
      ++infeasible;
    }
  }
  EXPECT_GT(infeasible, 5) << "the sample should contain infeasible instances too";
  EXPECT_GT(optimal, 50);
}

// The beta search's question, feasible or not, on 40 models with unequal costs (half of them
// infeasible): `decider` says "infeasible" exactly when branch-and-bound does, and otherwise
// gives a checked selection, "feasible" (not minimized), no cheaper than the optimum.
void expect_decisions_agree_with_branch_and_bound(Backend& decider) {
  BranchAndBoundBackend exact;
  int feasible = 0, infeasible = 0;
  SolverOptions decide;
  decide.stop_at_first_solution = true;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Instance in = testing::random_instance(3000 + seed, {.rows = 150,
                                                               .columns = 30,
                                                               .density = 0.3,
                                                               .max_demand = seed % 2 ? 2 : 3,
                                                               .conflicts = seed % 2 ? 8 : 40});
    const Solution a = solve_checked(decider, in, decide);
    const Solution b = solve_checked(exact, in, {});
    if (b.status == SolveStatus::kInfeasible) {
      EXPECT_EQ(a.status, SolveStatus::kInfeasible) << decider.name() << " seed " << seed;
      ++infeasible;
    } else {
      ASSERT_EQ(b.status, SolveStatus::kOptimal) << "seed " << seed;
      EXPECT_EQ(a.status, SolveStatus::kFeasible) << decider.name() << " seed " << seed;
      EXPECT_GE(a.objective, b.objective) << decider.name() << " seed " << seed;
      ++feasible;
    }
  }
  EXPECT_GE(feasible, 5);
  EXPECT_GE(infeasible, 5);
}

TEST(Cdcl, FeasibilityDecisionsAgreeWithBranchAndBound) {
  CdclBackend cdcl;
  expect_decisions_agree_with_branch_and_bound(cdcl);
}

// tests/data/small-multicover.osvp: its costs are not all equal, so the selection is feasible and
// not claimed optimal; with unit costs the optimum is 4 columns (by enumeration of its 2^6
// selections: testing::brute_force_optimum).
TEST(Cdcl, BundledMultiCoverInstance) {
  CdclBackend cdcl;
  Instance in = read_instance(testing::source_path("tests/data/small-multicover.osvp"));
  const Solution weighted = solve_checked(cdcl, in, {});
  EXPECT_EQ(weighted.status, SolveStatus::kFeasible);
  EXPECT_NE(weighted.message.find("equal costs only"), std::string::npos) << weighted.message;
  for (double& c : in.cost) c = 1.0;
  ASSERT_EQ(testing::brute_force_optimum(in), 4.0);
  const Solution unit = solve_checked(cdcl, in, {});
  EXPECT_EQ(unit.status, SolveStatus::kOptimal);
  EXPECT_DOUBLE_EQ(unit.objective, 4.0);
}

TEST(Cdcl, SmallPigeonholeIsProvedInfeasibleAndAFitIsFeasible) {
  CdclBackend cdcl;
  EXPECT_EQ(solve_checked(cdcl, pigeonhole(5, 4), {}).status, SolveStatus::kInfeasible);
  const Solution fit = solve_checked(cdcl, pigeonhole(4, 4), {});
  EXPECT_EQ(fit.status, SolveStatus::kOptimal);
  EXPECT_DOUBLE_EQ(fit.objective, 4.0);
}

// 13 pigeons in 12 holes take CDCL far longer than these limits: a stop is "unknown" with the
// reason, never "infeasible", and it comes promptly.
TEST(Cdcl, TimeLimitAndInterruptGiveUnknown) {
  CdclBackend cdcl;
  const Instance hard = pigeonhole(13, 12);
  SolverOptions limited;
  limited.time_limit_seconds = 0.2;
  const Solution a = solve_checked(cdcl, hard, limited);
  EXPECT_EQ(a.status, SolveStatus::kUnknown);
  EXPECT_EQ(a.message, "time limit reached without a solution");
  EXPECT_LT(a.seconds, 2.0);
  std::atomic<bool> stop{true};
  SolverOptions interrupted;
  interrupted.interrupt = &stop;
  const Solution b = solve_checked(cdcl, hard, interrupted);
  EXPECT_EQ(b.status, SolveStatus::kUnknown);
  EXPECT_EQ(b.message, "interrupted without a solution");
}

// The alternating decider: the same answers as branch-and-bound, a checked selection when
// feasible, and both halves get to decide.
TEST(FeasibilityDecider, AgreesWithBranchAndBoundAndUsesBothHalves) {
  FeasibilityDecider decider;
  expect_decisions_agree_with_branch_and_bound(decider);
  SolverOptions decide;
  decide.stop_at_first_solution = true;
  // 13 pigeons in 12 holes: CDCL alone does not finish in a second (TimeLimitAndInterrupt...
  // above), the LP bound of branch-and-bound proves it at once (13 pigeons > 12 hole cliques).
  const Solution p = solve_checked(decider, pigeonhole(13, 12), decide);
  EXPECT_EQ(p.status, SolveStatus::kInfeasible);
  ASSERT_EQ(p.options.size(), 1u);
  EXPECT_EQ(p.options[0].second, "branch-and-bound");
  const Solution q = solve_checked(decider, pigeonhole(5, 4), decide);
  EXPECT_EQ(q.status, SolveStatus::kInfeasible);
  EXPECT_EQ(q.options[0].second, "cdcl");
  std::atomic<bool> stop{true};
  SolverOptions interrupted = decide;
  interrupted.interrupt = &stop;
  EXPECT_EQ(solve_checked(decider, pigeonhole(13, 12), interrupted).status, SolveStatus::kUnknown);
}

}  // namespace
}  // namespace osvp
