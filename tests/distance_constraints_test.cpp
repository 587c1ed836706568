// Distance constraints: hand-computed conflict sets and breakpoints, and the exactness of the
// breakpoints under the floating-point predicate on osvp's 144-view hemisphere.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "formulations/distance_constraints.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

// Four candidates on a line at x = 0, 1, 3, 7: d_min = 1, 1, 2, 4.
std::vector<Eigen::Vector3d> line_points() {
  return {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {7, 0, 0}};
}

std::vector<ConflictPair> pairs(std::initializer_list<std::pair<int, int>> list) {
  std::vector<ConflictPair> out;
  for (const auto& [a, b] : list) out.push_back({ColumnIndex(a), ColumnIndex(b)});
  return out;
}

TEST(DistanceConstraints, NearestCandidateDistancesByHand) {
  const ColumnVector<double> d = nearest_candidate_distances(line_points());
  EXPECT_EQ(d, (ColumnVector<double>{1, 1, 2, 4}));
  EXPECT_TRUE(std::isinf(nearest_candidate_distances({{1, 2, 3}})[ColumnIndex(0)]));
}

TEST(DistanceConstraints, ConflictSetsByHand) {
  // Pair thresholds d / max(d_min): (0,1) 1/1, (1,2) 2/2, (2,3) 4/4, (0,2) 3/2, (1,3) 6/4, (0,3)
  // 7/4.
  const auto p = line_points();
  EXPECT_TRUE(distance_conflicts(p, 0.99).empty());
  EXPECT_EQ(distance_conflicts(p, 1.0), pairs({{0, 1}, {1, 2}, {2, 3}}));
  EXPECT_EQ(distance_conflicts(p, 1.49), pairs({{0, 1}, {1, 2}, {2, 3}}));
  EXPECT_EQ(distance_conflicts(p, 1.5), pairs({{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(distance_conflicts(p, 1.75).size(), 6u);
  // The "or": (0,2) conflicts at 1.5 through d_min(2) = 2, although 3 > 1.5 * d_min(0) = 1.5.
  EXPECT_EQ(distance_conflicts(p, 1.5)[1], (ConflictPair{ColumnIndex(0), ColumnIndex(2)}));
}

TEST(DistanceConstraints, BreakpointsByHand) {
  EXPECT_EQ(beta_breakpoints(line_points()), (std::vector<double>{1.0, 1.5, 1.75}));
  // An equilateral triangle: every pair is at d_min, one breakpoint 1.
  const std::vector<Eigen::Vector3d> triangle = {{0, 0, 0}, {2, 0, 0}, {1, std::sqrt(3.0), 0}};
  const auto b = beta_breakpoints(triangle);
  ASSERT_FALSE(b.empty());
  EXPECT_NEAR(b.front(), 1.0, 1e-15);
  EXPECT_EQ(distance_conflicts(triangle, b.back()).size(), 3u);
  // Coincident candidates conflict for every beta >= 0.
  const std::vector<Eigen::Vector3d> twins = {{0, 0, 0}, {0, 0, 0}, {5, 0, 0}};
  EXPECT_EQ(beta_breakpoints(twins).front(), 0.0);
  EXPECT_EQ(distance_conflicts(twins, 0.0), pairs({{0, 1}}));
}

std::vector<Eigen::Vector3d> hemisphere_144() {
  std::vector<Eigen::Vector3d> points;
  for (const auto& d : testing::tammes_directions(144)) points.push_back(3 * d);  // radius 3
  return points;
}

TEST(DistanceConstraints, BreakpointsAreExactOnTheHemisphere) {
  const auto points = hemisphere_144();
  ASSERT_EQ(points.size(), 144u);
  const ColumnVector<double> nearest = nearest_candidate_distances(points);
  // Each pair's threshold b: the protocol's test holds at b and fails at the double just below.
  for (ColumnIndex v : index_range<ColumnIndex>(144)) {
    for (ColumnIndex w(v.value() + 1); w.value() < 144; ++w) {
      const double b = conflict_threshold(points, nearest, v, w);
      const double d = (points[static_cast<std::size_t>(v.value())] -
                        points[static_cast<std::size_t>(w.value())])
                           .norm();
      const double below = std::nextafter(b, 0.0);
      EXPECT_TRUE(d <= b * nearest[v] || d <= b * nearest[w]) << v.value() << " " << w.value();
      EXPECT_FALSE(d <= below * nearest[v] || d <= below * nearest[w])
          << v.value() << " " << w.value();
    }
  }
  // The conflict set changes at every breakpoint and nowhere between two of them.
  const std::vector<double> breakpoints = beta_breakpoints(points);
  ASSERT_GT(breakpoints.size(), 100u);
  EXPECT_TRUE(distance_conflicts(points, std::nextafter(breakpoints.front(), 0.0)).empty());
  for (std::size_t k = 0; k < breakpoints.size(); k += 97) {
    const double b = breakpoints[k];
    const auto at = distance_conflicts(points, b);
    EXPECT_GT(at.size(), distance_conflicts(points, std::nextafter(b, 0.0)).size()) << b;
    if (k + 1 < breakpoints.size()) {
      const double next_below = std::nextafter(breakpoints[k + 1], 0.0);
      EXPECT_EQ(at, distance_conflicts(points, next_below))
          << "between " << b << " and " << breakpoints[k + 1];
    }
  }
  EXPECT_EQ(distance_conflicts(points, breakpoints.back()).size(), 144u * 143u / 2);
  // d(v,w) >= max(d_min(v), d_min(w)) always, with equality for nearest neighbours: the first
  // breakpoint is 1, or the double below it when fl((1 - 2^-53) d) rounds up to d.
  EXPECT_LE(breakpoints.front(), 1.0);
  EXPECT_GE(breakpoints.front(), std::nextafter(1.0, 0.0));
}

}  // namespace
}  // namespace osvp
