// The checker catches each kind of violation and each unproved claim, naming the first one.
#include <gtest/gtest.h>

#include "analysis/verification/checker.hpp"
#include "instances/formats/instance_io.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

Instance small() {
  return read_instance(testing::source_path("tests/data/small-multicover.osvp"));
}

using testing::cols;

Solution solution_of(std::vector<ColumnIndex> c, double objective, SolveStatus status,
                     double bound) {
  Solution s;
  s.backend = "test";
  s.columns = std::move(c);
  s.objective = objective;
  s.status = status;
  s.lower_bound = bound;
  return s;
}

TEST(Checker, AcceptsTheOptimum) {
  const Instance in = small();
  EXPECT_TRUE(check_selection(in, cols({0, 2, 3, 5})).ok);
  EXPECT_TRUE(check_solution(in, solution_of(cols({0, 2, 3, 5}), 7, SolveStatus::kOptimal, 7)).ok);
  EXPECT_TRUE(check_solution(in, solution_of(cols({0, 2, 3, 5}), 7, SolveStatus::kOptimal, 6.2)).ok)
      << "integral costs: a bound of 6.2 proves 7";
}

TEST(Checker, NamesTheUndercoveredRow) {
  const Verdict v = check_selection(small(), cols({0, 2, 3}));
  ASSERT_FALSE(v.ok);
  EXPECT_EQ(v.problem, "row 0 is covered 1 times but demands 2");
}

TEST(Checker, NamesTheConflict) {
  const Verdict v = check_selection(small(), cols({0, 1, 2, 3, 5}));
  ASSERT_FALSE(v.ok);
  EXPECT_EQ(v.problem, "conflicting columns 1 and 2 are both selected");
}

TEST(Checker, NamesTheMissingFixedColumn) {
  const Verdict v = check_selection(small(), cols({1, 2, 3, 4, 5}));
  ASSERT_FALSE(v.ok);
  EXPECT_EQ(v.problem, "fixed column 0 is not selected");
}

TEST(Checker, RejectsOutOfRangeAndRepeatedColumns) {
  EXPECT_EQ(check_selection(small(), cols({0, 2, 3, 9})).problem,
            "column 9 is out of range [0, 6)");
  EXPECT_EQ(check_selection(small(), cols({0, 2, 2, 3, 5})).problem, "column 2 is selected twice");
}

TEST(Checker, RejectsAWrongObjective) {
  const Verdict v =
      check_solution(small(), solution_of(cols({0, 2, 3, 5}), 6, SolveStatus::kFeasible, 0));
  ASSERT_FALSE(v.ok);
  EXPECT_NE(v.problem.find("reports objective 6"), std::string::npos) << v.problem;
}

TEST(Checker, RejectsAnUnprovedOptimalityClaim) {
  const Instance in = small();
  // All six columns cost 10 and satisfy every row once the conflicts are dropped.
  Instance relaxed = in;
  relaxed.conflicts.clear();
  const auto all = cols({0, 1, 2, 3, 4, 5});
  ASSERT_TRUE(check_selection(relaxed, all).ok);
  EXPECT_TRUE(check_solution(relaxed, solution_of(all, 10, SolveStatus::kFeasible, 7)).ok);
  const Verdict v = check_solution(relaxed, solution_of(all, 10, SolveStatus::kOptimal, 9));
  ASSERT_FALSE(v.ok);
  EXPECT_NE(v.problem.find("claims optimality but its bound 9"), std::string::npos) << v.problem;
}

TEST(Checker, RejectsABoundAboveTheObjective) {
  const Verdict v =
      check_solution(small(), solution_of(cols({0, 2, 3, 5}), 7, SolveStatus::kFeasible, 8));
  ASSERT_FALSE(v.ok);
  EXPECT_NE(v.problem.find("above the objective"), std::string::npos) << v.problem;
}

TEST(Checker, RejectsASelectionWithInfeasibleOrUnknown) {
  EXPECT_FALSE(
      check_solution(small(), solution_of(cols({0, 2, 3, 5}), 7, SolveStatus::kInfeasible, 0)).ok);
  EXPECT_FALSE(check_solution(small(), solution_of(cols({0}), 1, SolveStatus::kUnknown, 0)).ok);
  EXPECT_TRUE(check_solution(small(), solution_of({}, 0, SolveStatus::kUnknown, 0)).ok);
}

TEST(Checker, OptimalityProofWithFractionalCosts) {
  Instance in = small();
  in.cost[ColumnIndex(1)] = 0.5;
  EXPECT_TRUE(bound_proves_optimality(in, 6.5, 6.5));
  EXPECT_FALSE(bound_proves_optimality(in, 6.2, 6.5));
  EXPECT_TRUE(bound_proves_optimality(small(), 6.001, 7.0));
  EXPECT_FALSE(bound_proves_optimality(small(), 6.0000001, 7.0))
      << "within LP noise of 6: proves only 6";
  EXPECT_FALSE(bound_proves_optimality(small(), 5.99, 7.0));
}

}  // namespace
}  // namespace osvp
