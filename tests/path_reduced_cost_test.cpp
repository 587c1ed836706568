// analysis/path/path_reduced_cost: reduced-cost fixing keeps every path below the level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "analysis/path/open_path.hpp"
#include "analysis/path/path_costs.hpp"
#include "analysis/path/path_one_tree.hpp"
#include "analysis/path/path_reduced_cost.hpp"
#include "instances/base/random.hpp"
#include "tests/path_test_support.hpp"

namespace osvp {
namespace {

using Eigen::Vector3d;

TEST(PathReducedCost, FixingsKeepEveryPathBelowTheLevel) {
  // Level 3 % above the optimum: every open path shorter than it must survive the fixings, made
  // at a few ascent steps from pi = 0 (they hold for any pi; short ascents leave more to fix).
  int fixed = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const std::int32_t n = 8;
    const Points points = random_hemisphere(n, 500 + seed);
    const PathGeometry g = geometry(EdgeModel::kProtocol);
    const PathCosts c = PathCosts::from_points(points, g);
    const double optimum = brute_force_open_path(points, 0, g);
    const double level = optimum * 1.03;
    EdgeStates s(n, 0);
    const Ascent a = held_karp_ascent(
        c, s, std::vector<double>(n, 0.0), level, level,
        {.max_iterations = 4, .stall_limit = 10, .initial_lambda = 2, .min_lambda = 1e-6},
        Deadline(1e9));
    if (a.outcome != AscentOutcome::kOpen) continue;
    const ReducedCostFixing f = fix_by_reduced_costs(c, a, level, s);
    if (f.changed) ++fixed;
    EXPECT_GE(f.closed_bound, level);
    std::vector<std::int32_t> rest{1, 2, 3, 4, 5, 6, 7};
    do {
      std::vector<std::int32_t> order{0};
      order.insert(order.end(), rest.begin(), rest.end());
      if (path_length(c, order) >= level) continue;
      // The path as a tour through the dummy: its edges may not be excluded, and every
      // included edge must be one of them.
      std::vector<std::pair<std::int32_t, std::int32_t>> edges{{n, 0}, {order.back(), n}};
      for (std::int32_t k = 1; k < n; ++k) edges.push_back({order[k - 1], order[k]});
      std::int32_t included_used = 0;
      for (const auto& [x, y] : edges) {
        EXPECT_NE(s(x, y), EdgeState::kExcluded) << "seed " << seed;
        included_used += s(x, y) == EdgeState::kIncluded;
      }
      std::int32_t included_total = 0;
      for (std::int32_t x = 0; x <= n; ++x)
        for (std::int32_t y = x + 1; y <= n; ++y) included_total += s(x, y) == EdgeState::kIncluded;
      EXPECT_EQ(included_used, included_total) << "seed " << seed;
    } while (std::next_permutation(rest.begin(), rest.end()));
  }
  EXPECT_GT(fixed, 10);  // the test exercises real fixings
}

}  // namespace
}  // namespace osvp
