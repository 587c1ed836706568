// analysis/path/open_path: every path method against brute force, limits, bounds and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "analysis/path/edge_cost.hpp"
#include "analysis/path/open_path.hpp"
#include "analysis/path/path_branch_and_bound.hpp"
#include "analysis/path/path_dynamic_programming.hpp"
#include "analysis/path/path_heuristic.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "tests/path_test_support.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using Eigen::Vector3d;

struct MethodCase {
  PathMethod method;
  bool exact;
};

TEST(OpenPath, EveryMethodAgainstBruteForceOnSmallSets) {
  const MethodCase methods[] = {{PathMethod::kAuto, true},
                                {PathMethod::kDynamicProgramming, true},
                                {PathMethod::kBranchAndBound, true},
                                {PathMethod::kHeuristic, false}};
  int heuristic_optimal = 0, runs = 0;
  for (EdgeModel model : {EdgeModel::kProtocol, EdgeModel::kShortest}) {
    const PathGeometry g = geometry(model);
    for (std::int32_t n = 1; n <= 9; ++n) {
      for (std::uint64_t seed = 1; seed <= (n <= 3 ? 3u : 25u); ++seed) {
        const Points points = random_hemisphere(n, 1000 * seed + n);
        const auto start = static_cast<std::int32_t>(seed % n);
        const double optimum = brute_force_open_path(points, start, g);
        for (const MethodCase& mc : methods) {
          PathOptions options;
          options.method = mc.method;
          options.time_limit_seconds = 1e9;  // node counts, not the clock, decide here
          const OpenPath path = shortest_open_path(points, start, g, options);
          SCOPED_TRACE(std::string(path_method_name(mc.method)) + " n=" + std::to_string(n) +
                       " seed=" + std::to_string(seed) + " " + edge_model_name(model));
          ASSERT_TRUE(is_open_path(path.order, n, start));
          const double length = recomputed_length(points, path.order, g);
          EXPECT_NEAR(path.length, length, 1e-12 * (1 + length));
          ASSERT_EQ(path.leg_lengths.size(), static_cast<std::size_t>(n - 1));
          EXPECT_GE(length, optimum - 1e-12 * (1 + optimum));
          EXPECT_LE(path.lower_bound, optimum + 1e-12 * (1 + optimum));  // a valid bound
          EXPECT_LE(path.lower_bound, path.length);
          if (mc.exact) {
            EXPECT_NEAR(length, optimum, 1e-9 * (1 + optimum));
            EXPECT_TRUE(path.optimal);
            EXPECT_GE(path.lower_bound, path.length * (1 - 1e-9));
          } else {
            ++runs;
            if (path.optimal) {
              EXPECT_GE(path.lower_bound, path.length * (1 - 1e-9));
            }
            if (length <= optimum * (1 + 1e-9)) ++heuristic_optimal;
          }
        }
      }
    }
  }
  EXPECT_GT(heuristic_optimal, runs * 9 / 10);  // the heuristic is strong on small sets
}

TEST(OpenPath, BranchAndBoundMatchesDynamicProgrammingOnLargerSets) {
  // Sizes where the brute force is too slow but DP is exact; B&B must agree to 1e-9.
  for (EdgeModel model : {EdgeModel::kProtocol, EdgeModel::kShortest}) {
    const PathGeometry g = geometry(model);
    for (std::int32_t n : {12, 14, 16}) {
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const Points points = random_hemisphere(n, 77 * seed + n);
        const PathCosts costs = PathCosts::from_points(points, g);
        const DynamicProgrammingPath dp = dynamic_programming_open_path(costs, 0);
        EXPECT_NEAR(dp.length, path_length(costs, dp.order), 1e-12 * dp.length);
        // Started from a deliberately poor path (the input order), so the search must improve
        // the incumbent itself.
        std::vector<std::int32_t> identity(n);
        std::iota(identity.begin(), identity.end(), 0);
        const BranchAndBoundPath bb =
            branch_and_bound_open_path(costs, 0, identity, Deadline(1e9), 0);
        SCOPED_TRACE("n=" + std::to_string(n) + " seed=" + std::to_string(seed));
        EXPECT_TRUE(bb.completed);
        EXPECT_TRUE(is_open_path(bb.order, n, 0));
        EXPECT_NEAR(bb.length, dp.length, 1e-9 * dp.length);
        EXPECT_GE(bb.lower_bound, bb.length * (1 - 1e-9));
        EXPECT_LE(bb.lower_bound, dp.length * (1 + 1e-12));
        EXPECT_LE(bb.root_bound, dp.length * (1 + 1e-12));
      }
    }
  }
}

