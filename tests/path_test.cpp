// Global path: edge costs on hand-computed cases, waypoints, and the open-path solvers against
// brute force over all permutations (and the exact methods against each other).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <numeric>

#include "analysis/path/edge_cost.hpp"
#include "analysis/path/open_path.hpp"
#include "analysis/path/path_branch_and_bound.hpp"
#include "analysis/path/path_dynamic_programming.hpp"
#include "analysis/path/path_heuristic.hpp"
#include "analysis/path/path_one_tree.hpp"
#include "analysis/path/path_reduced_cost.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using Eigen::Vector3d;
using Points = std::vector<Vector3d>;
constexpr double kPi = std::numbers::pi;

PathGeometry geometry(EdgeModel model, double radius = 1.0) {
  return {.centre = Vector3d::Zero(), .obstacle_radius = radius, .model = model};
}

Points random_hemisphere(std::int32_t n, std::uint64_t seed, double radius = 3.0) {
  Random random(seed);
  Points points;
  for (std::int32_t i = 0; i < n; ++i) {
    const double z = random.uniform();
    const double phi = 2 * kPi * random.uniform();
    const double rho = std::sqrt(1 - z * z);
    points.emplace_back(radius * rho * std::cos(phi), radius * rho * std::sin(phi), radius * z);
  }
  return points;
}

