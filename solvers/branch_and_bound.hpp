// The exact back end: LP-based branch-and-bound that proves optimality or infeasibility.
//
// Model: min c^T x, A x >= d, x_a + x_b <= 1 for conflicts, fixed columns at 1, x binary.
//
// Design, and why:
// - Bounds: the LP relaxation solved by our own dual simplex (solvers/lp/dual_simplex.hpp),
//   warm-started at every node from the previous node's basis, stopped as soon as its safe
//   Lagrangian bound reaches the cutoff. The conflict pairs enter the LP as clique rows
//   sum_{j in Q} x_j <= 1 from a greedy edge-clique cover of the conflict graph: cliques are
//   stronger than pairs and far fewer (neighbouring views conflict in groups).
// - Lazy coverage rows: a model with many more rows than columns (view planning: 300-900 voxel
//   rows on 130 views, of which 60-80 are tight at an LP optimum) starts its LP with the
//   2 x columns shortest rows; after every node LP optimum the rows it violates enter
//   (DualSimplex::add_rows keeps the basis). Every LP bound of the subset is a bound of the
//   model, and an LP optimum is one of the whole LP once no row is violated; each pivot costs
//   O(rows in the LP), so the proofs run on a third of the rows.
// - Every bound used to prune is a safe bound (valid for any duals), every LP infeasibility a
//   verified Farkas ray, and propagation is exact combinatorics, so "optimal" and "infeasible"
//   are proofs, not floating-point opinions.
// - Propagation before each LP: x_j = 1 fixes j's conflict neighbours to 0; a row whose fixed
//   ones plus free columns equal its demand forces its free columns to 1; fewer is infeasible.
// - Reduced-cost fixing with the safe reduced costs against the cutoff; with integral costs the
//   cutoff is incumbent - 1 (every better solution costs at least one less).
// - Branching: reliability branching on pseudocosts, initialized by strong branching (a few
//   dual simplex pivots per candidate); children whose strong-branching bound reaches the
//   cutoff are fixed away at once. Depth-first search: with a good incumbent (greedy, LP
//   rounding, the start solution) the proof explores the same nodes in any order, and DFS keeps
//   one warm LP and no stored bases.
// - Primal heuristics: LP rounding + greedy completion at the root and periodically.
// - Symmetry: orbital branching at the top of the tree (solvers/symmetry.hpp finds the model's
//   column automorphisms; solvers/exact/orbital_branching.hpp builds the chain of regions). Steiner
//   triple covering has groups of order beyond 10^9, and without it stn81 was not proved in 30
//   minutes (6.5 M nodes); with it, in seconds. A model without symmetry pays one colour refinement
//   (at most a few milliseconds on the view-planning models, none of which has a symmetry).
// - Threads: with options.threads >= 2 (the beta search's final optimum) a first search of
//   kSplitAfterNodes nodes, then its open nodes searched at once (solvers/exact/split_regions.hpp),
//   with the same bits for any count above 1.
// - Status: optimal when the search closes (bound = incumbent up to integrality), infeasible
//   when it closes without an incumbent, otherwise feasible/unknown with the best bound over
//   open nodes and pruned leaves.
// The units, in solvers/exact/: row_independence_proof (the check before any LP),
// clique_cover, node_lp (the LP with lazy rows), domain_propagator (propagation, reduced-cost
// fixing, trail), pseudocosts, node_search (the tree), orbital_branching, search_statistics
// (typed statistics and their keys) and search_outcome (the one assembly of a Solution).
#pragma once

#include "solvers/backend.hpp"

namespace osvp {

class BranchAndBoundBackend final : public Backend {
 public:
  [[nodiscard]] std::string name() const override { return "exact"; }
  [[nodiscard]] bool is_exact() const override { return true; }
  [[nodiscard]] bool concurrent_solves() const override { return true; }
  Solution solve(const Instance& model, const SolverOptions& options) override;
};

}  // namespace osvp
