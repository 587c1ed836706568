// The exact search on two threads (solvers/exact/split_regions.hpp): the same optima and proofs
// as on one thread and as brute force, the same bits for any thread count above 1, and open nodes
// that really are split off.
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/verification/checked_solve.hpp"
#include "instances/selection_check.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/cbc_backend.hpp"
#include "solvers/exact/node_search.hpp"
#include "solvers/exact/split_regions.hpp"
#include "tests/synthetic_view_planning.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

// View-planning stand-ins of 60 views (alpha 3, beta 1.2): trees of 600-1500 nodes, proved in
// 0.2-0.4 s on one thread.
Instance split_instance(std::uint64_t seed) {
  testing::StandInSpec spec;
  spec.seed = seed;
  spec.views = 60;
  spec.points = 1000;
  spec.min_views = 10;
  spec.alpha = 3;
  spec.beta = 1.2;
  return testing::view_planning_stand_in(spec);
}

TEST(SplitRegions, SameOptimaAsOneThread) {
  BranchAndBoundBackend exact;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Instance in = split_instance(seed);
    SolverOptions one, two;
    two.threads = 2;
    const Solution a = solve_checked(exact, in, one);
    const Solution b = solve_checked(exact, in, two);
    ASSERT_EQ(a.status, SolveStatus::kOptimal) << "seed " << seed;
    ASSERT_EQ(b.status, SolveStatus::kOptimal) << "seed " << seed;
    EXPECT_DOUBLE_EQ(b.objective, a.objective) << "seed " << seed;
    // A closed split reports the optimum as its bound; one tree reports its least leaf bound.
    EXPECT_LE(b.lower_bound, b.objective) << "seed " << seed;
    EXPECT_GT(b.lower_bound, b.objective - 1.0) << "seed " << seed;
    const SearchResult first = NodeSearch(in, one, stopping_after(kSplitAfterNodes)).run();
    EXPECT_FALSE(first.open_nodes.empty()) << "seed " << seed << ": the tree should be split";
  }
}

// Split after the root, so that the regions alone find the optimum and close the proof: the
// same status and optimum as CBC on 6 small stand-ins, optimal and infeasible.
TEST(SplitRegions, MatchesCbcWhenSplitAtTheRoot) {
  CbcBackend cbc;
  int split = 0, infeasible = 0;
  for (int views : {36, 44}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      testing::StandInSpec spec;
      spec.seed = seed;
      spec.views = views;
      spec.points = 600;
      spec.min_views = 8;
      spec.alpha = 3;
      spec.beta = 1.2;
      const Instance in = testing::view_planning_stand_in(spec);
      SolverOptions two;
      two.threads = 2;
      const Deadline clock;
      const Solution s = search_split(in, two, clock, 1).solution;
      const Solution reference = solve_checked(cbc, in, {});
      const std::string what = std::to_string(views) + " views, seed " + std::to_string(seed);
      ASSERT_EQ(s.status, reference.status) << what;
      if (has_solution(s.status)) {
        EXPECT_DOUBLE_EQ(s.objective, reference.objective) << what;
        EXPECT_EQ(cost_if_feasible(in, s.columns), s.objective) << what;
      }
      infeasible += s.status == SolveStatus::kInfeasible;
      split += NodeSearch(in, {}, stopping_after(1)).run().open_nodes.empty() ? 0 : 1;
    }
  }
  EXPECT_GE(split, 5) << "the sample should have trees of more than one node";
  EXPECT_GE(infeasible, 1);
}

// Regions are searched independently and folded in order: 2 and 3 threads give the same bits.
TEST(SplitRegions, SameResultForAnyThreadCountAboveOne) {
  const Instance in = split_instance(3);
  SolverOptions two, three;
  two.threads = 2;
  three.threads = 3;
  const Deadline clock;
  const SearchResult a = search_split(in, two, clock);
  const SearchResult b = search_split(in, three, clock);
  EXPECT_EQ(a.solution.status, SolveStatus::kOptimal);
  EXPECT_EQ(a.solution.columns, b.solution.columns);
  EXPECT_EQ(a.solution.status, b.solution.status);
  EXPECT_EQ(a.statistics.nodes, b.statistics.nodes);
  EXPECT_EQ(a.statistics.lp_iterations, b.statistics.lp_iterations);
  EXPECT_GT(a.statistics.nodes, kSplitAfterNodes);
}

// The open nodes of a stopped search carry its trail: each holds the model's fixed columns, and
// no two are the same region.
TEST(SplitRegions, OpenNodesAreDistinctRegionsWithTheFixedColumns) {
  const Instance in = split_instance(1);
  ASSERT_FALSE(in.fixed_columns.empty());
  const SearchResult r = NodeSearch(in, {}, stopping_after(8)).run();
  ASSERT_GE(r.open_nodes.size(), 2u);
  EXPECT_EQ(r.solution.status, SolveStatus::kFeasible);
  const auto same = [](const Fixing& x, const Fixing& y) {
    return x.column == y.column && x.value == y.value;
  };
  for (std::size_t a = 0; a < r.open_nodes.size(); ++a) {
    for (ColumnIndex f : in.fixed_columns)
      EXPECT_TRUE(std::any_of(r.open_nodes[a].begin(), r.open_nodes[a].end(),
                              [&](const Fixing& x) { return x.column == f && x.value == 1; }));
    for (std::size_t b = a + 1; b < r.open_nodes.size(); ++b)
      EXPECT_FALSE(std::equal(r.open_nodes[a].begin(), r.open_nodes[a].end(),
                              r.open_nodes[b].begin(), r.open_nodes[b].end(), same))
          << a << " " << b;
  }
}

}  // namespace
}  // namespace osvp