TEST(OpenPath, ExactMethodsAgreeOnNonMetricCosts) {
  // Random symmetric costs break the triangle inequality; nothing may rely on it.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Random random(seed);
    const std::int32_t n = 8 + static_cast<std::int32_t>(seed % 6);
    PathCosts costs(n);
    for (std::int32_t i = 0; i < n; ++i)
      for (std::int32_t j = i + 1; j < n; ++j) costs.set(i, j, 1 + 9 * random.uniform());
    const DynamicProgrammingPath dp = dynamic_programming_open_path(costs, 1);
    PathOptions options;
    options.method = PathMethod::kBranchAndBound;
    options.time_limit_seconds = 1e9;
    const OpenPath bb = shortest_open_path(costs, 1, options);
    EXPECT_TRUE(bb.optimal);
    EXPECT_NEAR(bb.length, dp.length, 1e-9 * dp.length) << "seed " << seed;
    options.method = PathMethod::kHeuristic;
    const OpenPath h = shortest_open_path(costs, 1, options);
    EXPECT_GE(h.length, dp.length * (1 - 1e-12));
    EXPECT_LE(h.lower_bound, dp.length * (1 + 1e-12));
  }
}

TEST(OpenPath, SixtyReferenceViewsProvedOptimalAndDeterministic) {
  // A subset of the 144 candidate views, the size the planner produces at alpha 6-7.
  Points all;
  for (const auto& d : testing::tammes_directions(144)) all.push_back(3 * d);
  ASSERT_EQ(all.size(), 144u);
  Points points;
  for (std::size_t i = 0; i < all.size(); i += 2) points.push_back(all[i]);
  points.resize(60);
  const PathGeometry g = geometry(EdgeModel::kProtocol);
  PathOptions options;
  options.time_limit_seconds = 60;  // generous: the test must not depend on machine load
  const OpenPath a = shortest_open_path(points, 5, g, options);
  EXPECT_EQ(a.method, "branch-and-bound");
  EXPECT_TRUE(a.optimal);
  EXPECT_TRUE(is_open_path(a.order, 60, 5));
  EXPECT_GE(a.lower_bound, a.length * (1 - 1e-9));
  EXPECT_NEAR(a.length, recomputed_length(points, a.order, g), 1e-12 * a.length);
  const OpenPath b = shortest_open_path(points, 5, g, options);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.length, b.length);
  // The heuristic alone: a valid path not shorter than the optimum, a bound not above it.
  options.method = PathMethod::kHeuristic;
  const OpenPath h = shortest_open_path(points, 5, g, options);
  EXPECT_TRUE(is_open_path(h.order, 60, 5));
  EXPECT_GE(h.length, a.length * (1 - 1e-12));
  EXPECT_LE(h.lower_bound, a.length * (1 + 1e-12));
  EXPECT_LT(h.gap(), 0.03);
}

TEST(OpenPath, LimitsStopTheSearchWithAnHonestBound) {
  const Points points = random_hemisphere(45, 4242);
  const PathGeometry g = geometry(EdgeModel::kProtocol);
  PathOptions options;
  options.time_limit_seconds = 60;
  const OpenPath full = shortest_open_path(points, 0, g, options);
  ASSERT_TRUE(full.optimal);
  options.node_limit = 1;
  options.heuristic_kicks_per_view = 0;
  const OpenPath cut = shortest_open_path(points, 0, g, options);
  EXPECT_TRUE(is_open_path(cut.order, 45, 0));
  EXPECT_LE(cut.lower_bound, full.length * (1 + 1e-12));
  EXPECT_GE(cut.length, full.length * (1 - 1e-12));
  if (!cut.optimal) {
    EXPECT_TRUE(cut.stopped_early);
  }
  EXPECT_EQ(cut.optimal, cut.lower_bound >= cut.length * (1 - 1e-9));
  // A zero time limit: still a valid path and bound, never a false claim.
  options.node_limit = 0;
  options.time_limit_seconds = 0;
  const OpenPath zero = shortest_open_path(points, 0, g, options);
  EXPECT_TRUE(is_open_path(zero.order, 45, 0));
  EXPECT_LE(zero.lower_bound, full.length * (1 + 1e-12));
  EXPECT_EQ(zero.optimal, zero.lower_bound >= zero.length * (1 - 1e-9));
  // An interrupt behaves like the time limit.
  std::atomic<bool> stop{true};
  options.time_limit_seconds = 60;
  options.interrupt = &stop;
  const OpenPath interrupted = shortest_open_path(points, 0, g, options);
  EXPECT_TRUE(is_open_path(interrupted.order, 45, 0));
  EXPECT_LE(interrupted.lower_bound, full.length * (1 + 1e-12));
}

