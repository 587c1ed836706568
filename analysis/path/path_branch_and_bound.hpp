// Exact open path by branch-and-bound on Held-Karp 1-tree bounds (see path_one_tree.hpp).
//
// Depth-first search over edge-fixing subproblems, started with the heuristic's path as the
// incumbent (upper bound UB). At each subproblem the subgradient ascent (warm-started from the
// parent's multipliers) either closes it (bound >= UB (1 - 1e-9), no tour, or its lightest
// 1-tree is a tour: optimal for it, offered as incumbent) or leaves it open. An open subproblem
// first fixes edges by reduced costs (path_reduced_cost.hpp: exclusions and inclusions that no
// path below the level can contradict) and, when that changed something, resumes the ascent (at
// most twice); then it branches at a view i of largest degree (> 2) in the 1-tree on its two
// lightest free 1-tree edges e1, e2 (Volgenant and Jonker 1982): {e1 out}, {e1 in, e2 out},
// {e1 in, e2 in} (or {e1 out}, {e1 in} when i already has an included edge): a partition, so no
// tour is lost. Edge fixings are propagated (EdgeStates::propagate) before a child is kept. The
// most constrained child is searched first. Ascents below the root are short (20 iterations from
// the parent's multipliers): on 60-view sets that gave the least work in total (measured against
// 2n + 20 iterations, other branching orders and end-first branching).
//
// Typical size: the Held-Karp bound of these open paths is 0-2.6 % below the optimum on 60 views
// (lattice-like view sets have many near-equal edges); 20-30 subproblems on median, up to ~2500.
//
// Proof: every closed subproblem has a bound >= the UB of its time, hence >= the final UB
// (1 - 1e-9); the returned lower bound is min(UB, every closed bound, every still-open
// subproblem's parent bound). When the search completes, lower_bound >= length (1 - 1e-9): the
// path is optimal within that relative tolerance. On the deadline or node limit it stops with the
// incumbent and the bound over the open subproblems.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/path/path_costs.hpp"
#include "instances/base/deadline.hpp"

namespace osvp {

// Relative tolerance of the optimality proof: bound >= length (1 - kPathProofTolerance).
constexpr double kPathProofTolerance = 1e-9;

struct BranchAndBoundPath {
  std::vector<std::int32_t> order;
  double length = 0;
  double lower_bound = 0;
  double root_bound = 0;               // the Held-Karp bound of the root
  bool completed = false;              // the search closed every subproblem
  std::int64_t nodes = 0;              // subproblems evaluated
  std::int64_t ascent_iterations = 0;  // 1-trees computed
};

// `initial_order` (an open path from `start`) is the first incumbent. node_limit <= 0: none.
// costs.size() >= 3.
BranchAndBoundPath branch_and_bound_open_path(const PathCosts& costs, std::int32_t start,
                                              std::vector<std::int32_t> initial_order,
                                              const Deadline& deadline,
                                              std::int64_t node_limit = 0);

struct HeldKarpBound {
  double bound = 0;
  std::vector<std::int32_t> order;  // when a lightest 1-tree was a tour: an optimal path
};

// The Held-Karp bound of the whole problem (the root ascent alone), for the heuristic's gap.
// `upper_bound` is a path length (it sets the step sizes and stops the ascent when reached).
HeldKarpBound held_karp_open_path_bound(const PathCosts& costs, std::int32_t start,
                                        double upper_bound, const Deadline& deadline);

}  // namespace osvp
