// analysis/path/edge_cost: edge lengths around the obstacle sphere, hand-computed, and the
// waypoints of a leg and of a whole path (open_path.hpp's path_waypoints).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "analysis/path/edge_cost.hpp"
#include "analysis/path/open_path.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "tests/path_test_support.hpp"

namespace osvp {
namespace {

using Eigen::Vector3d;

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

}  // namespace
}  // namespace osvp