TEST(OpenPath, LargeSetsUseTheHeuristicWithABound) {
  const Points points = random_hemisphere(90, 31);
  const OpenPath path = shortest_open_path(points, 7, geometry(EdgeModel::kProtocol));
  EXPECT_EQ(path.method, "heuristic");
  EXPECT_TRUE(is_open_path(path.order, 90, 7));
  EXPECT_GT(path.lower_bound, 0.95 * path.length);
  EXPECT_LE(path.lower_bound, path.length);
  EXPECT_EQ(path.optimal, path.lower_bound >= path.length * (1 - 1e-9));
}

TEST(OpenPath, TrivialSizesAndDuplicatePoints) {
  const PathGeometry g = geometry(EdgeModel::kProtocol);
  const OpenPath one = shortest_open_path({{0, 0, 3}}, 0, g);
  EXPECT_EQ(one.order, std::vector<std::int32_t>{0});
  EXPECT_EQ(one.length, 0.0);
  EXPECT_TRUE(one.optimal);
  const OpenPath two = shortest_open_path({{0, 0, 3}, {3, 0, 0}}, 1, g);
  EXPECT_EQ(two.order, (std::vector<std::int32_t>{1, 0}));
  EXPECT_NEAR(two.length, 3 * std::sqrt(2.0), 1e-12);
  // All views at one place: length 0, proved at once.
  const OpenPath same = shortest_open_path(Points(30, Vector3d(0, 0, 3)), 4, g);
  EXPECT_EQ(same.length, 0.0);
  EXPECT_TRUE(same.optimal);
  EXPECT_TRUE(is_open_path(same.order, 30, 4));
  // Repeated views cost nothing to revisit.
  Points repeated = random_hemisphere(5, 2);
  repeated.insert(repeated.end(), repeated.begin(), repeated.end());
  for (PathMethod m : {PathMethod::kDynamicProgramming, PathMethod::kBranchAndBound}) {
    PathOptions options;
    options.method = m;
    const OpenPath p = shortest_open_path(repeated, 0, g, options);
    EXPECT_TRUE(p.optimal);
    EXPECT_NEAR(p.length, brute_force_open_path(random_hemisphere(5, 2), 0, g), 1e-9);
  }
}

TEST(OpenPath, BadInput) {
  const PathGeometry g = geometry(EdgeModel::kProtocol);
  const Points points = random_hemisphere(5, 1);
  EXPECT_THROW(shortest_open_path({}, 0, g), InputError);
  EXPECT_THROW(shortest_open_path(points, -1, g), InputError);
  EXPECT_THROW(shortest_open_path(points, 5, g), InputError);
  Points with_nan = points;
  with_nan[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(shortest_open_path(with_nan, 0, g), InputError);
  Points inside = points;
  inside[3] = Vector3d(0.1, 0.2, 0.3);
  try {
    shortest_open_path(inside, 0, g);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("view 3"), std::string::npos) << e.what();
  }
  PathOptions bad;
  bad.time_limit_seconds = -1;
  EXPECT_THROW(shortest_open_path(points, 0, g, bad), InputError);
  bad = {};
  bad.dynamic_programming_up_to = 40;
  EXPECT_THROW(shortest_open_path(points, 0, g, bad), InputError);
  bad = {};
  bad.method = PathMethod::kDynamicProgramming;
  EXPECT_THROW(shortest_open_path(random_hemisphere(25, 1), 0, g, bad), InputError);
  PathCosts negative(3);
  negative.set(0, 1, -1);
  EXPECT_THROW(shortest_open_path(negative, 0), InputError);
}

// ---------------------------------------------------------------- heuristic internals

}  // namespace
}  // namespace osvp
