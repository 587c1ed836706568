// The exact search on two or more threads: a first search, then its open nodes searched at once.
//
// Phase 1: one node search (solvers/exact/node_search.hpp) over the whole model, stopped after
// kSplitAfterNodes nodes. When it closes (or stops at the time limit) that is the result, the
// same as on one thread. Otherwise its open nodes become regions: node k is the fixings of the
// trail at its parent plus its branching fixing, and the open nodes with the nodes already
// pruned partition the selections that could beat the incumbent.
// Phase 2: `threads` workers take the regions in order; each region is its own node search from
// phase 1's incumbent and pseudocosts, without the root's diving and local search.
// Invariants: phase 1 is deterministic and a region's search depends only on the model, its
// fixings and phase 1's incumbent and pseudocosts (no incumbent passes between regions while
// they run), so the result is the same bits whatever the timing and the number of threads: the
// cheapest region optimum, the earliest region on ties, phase 1's incumbent unless a region beats
// it; optimal (or infeasible) only when every region closed; otherwise the bound is the least of
// phase 1's bound and the bounds of the regions not proved infeasible.
// Why: the proofs that take long (the beta search's final optimum of a known incumbent) have
// large trees whose subtrees are independent once the incumbent is known; small trees close in
// phase 1 and pay nothing.
// Costs: phase 1's nodes, then one node LP set-up and root per region plus its nodes.
#pragma once

#include <cstdint>

#include "instances/base/deadline.hpp"
#include "solvers/backend.hpp"
#include "solvers/exact/node_search.hpp"

namespace osvp {

// Phase 1's nodes: enough that most view-planning proofs close in it, few enough that a long
// proof is split early.
inline constexpr std::int64_t kSplitAfterNodes = 64;

// The search of the header on options.threads (>= 2) threads, phase 1 stopped after
// `first_nodes` nodes (tests split small trees with a smaller value).
SearchResult search_split(const Instance& model, const SolverOptions& options,
                          const Deadline& clock, std::int64_t first_nodes = kSplitAfterNodes);

}  // namespace osvp
