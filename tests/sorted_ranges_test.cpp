// instances/base/sorted_ranges.hpp.
#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "instances/base/sorted_ranges.hpp"

namespace osvp {
namespace {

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
