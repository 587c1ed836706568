// analysis/path/path_heuristic: the local search leaves no improving move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "analysis/path/open_path.hpp"
#include "analysis/path/path_costs.hpp"
#include "analysis/path/path_heuristic.hpp"
#include "tests/path_test_support.hpp"

namespace osvp {
namespace {

using Eigen::Vector3d;

TEST(PathHeuristic, LocalSearchLeavesNoImprovingMove) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Points points = random_hemisphere(25, seed);
    const PathCosts c = PathCosts::from_points(points, geometry(EdgeModel::kProtocol));
    std::vector<std::int32_t> order = nearest_neighbour_path(c, 0);
    ASSERT_TRUE(is_open_path(order, 25, 0));
    const double before = path_length(c, order);
    improve_path_locally(c, order);
    ASSERT_TRUE(is_open_path(order, 25, 0));
    const double length = path_length(c, order);
    EXPECT_LE(length, before);
    const double eps = 1e-9 * length;
    // Every 2-opt move, built explicitly.
    for (int i = 1; i < 25; ++i)
      for (int j = i + 1; j < 25; ++j) {
        std::vector<std::int32_t> t = order;
        std::reverse(t.begin() + i, t.begin() + j + 1);
        EXPECT_GE(path_length(c, t), length - eps) << "2-opt " << i << " " << j;
      }
    // Every Or-opt move of 1-3 views, both orientations, built explicitly.
    for (int len = 1; len <= 3; ++len)
      for (int i = 1; i + len <= 25; ++i)
        for (int reversed = 0; reversed < 2; ++reversed) {
          std::vector<std::int32_t> rest = order;
          std::vector<std::int32_t> seg(rest.begin() + i, rest.begin() + i + len);
          if (reversed) std::reverse(seg.begin(), seg.end());
          rest.erase(rest.begin() + i, rest.begin() + i + len);
          for (std::size_t p = 1; p <= rest.size(); ++p) {
            std::vector<std::int32_t> t = rest;
            t.insert(t.begin() + static_cast<std::ptrdiff_t>(p), seg.begin(), seg.end());
            EXPECT_GE(path_length(c, t), length - eps) << "or-opt " << i << " " << len;
          }
        }
  }
}

}  // namespace
}  // namespace osvp
