// instances/selection_check.hpp on a hand-checked small case.
#include <gtest/gtest.h>

#include <vector>

#include "instances/selection_check.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

TEST(SelectionCheck, CostIfFeasibleChecksEveryConstraint) {
  Instance in = testing::small_conflict_instance();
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

}  // namespace
}  // namespace osvp
