// Helpers of the path tests (edge_cost_test, open_path_test, path_heuristic_test,
// path_one_tree_test, path_reduced_cost_test): geometry, seeded hemisphere points and the brute
// force optimum the exact methods are checked against. In namespace osvp (not osvp::testing) so
// that the tests, which are in it, use them unqualified.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <vector>

#include "analysis/path/edge_cost.hpp"

namespace osvp {

using Points = std::vector<Eigen::Vector3d>;
inline constexpr double kPi = std::numbers::pi;

// The obstacle sphere of `radius` at the origin.
PathGeometry geometry(EdgeModel model, double radius = 1.0);
// n points on the upper hemisphere of `radius`, seeded (uniform in z and azimuth).
Points random_hemisphere(std::int32_t n, std::uint64_t seed, double radius = 3.0);
// The optimum over all (n-1)! orders, recomputing every edge with edge_length.
double brute_force_open_path(const Points& points, std::int32_t start, const PathGeometry& g);
// The length of `order` through `points`, every edge recomputed with edge_length.
double recomputed_length(const Points& points, const std::vector<std::int32_t>& order,
                         const PathGeometry& g);
// The length of the straight polyline through `p`.
double polyline_length(const Points& p);

}  // namespace osvp