// The optimum over all (n-1)! orders, recomputing every edge with edge_length.
double brute_force_open_path(const Points& points, std::int32_t start, const PathGeometry& g) {
  std::vector<std::int32_t> rest;
  for (std::int32_t v = 0; v < static_cast<std::int32_t>(points.size()); ++v)
    if (v != start) rest.push_back(v);
  double best = std::numeric_limits<double>::infinity();
  do {
    double length = 0;
    std::int32_t previous = start;
    for (std::int32_t v : rest) {
      length += edge_length(points[previous], points[v], g);
      previous = v;
    }
    best = std::min(best, length);
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}

double recomputed_length(const Points& points, const std::vector<std::int32_t>& order,
                         const PathGeometry& g) {
  double length = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    length += edge_length(points[order[k - 1]], points[order[k]], g);
  return length;
}

double polyline_length(const Points& p) {
  double length = 0;
  for (std::size_t k = 1; k < p.size(); ++k) length += (p[k] - p[k - 1]).norm();
  return length;
}

// ---------------------------------------------------------------- edge costs, hand-computed

TEST(EdgeCost, StraightWhenTheSegmentClearsTheSphere) {
  // Distance from the centre to the segment (3,0,0)-(0,3,0) is 3/sqrt(2) > 1.
  for (EdgeModel m : {EdgeModel::kProtocol, EdgeModel::kShortest}) {
    const EdgeRoute route = edge_route({3, 0, 0}, {0, 3, 0}, geometry(m));
    EXPECT_FALSE(route.wraps);
    EXPECT_DOUBLE_EQ(route.length(), 3 * std::sqrt(2.0));
  }
  // The line passes through the sphere but the segment does not reach it (t* < 0).
  EXPECT_DOUBLE_EQ(edge_length({2, 0, 0}, {4, 0, 0}, geometry(EdgeModel::kProtocol)), 2.0);
  EXPECT_DOUBLE_EQ(edge_length({2, 0, 0}, {4, 0, 0}, geometry(EdgeModel::kShortest)), 2.0);
}

TEST(EdgeCost, SegmentThroughTheCentre) {
  // Protocol: 2 to the sphere, half a great circle (pi), 2 back out.
  const EdgeRoute p = edge_route({3, 0, 0}, {-3, 0, 0}, geometry(EdgeModel::kProtocol));
  EXPECT_TRUE(p.wraps);
  EXPECT_NEAR(p.length(), 4 + kPi, 1e-12);
  EXPECT_NEAR((p.enter - Vector3d(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.leave - Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  // Shortest: two tangents of length sqrt(9 - 1) and the arc pi - 2 acos(1/3).
  const double shortest = 2 * std::sqrt(8.0) + (kPi - 2 * std::acos(1.0 / 3.0));
  EXPECT_NEAR(edge_length({3, 0, 0}, {-3, 0, 0}, geometry(EdgeModel::kShortest)), shortest, 1e-12);
  // The plane is not unique: the route turns over the top (+z), through (0, 0, 1).
  for (EdgeModel m : {EdgeModel::kProtocol, EdgeModel::kShortest}) {
    const Points w = edge_waypoints({3, 0, 0}, {-3, 0, 0}, geometry(m), 0.01);
    double top = -1;
    for (const Vector3d& q : w) top = std::max(top, q.z());
    EXPECT_NEAR(top, 1.0, 1e-4) << edge_model_name(m);
    for (const Vector3d& q : w) EXPECT_NEAR(q.y(), 0.0, 1e-12);
  }
  // A vertical line: the plane containing +x.
  const Points w = edge_waypoints({0, 0, 3}, {0, 0, -3}, geometry(EdgeModel::kProtocol), 0.01);
  double east = -1;
  for (const Vector3d& q : w) east = std::max(east, q.x());
  EXPECT_NEAR(east, 1.0, 1e-4);
}

TEST(EdgeCost, OffCentreChord) {
  // Segment (3, .5, 0)-(-3, .5, 0): h = 0.5, half chord s = sqrt(3)/2, arc angle 2 asin(s) =
  // 2 pi / 3; protocol = 6 - 2 s + 2 pi / 3.
  const Vector3d a(3, 0.5, 0), b(-3, 0.5, 0);
  EXPECT_NEAR(edge_length(a, b, geometry(EdgeModel::kProtocol)), 6 - std::sqrt(3.0) + 2 * kPi / 3,
              1e-12);
  // Shortest: |a| = sqrt(9.25), angle a-c-b = pi - 2 atan(.5 / 3).
  const double ra = std::sqrt(9.25);
  const double theta = kPi - 2 * std::atan(0.5 / 3);
  const double expected = 2 * std::sqrt(ra * ra - 1) + (theta - 2 * std::acos(1 / ra));
  EXPECT_NEAR(edge_length(a, b, geometry(EdgeModel::kShortest)), expected, 1e-12);
  // Radius is a parameter: radius 0.4 does not reach the line at distance 0.5.
  EXPECT_DOUBLE_EQ(edge_length(a, b, geometry(EdgeModel::kProtocol, 0.4)), 6.0);
  // Obstacle centre is a parameter: moved to (0, .5, 0) the segment passes through it.
  PathGeometry moved = geometry(EdgeModel::kProtocol);
  moved.centre = Vector3d(0, 0.5, 0);
  EXPECT_NEAR(edge_length(a, b, moved), 4 + kPi, 1e-12);
}

TEST(EdgeCost, TangentSegmentIsStraightAndTheCostIsContinuous) {
  for (EdgeModel m : {EdgeModel::kProtocol, EdgeModel::kShortest}) {
    EXPECT_FALSE(edge_route({3, 1, 0}, {-3, 1, 0}, geometry(m)).wraps);
    EXPECT_DOUBLE_EQ(edge_length({3, 1, 0}, {-3, 1, 0}, geometry(m)), 6.0);
    const EdgeRoute just_inside = edge_route({3, 1 - 1e-6, 0}, {-3, 1 - 1e-6, 0}, geometry(m));
    EXPECT_TRUE(just_inside.wraps);
    EXPECT_NEAR(just_inside.length(), 6.0, 1e-6);
    EXPECT_GE(just_inside.length(), 6.0 - 1e-12);
  }
}

TEST(EdgeCost, ShortestTangentsTouchTheSphereTangentially) {
  const EdgeRoute r = edge_route({3, 0.3, 0.2}, {-2.5, -0.4, 1.0}, geometry(EdgeModel::kShortest));
  ASSERT_TRUE(r.wraps);
  EXPECT_NEAR(r.enter.norm(), 1.0, 1e-12);
  EXPECT_NEAR(r.leave.norm(), 1.0, 1e-12);
  EXPECT_NEAR((r.enter - r.a).dot(r.enter), 0.0, 1e-12);  // a-enter is perpendicular to the radius
  EXPECT_NEAR((r.b - r.leave).dot(r.leave), 0.0, 1e-12);
  // Enter, leave, a, b and the centre are coplanar.
  const Vector3d normal = r.a.cross(r.b).normalized();
  EXPECT_NEAR(r.enter.dot(normal), 0.0, 1e-12);
  EXPECT_NEAR(r.leave.dot(normal), 0.0, 1e-12);
}

TEST(EdgeCost, ShortestBetweenStraightAndProtocolAndSymmetric) {
  Random random(7);
  int wrapping = 0;
  for (int k = 0; k < 4000; ++k) {
    // Points at radius 1.2 .. 5 in all directions, so that many segments enter the sphere.
    auto point = [&] {
      Vector3d p(2 * random.uniform() - 1, 2 * random.uniform() - 1, 2 * random.uniform() - 1);
      while (p.norm() < 1e-3) p = Vector3d(random.uniform(), random.uniform(), random.uniform());
      return (p.normalized() * (1.2 + 3.8 * random.uniform())).eval();
    };
    const Vector3d a = point(), b = point();
    const double straight = (b - a).norm();
    const double protocol = edge_length(a, b, geometry(EdgeModel::kProtocol));
    const double shortest = edge_length(a, b, geometry(EdgeModel::kShortest));
    const double tol = 1e-12 * (1 + straight);
    EXPECT_GE(shortest, straight - tol);
    EXPECT_LE(shortest, protocol + tol);
    EXPECT_NEAR(protocol, edge_length(b, a, geometry(EdgeModel::kProtocol)), tol);
    EXPECT_NEAR(shortest, edge_length(b, a, geometry(EdgeModel::kShortest)), tol);
    if (edge_route(a, b, geometry(EdgeModel::kProtocol)).wraps) {
      ++wrapping;
      EXPECT_GT(protocol, straight);
    } else {
      EXPECT_EQ(protocol, straight);
      EXPECT_EQ(shortest, straight);
    }
  }
  EXPECT_GT(wrapping, 500);
}

TEST(EdgeCost, ShortestSatisfiesTheTriangleInequality) {
  const Points p = random_hemisphere(40, 11);
  const PathGeometry g = geometry(EdgeModel::kShortest);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      for (std::size_t k = 0; k < p.size(); ++k)
        ASSERT_LE(edge_length(p[i], p[k], g),
                  edge_length(p[i], p[j], g) + edge_length(p[j], p[k], g) + 1e-12);
}

TEST(EdgeCost, DegenerateAndBadInput) {
  const PathGeometry g = geometry(EdgeModel::kProtocol);
  EXPECT_EQ(edge_length({3, 0, 0}, {3, 0, 0}, g), 0.0);
  EXPECT_EQ(edge_waypoints({3, 0, 0}, {3, 0, 0}, g, 0.1).size(), 2u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(edge_length({nan, 0, 0}, {3, 0, 0}, g), InputError);
  EXPECT_THROW(edge_length({0.5, 0, 0}, {3, 0, 0}, g), InputError);  // inside the obstacle
  EXPECT_THROW(edge_length({3, 0, 0}, {0, 0, 0.2}, g), InputError);
  EXPECT_NO_THROW(edge_length({1, 0, 0}, {-3, 0, 0}, g));  // on the sphere is allowed
  EXPECT_NEAR(edge_length({1, 0, 0}, {-3, 0, 0}, g), kPi + 2, 1e-12);
  EXPECT_NEAR(edge_length({1, 0, 0}, {-3, 0, 0}, geometry(EdgeModel::kShortest)),
              kPi - std::acos(1.0 / 3.0) + std::sqrt(8.0), 1e-12);
  EXPECT_THROW(edge_length({3, 0, 0}, {-3, 0, 0}, geometry(EdgeModel::kProtocol, -1)), InputError);
  EXPECT_THROW(edge_length({3, 0, 0}, {-3, 0, 0}, geometry(EdgeModel::kProtocol, nan)), InputError);
  EXPECT_THROW(edge_waypoints({3, 0, 0}, {-3, 0, 0}, g, 0.0), InputError);
  EXPECT_THROW(edge_waypoints({3, 0, 0}, {-3, 0, 0}, g, nan), InputError);
  EXPECT_THROW(edge_waypoints({3, 0, 0}, {-3, 0, 0}, g, 1e-12), InputError);  // too many
  try {
    edge_length({0.5, 0, 0}, {3, 0, 0}, g);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("inside the obstacle sphere"), std::string::npos);
  }
}

// ---------------------------------------------------------------- waypoints

TEST(EdgeWaypoints, SpacingEndpointsClearanceAndLength) {
  Random random(3);
  const Points views = random_hemisphere(30, 5);
  for (EdgeModel m : {EdgeModel::kProtocol, EdgeModel::kShortest}) {
    const PathGeometry g = geometry(m, 1.0 + random.uniform());  // radius 1 .. 2
    for (std::size_t i = 0; i < views.size(); ++i) {
      for (std::size_t j = 0; j < views.size(); ++j) {
        const double step = 0.05 + 0.2 * random.uniform();
        const Points w = edge_waypoints(views[i], views[j], g, step);
        ASSERT_GE(w.size(), 2u);
        EXPECT_EQ(w.front(), views[i]);
        EXPECT_EQ(w.back(), views[j]);
        for (std::size_t k = 1; k < w.size(); ++k)
          EXPECT_LE((w[k] - w[k - 1]).norm(), step * (1 + 1e-12));
        for (const Vector3d& q : w) EXPECT_GE(q.norm(), g.obstacle_radius * (1 - 1e-12));
        // The polyline is inscribed in the route: never longer, and close for a fine step. The
        // shortest route is smooth (error O(step^2)); the protocol route has a corner where it
        // meets the sphere, and the polyline cuts each of the two corners by less than a step.
        const double length = edge_length(views[i], views[j], g);
        EXPECT_LE(polyline_length(w), length + 1e-12);
        const Points fine = edge_waypoints(views[i], views[j], g, 1e-3);
        EXPECT_NEAR(polyline_length(fine), length, m == EdgeModel::kShortest ? 1e-6 : 2e-3);
        // Views above the ground stay above it (the shorter arc of the upper hemisphere).
        for (const Vector3d& q : w) EXPECT_GT(q.z(), -1e-12);
      }
    }
  }
}

TEST(EdgeWaypoints, WholePathJoinsLegsWithoutRepeats) {
  const Points views = random_hemisphere(8, 9);
  const PathGeometry g = geometry(EdgeModel::kProtocol);
  const std::vector<std::int32_t> order{0, 3, 1, 7, 2, 6, 4, 5};
  const Points w = path_waypoints(views, order, g, 0.1);
  EXPECT_EQ(w.front(), views[0]);
  EXPECT_EQ(w.back(), views[5]);
  std::size_t found = 0;
  for (const Vector3d& q : w)
    if (found < order.size() && q == views[order[found]]) ++found;
  EXPECT_EQ(found, order.size());
  for (std::size_t k = 1; k < w.size(); ++k) EXPECT_LE((w[k] - w[k - 1]).norm(), 0.1 + 1e-12);
  EXPECT_LE(polyline_length(w), recomputed_length(views, order, g) + 1e-12);
  EXPECT_THROW(path_waypoints(views, {0, 9}, g, 0.1), InputError);
}

// ---------------------------------------------------------------- open path, brute force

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

TEST(PathOneTree, BoundIsValidForAnyMultipliers) {
  // L(pi) <= the optimum for arbitrary pi, not only at the ascent's end.
  Random random(5);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Points points = random_hemisphere(8, seed);
    const PathGeometry g = geometry(EdgeModel::kProtocol);
    const PathCosts c = PathCosts::from_points(points, g);
    const double optimum = brute_force_open_path(points, 2, g);
    const EdgeStates states(8, 2);
    for (int k = 0; k < 50; ++k) {
      std::vector<double> pi(8);
      for (double& p : pi) p = 4 * random.uniform() - 2;
      const OneTree tree = lightest_one_tree(c, states, pi);
      ASSERT_TRUE(tree.feasible);
      EXPECT_LE(tree.value, optimum + 1e-12);
      if (tree.is_tour()) {
        EXPECT_NEAR(tree.value, optimum, 1e-9);
      }
    }
  }
}

// Kruskal with the included edges first: an implementation independent of OneTreeBuilder's Prim.
double kruskal_one_tree_value(const PathCosts& c, const EdgeStates& s,
                              const std::vector<double>& pi, bool& feasible) {
  const std::int32_t n = c.size();
  struct E {
    int cls;
    double w;
    std::int32_t i, j;
  };
  std::vector<E> edges;
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j)
      if (s(i, j) != EdgeState::kExcluded)
        edges.push_back({s(i, j) == EdgeState::kIncluded ? 0 : 1, c(i, j) + pi[i] + pi[j], i, j});
  std::sort(edges.begin(), edges.end(),
            [](const E& a, const E& b) { return a.cls != b.cls ? a.cls < b.cls : a.w < b.w; });
  std::vector<std::int32_t> root(n), degree(n + 1, 0);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](std::int32_t v) {
    while (root[v] != v) v = root[v];
    return v;
  };
  double value = 0;
  std::int32_t used = 0;
  for (const E& e : edges) {
    const std::int32_t a = find(e.i), b = find(e.j);
    if (a == b) continue;
    root[a] = b;
    value += c(e.i, e.j);
    ++degree[e.i];
    ++degree[e.j];
    ++used;
  }
  feasible = used == n - 1;
  // The dummy: (dummy, start) and its included second edge, else the free one of least pi.
  std::int32_t second = -1;
  for (std::int32_t j = 0; j < n; ++j)
    if (j != s.start() && s(s.dummy(), j) == EdgeState::kIncluded) second = j;
  for (std::int32_t j = 0; j < n && second < 0; ++j) {
    if (j == s.start() || s(s.dummy(), j) != EdgeState::kFree) continue;
    std::int32_t best = j;
    for (std::int32_t k = j; k < n; ++k)
      if (k != s.start() && s(s.dummy(), k) == EdgeState::kFree && pi[k] < pi[best]) best = k;
    second = best;
  }
  if (second < 0) feasible = false;
  if (!feasible) return 0;
  ++degree[s.start()];
  ++degree[second];
  for (std::int32_t i = 0; i < n; ++i) value += pi[i] * (degree[i] - 2);
  return value;
}

TEST(PathOneTree, PrimWithFixedEdgesMatchesKruskal) {
  Random random(17);
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const std::int32_t n = 5 + static_cast<std::int32_t>(seed % 8);
    const PathCosts c =
        PathCosts::from_points(random_hemisphere(n, seed), geometry(EdgeModel::kProtocol));
    EdgeStates s(n, 0);
    for (int k = 0; k < n; ++k) {  // random fixings, kept only while consistent
      EdgeStates trial = s;
      const auto i = static_cast<std::int32_t>(random.below(n + 1));
      const auto j = static_cast<std::int32_t>(random.below(n + 1));
      if (i == j || (i == n && j == 0) || (j == n && i == 0)) continue;
      trial.set(i, j, random.uniform() < 0.4 ? EdgeState::kIncluded : EdgeState::kExcluded);
      if (trial.propagate()) s = trial;
    }
    std::vector<double> pi(n);
    for (double& p : pi) p = random.uniform() - 0.5;
    bool feasible = false;
    const double expected = kruskal_one_tree_value(c, s, pi, feasible);
    const OneTree tree = lightest_one_tree(c, s, pi);
    ASSERT_EQ(tree.feasible, feasible) << "seed " << seed;
    if (!feasible) continue;
    ++compared;
    EXPECT_NEAR(tree.value, expected, 1e-12) << "seed " << seed;
    for (std::int32_t v = 0; v < n; ++v)  // every included edge is in the tree
      for (std::int32_t u = 0; u < n; ++u)
        if (s(v, u) == EdgeState::kIncluded) {
          EXPECT_TRUE(tree.parent[v] == u || tree.parent[u] == v);
        }
  }
  EXPECT_GT(compared, 100);
}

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

TEST(PathOneTree, PropagationFindsForcedEdgesAndSubtours) {
  EdgeStates s(4, 0);  // views 0..3, dummy 4, (4, 0) included
  s.set(1, 2, EdgeState::kIncluded);
  s.set(2, 3, EdgeState::kIncluded);
  ASSERT_TRUE(s.propagate());
  EXPECT_EQ(s(1, 3), EdgeState::kExcluded);  // would close the subtour 1-2-3
  EXPECT_EQ(s(2, 0), EdgeState::kExcluded);  // 2 is saturated
  EXPECT_EQ(s(2, 4), EdgeState::kExcluded);
  EdgeStates t(4, 0);
  t.set(1, 2, EdgeState::kIncluded);
  t.set(2, 3, EdgeState::kIncluded);
  t.set(1, 3, EdgeState::kIncluded);
  EXPECT_FALSE(t.propagate());  // a subtour
  EdgeStates u(3, 0);
  u.set(0, 1, EdgeState::kExcluded);
  u.set(0, 2, EdgeState::kExcluded);
  EXPECT_FALSE(u.propagate());  // view 0 keeps one allowed edge
}

}  // namespace
}  // namespace osvp
