#include "solvers/exact/node_search.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/cover_state.hpp"
#include "solvers/exact/search_outcome.hpp"
#include "solvers/greedy.hpp"

namespace osvp {
namespace {

// With fractional costs a better selection must be cheaper by this fraction of the incumbent's
// cost: room for the rounding of a cost sum, far below any cost difference of a real model.
constexpr double kCutoffMargin = 1e-9;
// LP rounding runs at the root and at every this many nodes: it costs a greedy completion,
// which is cheap against a node's LP but not against every node's.
constexpr std::int64_t kRoundingPeriod = 64;

}  // namespace

NodeSearch::NodeSearch(const Instance& model, const SolverOptions& options,
                       std::vector<Fixing> root_fixings)
    : model_(model),
      options_(options),
      root_fixings_(std::move(root_fixings)),
      clock_(options.time_limit_seconds, options.interrupt),
      n_(model.num_columns()),
      integral_costs_(model.has_integral_costs()),
      lp_(model, options.seed),
      domains_(model, &lp_),
      pseudocosts_(model.num_columns()) {}

NodeSearch::NodeSearch(const Instance& model, const SolverOptions& options, NodeSearchStart start)
    : NodeSearch(model, options, std::move(start.root_fixings)) {
  node_limit_ = start.node_limit;
  root_heuristics_ = start.root_heuristics;
  if (start.pseudocosts != nullptr) pseudocosts_ = *start.pseudocosts;
}

double NodeSearch::cutoff() const {
  if (!std::isfinite(incumbent_cost_)) return kLpInfinity;
  return integral_costs_
             ? incumbent_cost_ - 1.0 + kIntegralityTolerance
             : incumbent_cost_ - kCutoffMargin * std::max(1.0, std::abs(incumbent_cost_));
}

SearchResult NodeSearch::run() {
  offer_start_solutions();
  std::vector<Node> stack;
  if (fix_at_root()) {
    stack.push_back(Node{std::nullopt, 0, domains_.trail_size(), 0.0, 0.0, 0});
  } else {
    close_leaf(kLpInfinity);
  }
  const bool stopped = explore(stack);
  return finish(stack, stopped);
}

// Start solutions: the caller's, then greedy.
void NodeSearch::offer_start_solutions() {
  if (options_.initial_solution)
    offer_solution(*options_.initial_solution, IncumbentSource::kInitial);
  CoverState state(model_);
  const GreedyResult g = complete_greedily(state);
  if (g.feasible) offer_solution(g.columns, IncumbentSource::kGreedy);
}

// The model's fixed columns, the region's fixings and what they force; false: the region is
// empty.
bool NodeSearch::fix_at_root() {
  domains_.queue_rows_forced_from_the_start();
  bool ok = true;
  for (ColumnIndex j : model_.fixed_columns) ok = ok && domains_.fix(j, 1);
  for (const Fixing& f : root_fixings_) ok = ok && domains_.fix(f.column, f.value);
  return ok && domains_.propagate();
}

bool NodeSearch::explore(std::vector<Node>& stack) {
  bool at_root = true;
  while (!stack.empty()) {
    if (clock_.expired() || (options_.stop_at_first_solution && std::isfinite(incumbent_cost_)) ||
        (node_limit_ >= 0 && statistics_.nodes >= node_limit_))
      return true;
    const Node node = stack.back();
    stack.pop_back();
    domains_.undo_to(node.trail_mark);
    if (node.parent_bound >= cutoff()) {
      close_leaf(node.parent_bound);
      continue;
    }
    if (node.column && (!domains_.fix(*node.column, node.value) || !domains_.propagate())) {
      close_leaf(kLpInfinity);
      continue;
    }
    ++statistics_.nodes;
    statistics_.max_depth = std::max(statistics_.max_depth, node.depth);
    const Evaluation evaluation = evaluate(node, at_root);
    at_root = false;
    if (evaluation.end == NodeEnd::kTimeLimit) {
      stack.push_back(node);  // still open, with its parent's bound
      return true;
    }
    if (evaluation.end == NodeEnd::kBranch) push_children(stack, node, evaluation);
  }
  return false;
}

// The node's LP, re-solved while reduced-cost fixing or strong branching fixes columns; ends
// with a branching column, a closed node or the time limit.
NodeSearch::Evaluation NodeSearch::evaluate(const Node& node, bool at_root) {
  double bound = node.parent_bound;
  for (;;) {
    const LpStatus status = solve_node_lp(node, at_root, bound);
    if (status == LpStatus::kTimeLimit) return ended(NodeEnd::kTimeLimit, bound);
    if (status == LpStatus::kInfeasible) {
      close_leaf(kLpInfinity);
      return ended(NodeEnd::kClosed, bound);
    }
    if (bound >= cutoff()) {
      close_leaf(bound);
      return ended(NodeEnd::kClosed, bound);
    }
    x_.raw().assign(lp_.x().raw().begin(), lp_.x().raw().end());
    if (status != LpStatus::kOptimal && status != LpStatus::kCutoff) {
      // No LP information: branch on the first free column. With none, the node holds one
      // selection (its columns fixed to one), evaluated exactly instead of by the LP.
      for (ColumnIndex j : index_range<ColumnIndex>(n_))
        if (domains_.is_free(j)) return {NodeEnd::kBranch, bound, j, x_[j]};
      offer_fixed_selection();
      return ended(NodeEnd::kClosed, bound);
    }
    const std::size_t before = domains_.trail_size();
    if (!fix_by_reduced_costs(bound)) {
      close_leaf(kLpInfinity);
      return ended(NodeEnd::kClosed, bound);
    }
    run_heuristics(at_root, bound);
    at_root = false;
    if (bound >= cutoff()) {
      close_leaf(bound);
      return ended(NodeEnd::kClosed, bound);
    }
    if (domains_.trail_size() != before) continue;  // fixings: re-solve
    const BranchChoice choice = choose_branching_column(bound);
    if (choice.choice == Choice::kPruned) return ended(NodeEnd::kClosed, bound);
    if (choice.choice == Choice::kFixed) continue;
    if (choice.choice == Choice::kNone) {
      // Integral LP solution (offered by the heuristics), or only fixed columns are fractional.
      close_leaf(bound);
      return ended(NodeEnd::kClosed, bound);
    }
    return {NodeEnd::kBranch, bound, choice.column, x_[choice.column]};
  }
}

// Solves the node LP and raises `bound` to its safe bound; records the root bound and the
// branching's pseudocost.
LpStatus NodeSearch::solve_node_lp(const Node& node, bool at_root, double& bound) {
  LpSolveLimits limits;
  limits.cutoff = cutoff();
  limits.deadline = &clock_;
  const LpStatus status = lp_.solve(limits);
  if (status == LpStatus::kTimeLimit || status == LpStatus::kInfeasible) return status;
  const bool lp_solved = status == LpStatus::kOptimal || status == LpStatus::kCutoff;
  if (lp_solved) bound = std::max(bound, lp_.safe_lower_bound());
  if (at_root) statistics_.root_bound = bound;
  if (node.column && lp_solved)
    pseudocosts_.record(*node.column, node.value, node.parent_fraction, bound - node.parent_bound);
  return status;
}

bool NodeSearch::fix_by_reduced_costs(double bound) {
  const double limit = cutoff();
  if (!std::isfinite(limit)) return true;
  return domains_.fix_by_reduced_costs(lp_.safe_reduced_costs(), bound, limit);
}

void NodeSearch::run_heuristics(bool at_root, double bound) {
  offer_if_integral();
  if (at_root || statistics_.nodes % kRoundingPeriod == 0) round_lp_solution();
  if (at_root && root_heuristics_) {
    dive_for_solution();
    improve_by_local_search_to(bound);
  }
}

std::vector<std::vector<Fixing>> NodeSearch::open_nodes(const std::vector<Node>& stack) const {
  std::vector<std::vector<Fixing>> out;
  const std::span<const Fixing> trail = domains_.trail();
  for (const Node& node : stack) {
    if (node.parent_bound >= cutoff()) continue;  // closed by its parent's bound
    std::vector<Fixing> fixings(trail.begin(),
                                trail.begin() + static_cast<std::ptrdiff_t>(node.trail_mark));
    if (node.column) fixings.push_back({*node.column, node.value});
    out.push_back(std::move(fixings));
  }
  return out;
}

SearchResult NodeSearch::finish(const std::vector<Node>& stack, bool stopped) {
  double open_bound = std::numeric_limits<double>::infinity();
  for (const Node& node : stack) open_bound = std::min(open_bound, node.parent_bound);
  const double global_bound = std::min({leaf_bound_, open_bound, incumbent_cost_});
  const bool closed = !stopped && stack.empty();
  const bool has_selection = std::isfinite(incumbent_cost_);
  SearchResult result;
  result.solution = solution_from({.has_selection = has_selection,
                                   .columns = incumbent_,
                                   .objective = incumbent_cost_,
                                   .closed = closed,
                                   .bound = global_bound,
                                   .unfinished = why_unfinished(clock_, options_, has_selection),
                                   .infeasible = kProvedInfeasible});
  result.solution.backend = "exact";
  result.solution.seed = options_.seed;
  result.statistics = statistics_;
  result.statistics.lp_iterations = lp_.iterations();
  result.statistics.lazy_rows_added = lp_.lazy_rows_added();
  result.statistics.time_to_proof = closed ? clock_.elapsed() : -1.0;
  result.solution.seconds = clock_.elapsed();
  if (stopped && !clock_.expired() && node_limit_ >= 0 && statistics_.nodes >= node_limit_)
    result.open_nodes = open_nodes(stack);
  return result;
}

double root_lp_bound(const Instance& model, const SolverOptions& options) {
  const Deadline clock(options.time_limit_seconds, options.interrupt);
  NodeLp lp(model, options.seed);
  for (ColumnIndex j : model.fixed_columns) lp.set_bounds(j, 1, 1);
  LpSolveLimits limits;
  limits.deadline = &clock;
  const LpStatus status = lp.solve(limits);
  if (status == LpStatus::kInfeasible) return std::numeric_limits<double>::infinity();
  if (status == LpStatus::kOptimal || status == LpStatus::kCutoff)
    return std::max(0.0, lp.safe_lower_bound());
  return 0.0;
}

}  // namespace osvp
