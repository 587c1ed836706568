// The global path: the shortest open Hamiltonian path over the chosen views from the start view.
//
// The robot starts at the start view, visits every chosen view once and may end anywhere; the
// movement cost is the sum of the edge costs (edge_cost.hpp) along the path, in object units
// (x object radius in metres for metres; 0.1 m in the paper). Edge costs are symmetric.
//
// Methods (PathMethod::kAuto picks by size):
// - n <= 2: trivial.
// - n <= dynamic_programming_up_to (16): dynamic programming over subsets, exact.
// - n <= exact_up_to (60): branch-and-bound on Held-Karp 1-tree bounds, seeded with the
//   heuristic's path; exact with a proof unless the time limit (or node limit) stops it first.
// - larger: the heuristic (nearest neighbour + 2-opt + Or-opt + seeded perturbation, 30 kicks
//   per view over 8 restarts) and the Held-Karp root bound, so its gap is known.
// Measured (benchmarks/path_benchmark.cpp) on 60 views: median ~25 ms, max ~0.5 s CPU, always
// proved. The time limit counts wall time from the call, the heuristic included.
// "optimal" is a claim made only with a proof: lower_bound >= length (1 - 1e-9). Deterministic for
// a given seed; the time limit only decides when branch-and-bound stops.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/path/edge_cost.hpp"
#include "analysis/path/path_costs.hpp"
#include "instances/base/enum_names.hpp"

namespace osvp {

enum class PathMethod { kAuto, kDynamicProgramming, kBranchAndBound, kHeuristic };

inline constexpr EnumNames<PathMethod, 4> kPathMethodNames{{
    {PathMethod::kAuto, "auto"},
    {PathMethod::kDynamicProgramming, "dynamic programming"},
    {PathMethod::kBranchAndBound, "branch-and-bound"},
    {PathMethod::kHeuristic, "heuristic"},
}};

struct PathOptions {
  double time_limit_seconds = 1.0;
  std::int32_t exact_up_to = 60;                // kAuto: exact methods up to this many views
  std::int32_t dynamic_programming_up_to = 16;  // kAuto: dynamic programming up to this many
  PathMethod method = PathMethod::kAuto;
  std::int32_t heuristic_kicks_per_view = 30;    // perturbation rounds of the heuristic, x n
  std::int32_t heuristic_restarts = 8;           // independent runs sharing those rounds
  std::uint64_t seed = 1;                        // of the perturbations
  std::int64_t node_limit = 0;                   // branch-and-bound subproblems, 0 = no limit
  const std::atomic<bool>* interrupt = nullptr;  // set: stop like the time limit
};

struct OpenPath {
  std::vector<std::int32_t> order;  // indices into the input points, order[0] = start
  double length = 0;                // sum of leg_lengths, object units
  double lower_bound = 0;           // no open path from the start is shorter
  bool optimal = false;             // proved: lower_bound >= length (1 - 1e-9)
  bool stopped_early = false;       // branch-and-bound hit the time or node limit
  std::string method;      // "trivial", "dynamic programming", "branch-and-bound", "heuristic"
  std::int64_t nodes = 0;  // DP states or B&B subproblems
  double seconds = 0;
  std::vector<double> leg_lengths;  // leg k: order[k] -> order[k + 1]
  [[nodiscard]] double gap() const { return length > 0 ? (length - lower_bound) / length : 0.0; }
};

const char* path_method_name(PathMethod method);

// Throws InputError on an empty set, a start out of range, a non-finite point or one inside the
// obstacle sphere (naming "view i"), or a bad geometry or option.
OpenPath shortest_open_path(const std::vector<Eigen::Vector3d>& points, std::int32_t start,
                            const PathGeometry& g, const PathOptions& options = {});
// The same on a precomputed symmetric cost matrix.
OpenPath shortest_open_path(const PathCosts& costs, std::int32_t start,
                            const PathOptions& options = {});

// Waypoints of the whole path (edge_waypoints of every leg, joints not repeated).
std::vector<Eigen::Vector3d> path_waypoints(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<std::int32_t>& order,
                                            const PathGeometry& g, double step);

}  // namespace osvp
