// instances/conflict_graph.hpp and instances/selection_check.hpp on hand-checked small cases.
#include <gtest/gtest.h>

#include <vector>

#include "instances/base/sorted_ranges.hpp"
#include "instances/conflict_graph.hpp"
#include "instances/selection_check.hpp"

namespace osvp {
namespace {

// 4 columns, rows {0,1} {1,2} {2,3} with demand 1, conflicts (0,1), (0,2), (2,3).
Instance small_instance() {
  Instance in;
  in.matrix = CoverageMatrix::from_rows(4, {{ColumnIndex(0), ColumnIndex(1)},
                                            {ColumnIndex(1), ColumnIndex(2)},
                                            {ColumnIndex(2), ColumnIndex(3)}});
  in.cost = ColumnVector<double>{1, 2, 3, 4};
  in.demand = RowVector<std::int32_t>{1, 1, 1};
  in.conflicts = {{ColumnIndex(0), ColumnIndex(1)},
                  {ColumnIndex(0), ColumnIndex(2)},
                  {ColumnIndex(2), ColumnIndex(3)}};
  return in;
}

TEST(ConflictGraph, AdjacencyListsNeighboursInConflictOrder) {
  const Instance in = small_instance();
  std::vector<std::int64_t> start;
  std::vector<ColumnIndex> adjacent;
  std::vector<std::int32_t> ids;
  build_conflict_adjacency(in, start, adjacent, &ids);
  EXPECT_EQ(start, (std::vector<std::int64_t>{0, 2, 3, 5, 6}));
  EXPECT_EQ(adjacent, (std::vector<ColumnIndex>{ColumnIndex(1), ColumnIndex(2), ColumnIndex(0),
                                                ColumnIndex(0), ColumnIndex(3), ColumnIndex(2)}));
  EXPECT_EQ(ids, (std::vector<std::int32_t>{0, 1, 0, 1, 2, 2}));
}

TEST(ConflictGraph, CostIfFeasibleChecksEveryConstraint) {
  Instance in = small_instance();
  const std::vector<ColumnIndex> ok{ColumnIndex(1), ColumnIndex(3)};
  EXPECT_EQ(cost_if_feasible(in, ok), 6.0);
  EXPECT_EQ(cost_if_feasible(in, std::vector<ColumnIndex>{ColumnIndex(1)}), std::nullopt);
  EXPECT_EQ(cost_if_feasible(in, std::vector<ColumnIndex>{ColumnIndex(0), ColumnIndex(2)}),
            std::nullopt);  // conflict (0, 2)
  EXPECT_EQ(cost_if_feasible(
                in, std::vector<ColumnIndex>{ColumnIndex(1), ColumnIndex(3), ColumnIndex(3)}),
            std::nullopt);  // listed twice
  EXPECT_EQ(cost_if_feasible(in, std::vector<ColumnIndex>{ColumnIndex(1), ColumnIndex(4)}),
            std::nullopt);  // out of range
  in.fixed_columns = {ColumnIndex(2)};
  EXPECT_EQ(cost_if_feasible(in, ok), std::nullopt);  // fixed column 2 missing
}

TEST(SortedRanges, ForEachInOneOnlySplitsTheSymmetricDifference) {
  const std::vector<int> a{1, 3, 4, 8}, b{2, 3, 8, 9};
  std::vector<int> only_a, only_b;
  for_each_in_one_only(
      std::span<const int>(a), std::span<const int>(b), [&](int x) { only_a.push_back(x); },
      [&](int x) { only_b.push_back(x); });
  EXPECT_EQ(only_a, (std::vector<int>{1, 4}));
  EXPECT_EQ(only_b, (std::vector<int>{2, 9}));
}

}  // namespace
}  // namespace osvp
