#include "analysis/path/open_path.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/path/path_branch_and_bound.hpp"
#include "analysis/path/path_dynamic_programming.hpp"
#include "analysis/path/path_heuristic.hpp"
#include "instances/base/deadline.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"

namespace osvp {
namespace {

void validate_options(const PathOptions& o) {
  if (std::isnan(o.time_limit_seconds) || o.time_limit_seconds < 0)
    throw InputError("path: the time limit " + format_double(o.time_limit_seconds) +
                     " must be >= 0");
  if (o.exact_up_to < 0) throw InputError("path: exact_up_to must be >= 0");
  if (o.dynamic_programming_up_to < 0 || o.dynamic_programming_up_to > kMaxDynamicProgrammingViews)
    throw InputError("path: dynamic_programming_up_to must be in [0, " +
                     std::to_string(kMaxDynamicProgrammingViews) + "]");
  if (o.heuristic_kicks_per_view < 0)
    throw InputError("path: heuristic_kicks_per_view must be >= 0");
  if (o.heuristic_restarts < 1) throw InputError("path: heuristic_restarts must be >= 1");
}

void validate_start(std::int32_t n, std::int32_t start) {
  if (n == 0) throw InputError("path: there are no views to visit");
  if (start < 0 || start >= n)
    throw InputError("path: the start view " + std::to_string(start) + " is not in [0, " +
                     std::to_string(n) + ")");
}

void validate_costs(const PathCosts& costs) {
  for (std::int32_t i = 0; i < costs.size(); ++i)
    for (std::int32_t j = 0; j < costs.size(); ++j)
      if (!std::isfinite(costs(i, j)) || costs(i, j) < 0)
        throw InputError("path: the cost from view " + std::to_string(i) + " to view " +
                         std::to_string(j) + " is " + format_double(costs(i, j)) +
                         " (must be finite and >= 0)");
}

PathMethod resolve_method(std::int32_t n, const PathOptions& o) {
  if (o.method != PathMethod::kAuto) return o.method;
  if (n <= o.dynamic_programming_up_to) return PathMethod::kDynamicProgramming;
  if (n <= o.exact_up_to) return PathMethod::kBranchAndBound;
  return PathMethod::kHeuristic;
}

HeuristicPathOptions heuristic_options(std::int32_t n, const PathOptions& o) {
  const std::int64_t kicks = std::int64_t{o.heuristic_kicks_per_view} * n;
  return {.kicks = static_cast<std::int32_t>(std::min<std::int64_t>(kicks, 1 << 30)),
          .restarts = o.heuristic_restarts,
          .seed = o.seed};
}

bool proves(double lower_bound, double length) {
  return lower_bound >= length - kPathProofTolerance * std::abs(length);
}

OpenPath trivial_path(const PathCosts& costs, std::int32_t start) {
  OpenPath path;
  path.method = "trivial";
  path.order = {start};
  if (costs.size() == 2) path.order.push_back(1 - start);
  path.lower_bound = path_length(costs, path.order);
  return path;
}

OpenPath solve_by_dynamic_programming(const PathCosts& costs, std::int32_t start) {
  DynamicProgrammingPath dp = dynamic_programming_open_path(costs, start);
  OpenPath path;
  path.method = path_method_name(PathMethod::kDynamicProgramming);
  path.order = std::move(dp.order);
  path.lower_bound = path_length(costs, path.order);  // exhaustive: the optimum itself
  path.nodes = dp.states;
  return path;
}

OpenPath solve_by_branch_and_bound(const PathCosts& costs, std::int32_t start, const PathOptions& o,
                                   const Deadline& deadline) {
  std::vector<std::int32_t> initial =
      heuristic_open_path(costs, start, heuristic_options(costs.size(), o));
  BranchAndBoundPath bb =
      branch_and_bound_open_path(costs, start, std::move(initial), deadline, o.node_limit);
  OpenPath path;
  path.method = path_method_name(PathMethod::kBranchAndBound);
  path.order = std::move(bb.order);
  path.lower_bound = bb.lower_bound;
  path.stopped_early = !bb.completed;
  path.nodes = bb.nodes;
  return path;
}

OpenPath solve_by_heuristic(const PathCosts& costs, std::int32_t start, const PathOptions& o,
                            const Deadline& deadline) {
  OpenPath path;
  path.method = path_method_name(PathMethod::kHeuristic);
  path.order = heuristic_open_path(costs, start, heuristic_options(costs.size(), o));
  const HeldKarpBound hk =
      held_karp_open_path_bound(costs, start, path_length(costs, path.order), deadline);
  if (!hk.order.empty() && path_length(costs, hk.order) < path_length(costs, path.order))
    path.order = hk.order;
  path.lower_bound = hk.bound;
  return path;
}

}  // namespace

const char* path_method_name(PathMethod method) {
  return name_of(kPathMethodNames, method).data();  // the table holds string literals
}

OpenPath shortest_open_path(const std::vector<Eigen::Vector3d>& points, std::int32_t start,
                            const PathGeometry& g, const PathOptions& options) {
  validate_start(static_cast<std::int32_t>(points.size()), start);
  return shortest_open_path(PathCosts::from_points(points, g), start, options);
}

OpenPath shortest_open_path(const PathCosts& costs, std::int32_t start,
                            const PathOptions& options) {
  validate_start(costs.size(), start);
  validate_options(options);
  validate_costs(costs);
  const Deadline deadline(options.time_limit_seconds, options.interrupt);
  const std::int32_t n = costs.size();
  const PathMethod method = resolve_method(n, options);
  if (method == PathMethod::kDynamicProgramming && n > kMaxDynamicProgrammingViews)
    throw InputError("path: dynamic programming handles at most " +
                     std::to_string(kMaxDynamicProgrammingViews) + " views, not " +
                     std::to_string(n));
  OpenPath path;
  if (n <= 2) {
    path = trivial_path(costs, start);
  } else if (method == PathMethod::kDynamicProgramming) {
    path = solve_by_dynamic_programming(costs, start);
  } else if (method == PathMethod::kBranchAndBound) {
    path = solve_by_branch_and_bound(costs, start, options, deadline);
  } else {
    path = solve_by_heuristic(costs, start, options, deadline);
  }
  for (std::size_t k = 1; k < path.order.size(); ++k)
    path.leg_lengths.push_back(costs(path.order[k - 1], path.order[k]));
  path.length = 0;
  for (double leg : path.leg_lengths) path.length += leg;
  path.lower_bound = std::min(path.lower_bound, path.length);
  path.optimal = proves(path.lower_bound, path.length);
  path.seconds = deadline.elapsed();
  return path;
}

std::vector<Eigen::Vector3d> path_waypoints(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<std::int32_t>& order,
                                            const PathGeometry& g, double step) {
  std::vector<Eigen::Vector3d> waypoints;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::int32_t v = order[k];
    if (v < 0 || v >= static_cast<std::int32_t>(points.size()))
      throw InputError("path: view " + std::to_string(v) + " of the order is not in [0, " +
                       std::to_string(points.size()) + ")");
    if (k == 0) {
      validate_point(points[v], g, "view " + std::to_string(v));
      waypoints.push_back(points[v]);
      continue;
    }
    const std::vector<Eigen::Vector3d> leg =
        edge_waypoints(points[order[k - 1]], points[v], g, step);
    waypoints.insert(waypoints.end(), leg.begin() + 1, leg.end());
  }
  return waypoints;
}

}  // namespace osvp
