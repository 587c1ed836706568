#include "tests/path_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "instances/base/random.hpp"

namespace osvp {

PathGeometry geometry(EdgeModel model, double radius) {
  return {.centre = Eigen::Vector3d::Zero(), .obstacle_radius = radius, .model = model};
}

Points random_hemisphere(std::int32_t n, std::uint64_t seed, double radius) {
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

}  // namespace osvp
