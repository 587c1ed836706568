// The node search of the exact back end: LP-based branch-and-bound over one region of the
// model (all of it, or a region of the orbital branching with some columns fixed at the root).
//
// Model: min c^T x, A x >= d, x_a + x_b <= 1 for conflicts, fixed columns at 1, x binary.
// Each node: propagate its fixing (DomainPropagator), solve the node LP (NodeLp, warm from the
// previous node), prune on the safe bound against the cutoff, fix by reduced costs (and
// re-solve when that fixed something), run the primal heuristics (LP rounding at the root and
// every kRoundingPeriod nodes; diving and local search at the root), then branch on the
// column chosen by reliability branching (Pseudocosts, strong branching for unreliable ones),
// the child with the smaller estimated bound first. Depth-first, one LP.
// Invariants: every bound used to prune is safe (valid for any duals); leaf_bound is the least
// bound of a pruned node, so min(leaf bound, open nodes' bounds, incumbent) bounds the region's
// optimum; the incumbent is always a verified selection (cost_if_feasible).
// The cutoff: with integral costs incumbent - 1 (+ tolerance), since a better selection costs
// at least one less; otherwise incumbent minus a relative kCutoffMargin.
// Costs per node: the warm LP re-solve (each pivot O(rows in the LP)), propagation
// O(rows and conflicts of the fixed columns), strong branching up to 16 short LP solves while
// pseudocosts are unreliable; LP rounding O(nonzeros) every kRoundingPeriod nodes.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "instances/base/deadline.hpp"
#include "solvers/backend.hpp"
#include "solvers/exact/domain_propagator.hpp"
#include "solvers/exact/node_lp.hpp"
#include "solvers/exact/pseudocosts.hpp"
#include "solvers/exact/search_statistics.hpp"

namespace osvp {

// LP values within this of 0 or 1 count as integral. With integral costs the cutoff is
// incumbent - 1 + this: a bound above incumbent - 1 proves that no selection costs less than
// the incumbent, and the margin keeps a bound of exactly incumbent - 1 from pruning.
inline constexpr double kIntegralityTolerance = 1e-6;

// A search's Solution (status, columns, bound, message, back end, seed, seconds; no statistics)
// and its statistics, typed: only the back end's reporting writes them into the Solution.
struct SearchResult {
  Solution solution;
  SearchStatistics statistics;
  // With a node limit that stopped the search: its open nodes, each as the fixings that define
  // it (the search's trail at the node's parent plus the node's branching fixing). With the
  // pruned nodes they partition the region's selections that could beat the incumbent.
  std::vector<std::vector<Fixing>> open_nodes;
};

// How a search starts beyond the model and its options (the split regions of
// solvers/exact/split_regions.hpp set all three).
struct NodeSearchStart {
  std::vector<Fixing> root_fixings;  // a region: columns fixed at the root
  // Stop after this many nodes and return the open nodes (< 0: no limit).
  std::int64_t node_limit = -1;
  // Pseudocosts to start from (copied) instead of none.
  const Pseudocosts* pseudocosts = nullptr;
  // Diving and local search at the root; a region of a split starts from an incumbent that
  // they would rarely improve, and each would pay for them.
  bool root_heuristics = true;
};

// A search of the whole model stopped after `nodes` nodes.
inline NodeSearchStart stopping_after(std::int64_t nodes) {
  NodeSearchStart start;
  start.node_limit = nodes;
  return start;
}

class NodeSearch {
 public:
  // `root_fixings`: columns fixed at the root (a region of the orbital branching).
  NodeSearch(const Instance& model, const SolverOptions& options,
             std::vector<Fixing> root_fixings = {});
  NodeSearch(const Instance& model, const SolverOptions& options, NodeSearchStart start);
  SearchResult run();
  // The pseudocosts learnt so far (after run(): those of the whole search).
  [[nodiscard]] const Pseudocosts& pseudocosts() const { return pseudocosts_; }

 private:
  struct Node {
    std::optional<ColumnIndex> column;  // the branching column (none at the root)
    std::int8_t value = 0;
    std::size_t trail_mark = 0;
    double parent_bound = 0;
    double parent_fraction = 0;  // x of the branching column in the parent's LP
    std::int32_t depth = 0;
  };
  enum class NodeEnd { kTimeLimit, kClosed, kBranch };
  struct Evaluation {
    NodeEnd end = NodeEnd::kClosed;
    double bound = 0;
    ColumnIndex column;   // with kBranch
    double fraction = 0;  // its LP value
  };
  static Evaluation ended(NodeEnd end, double bound) {
    Evaluation e;
    e.end = end;
    e.bound = bound;
    return e;
  }
  enum class Choice { kBranch, kNone, kFixed, kPruned };
  struct BranchChoice {
    Choice choice = Choice::kNone;
    ColumnIndex column;  // with kBranch
  };
  struct Candidate {
    ColumnIndex column;
    double fraction;
    double score;
    bool reliable;
  };

  // The run's steps.
  void offer_start_solutions();
  bool fix_at_root();
  bool explore(std::vector<Node>& stack);  // true when stopped before the tree closed
  [[nodiscard]] std::vector<std::vector<Fixing>> open_nodes(const std::vector<Node>& stack) const;
  Evaluation evaluate(const Node& node, bool at_root);
  LpStatus solve_node_lp(const Node& node, bool at_root, double& bound);
  bool fix_by_reduced_costs(double bound);
  void run_heuristics(bool at_root, double bound);
  SearchResult finish(const std::vector<Node>& stack, bool stopped);

  // Branching (node_search_branching.cpp).
  std::vector<Candidate> branching_candidates() const;
  BranchChoice choose_branching_column(double bound);
  double strong_branch(ColumnIndex column, std::int8_t value);
  void push_children(std::vector<Node>& stack, const Node& node, const Evaluation& evaluation);

  // Primal heuristics (node_search_heuristics.cpp).
  void offer_solution(const std::vector<ColumnIndex>& columns, IncumbentSource source);
  void offer_fixed_selection();
  void offer_if_integral();
  void round_lp_solution();
  void dive_for_solution();
  void improve_by_local_search_to(double bound);

  [[nodiscard]] double cutoff() const;
  void close_leaf(double bound) { leaf_bound_ = std::min(leaf_bound_, bound); }

  const Instance& model_;
  const SolverOptions& options_;
  std::vector<Fixing> root_fixings_;
  std::int64_t node_limit_ = -1;
  bool root_heuristics_ = true;
  Deadline clock_;
  std::int32_t n_;
  bool integral_costs_;
  NodeLp lp_;
  DomainPropagator domains_;
  Pseudocosts pseudocosts_;
  DualSimplex::Snapshot snapshot_, dive_snapshot_;
  ColumnVector<double> x_;  // the node's LP solution, as it was before reduced-cost fixing
  double incumbent_cost_ = std::numeric_limits<double>::infinity();
  std::vector<ColumnIndex> incumbent_;
  double leaf_bound_ = std::numeric_limits<double>::infinity();
  SearchStatistics statistics_;
};

// The LP bound of the whole model (fixed columns at one), valid in every region of it; 0 when
// the LP is not solved within options.time_limit_seconds, +inf when it is infeasible.
double root_lp_bound(const Instance& model, const SolverOptions& options);

}  // namespace osvp
