#include "solvers/branch_and_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "instances/base/deadline.hpp"
#include "solvers/cover_state.hpp"
#include "solvers/greedy.hpp"
#include "solvers/independence_bound.hpp"
#include "solvers/local_search.hpp"
#include "solvers/lp/dual_simplex.hpp"
#include "solvers/symmetry.hpp"

namespace osvp {

std::vector<std::vector<ColumnIndex>> conflict_clique_cover(const Instance& instance) {
  std::vector<std::int64_t> start;
  std::vector<ColumnIndex> adjacent;
  build_conflict_adjacency(instance, start, adjacent);
  const auto n = static_cast<std::size_t>(instance.num_columns());
  auto neighbors = [&](std::size_t j) {
    return std::span<const ColumnIndex>(adjacent.data() + start[j], adjacent.data() + start[j + 1]);
  };
  std::vector<std::vector<char>> is_adjacent;  // dense only while n is small
  auto adjacent_to = [&](ColumnIndex a, ColumnIndex b) {
    const auto nb = neighbors(static_cast<std::size_t>(a.value()));
    return std::binary_search(nb.begin(), nb.end(), b);
  };
  for (std::size_t j = 0; j < n; ++j)
    std::sort(adjacent.begin() + start[j], adjacent.begin() + start[j + 1]);
  std::vector<std::vector<ColumnIndex>> cliques;
  std::vector<std::vector<char>> covered(n);
  for (std::size_t j = 0; j < n; ++j) covered[j].assign(neighbors(j).size(), 0);
  auto mark = [&](ColumnIndex a, ColumnIndex b) {
    const auto nb = neighbors(static_cast<std::size_t>(a.value()));
    const auto it = std::lower_bound(nb.begin(), nb.end(), b);
    covered[static_cast<std::size_t>(a.value())][static_cast<std::size_t>(it - nb.begin())] = 1;
  };
  for (const auto& pair : instance.conflicts) {
    const auto nb = neighbors(static_cast<std::size_t>(pair.first.value()));
    const auto it = std::lower_bound(nb.begin(), nb.end(), pair.second);
    if (covered[static_cast<std::size_t>(pair.first.value())]
               [static_cast<std::size_t>(it - nb.begin())])
      continue;
    std::vector<ColumnIndex> clique{pair.first, pair.second};
    // Grow with common neighbours, preferring those that cover the most uncovered pairs.
    std::vector<ColumnIndex> candidates;
    for (ColumnIndex c : nb)
      if (c != pair.second && adjacent_to(pair.second, c)) candidates.push_back(c);
    while (!candidates.empty()) {
      ColumnIndex best = candidates.front();
      std::size_t best_gain = 0;
      for (ColumnIndex c : candidates) {
        std::size_t gain = 0;
        for (ColumnIndex q : clique) {
          const auto nq = neighbors(static_cast<std::size_t>(q.value()));
          const auto at = std::lower_bound(nq.begin(), nq.end(), c);
          gain += covered[static_cast<std::size_t>(q.value())]
                         [static_cast<std::size_t>(at - nq.begin())]
                      ? 0
                      : 1;
        }
        if (gain > best_gain) {
          best_gain = gain;
          best = c;
        }
      }
      clique.push_back(best);
      std::vector<ColumnIndex> next;
      for (ColumnIndex c : candidates)
        if (c != best && adjacent_to(best, c)) next.push_back(c);
      candidates.swap(next);
    }
    std::sort(clique.begin(), clique.end());
    for (std::size_t a = 0; a < clique.size(); ++a)
      for (std::size_t b = 0; b < clique.size(); ++b)
        if (a != b) mark(clique[a], clique[b]);
    cliques.push_back(std::move(clique));
  }
  return cliques;
}

namespace {

constexpr double kIntegralityTolerance = 1e-6;
// Strong branching: at most this many unreliable candidates per node, stop after this many
// without improvement, between these many dual simplex pivots per child (a tenth of the
// columns, clamped: the view-planning models of 100-150 columns show a child's bound within a
// few pivots or not at all: 40 there cost 40 % more LP iterations per proof, while the
// OR-Library models of thousands of columns need the 40); pseudocosts are reliable after this
// many observations per direction (measured on view-planning and OR-Library instances).
constexpr int kStrongBranchingCandidates = 8;
constexpr int kStrongBranchingLookahead = 4;
constexpr int kStrongBranchingMinPivots = 15;
constexpr int kStrongBranchingMaxPivots = 40;
constexpr int kReliability = 2;
// Lazy coverage rows (Search::build_lp): the LP starts with this many rows per column, and a
// row enters when the LP solution misses its demand by more than the tolerance. At an LP optimum
// of a view-planning model about 60-80 of its 300-900 voxel rows are tight.
constexpr int kLazyRowsPerColumn = 2;
constexpr double kLazyRowTolerance = 1e-7;

struct TrailEntry {
  std::int32_t column;
  std::int8_t value;  // the value it was fixed to
};

struct Node {
  std::int32_t column = -1;  // branching column (-1 at the root)
  std::int8_t value = 0;
  std::size_t trail_mark = 0;
  double parent_bound = 0;
  double parent_fraction = 0;  // x of the branching column in the parent's LP
  std::int32_t depth = 0;
};

// Why a search ended before closing its tree, with or without a solution in hand.
std::string why_unfinished(const Deadline& clock, const SolverOptions& options, bool has_solution) {
  if (!has_solution)
    return clock.interrupted() ? "interrupted without a solution"
                               : "time limit reached without a solution";
  return clock.interrupted()              ? "interrupted"
         : options.stop_at_first_solution ? "stopped at the first solution"
                                          : "time limit reached";
}

class Search {
 public:
  // `root_fixings`: columns fixed at the root (a region of the orbital branching, below).
  Search(const Instance& model, const SolverOptions& options,
         std::vector<TrailEntry> root_fixings = {})
      : model_(model),
        options_(options),
        root_fixings_(std::move(root_fixings)),
        clock_(options.time_limit_seconds, options.interrupt),
        n_(model.num_columns()),
        integral_costs_(model.has_integral_costs()) {}

  Solution run();
  // The LP bound of the whole model (fixed columns at one): valid for every region of it; 0
  // when the LP is not solved in time, +inf when it is infeasible.
  double root_lp_bound();

 private:
  SparseLp build_lp();
  std::int32_t add_violated_rows();
  LpStatus solve_lp(const LpSolveLimits& limits);
  double cutoff() const {
    if (!std::isfinite(incumbent_cost_)) return kLpInfinity;
    return integral_costs_ ? incumbent_cost_ - 1.0 + kIntegralityTolerance
                           : incumbent_cost_ - 1e-9 * std::max(1.0, std::abs(incumbent_cost_));
  }
  bool fix(std::int32_t column, std::int8_t value);
  bool propagate();
  void undo_to(std::size_t mark);
  bool is_free(std::int32_t j) const {
    return lo_[static_cast<std::size_t>(j)] == 0 && up_[static_cast<std::size_t>(j)] == 1;
  }
  void offer_solution(const std::vector<ColumnIndex>& columns, const char* source);
  void round_lp_solution(std::span<const double> x);
  void improve_by_local_search_to(double bound);
  void dive_for_solution();
  bool reduced_cost_fixing(double bound);
  std::int32_t choose_branching_column(std::span<const double> x, double bound,
                                       bool& fixed_something, bool& node_pruned);
  double strong_branch(std::int32_t column, std::int8_t value);
  void record_pseudocost(std::int32_t column, std::int8_t value, double fraction, double gain);
  double pseudocost_estimate(std::int32_t column, std::int8_t value, double fraction) const;
  void close_leaf(double bound) { leaf_bound_ = std::min(leaf_bound_, bound); }

  const Instance& model_;
  const SolverOptions& options_;
  std::vector<TrailEntry> root_fixings_;
  Deadline clock_;
  std::int32_t n_;
  bool integral_costs_;
  std::unique_ptr<DualSimplex> lp_;
  std::vector<std::uint8_t> row_in_lp_;  // per model row: its coverage row is in lp_
  DualSimplex::Snapshot snapshot_, dive_snapshot_;
  std::vector<std::int64_t> conflict_start_;
  std::vector<ColumnIndex> conflict_adjacent_;
  // Domain of each column and per-row counts of columns fixed to one and free.
  std::vector<std::int8_t> lo_, up_;
  std::vector<std::int32_t> ones_, free_;
  std::vector<TrailEntry> trail_;
  std::vector<std::int32_t> forced_rows_;
  // Incumbent.
  double incumbent_cost_ = std::numeric_limits<double>::infinity();
  std::vector<ColumnIndex> incumbent_;
  double time_first_incumbent_ = -1, time_best_incumbent_ = -1;
  std::string incumbent_source_;
  // Pseudocosts: sum of per-unit gains and counts, down (0) and up (1).
  std::vector<double> pc_sum_[2];
  std::vector<std::int32_t> pc_count_[2];
  double leaf_bound_ = std::numeric_limits<double>::infinity();
  std::int64_t nodes_ = 0, strong_branchings_ = 0, heuristic_calls_ = 0, lazy_rows_added_ = 0;
  std::int32_t max_depth_ = 0;
  double root_bound_ = 0;
};

SparseLp Search::build_lp() {
  SparseLp lp;
  lp.num_columns = n_;
  for (ColumnIndex j : index_range<ColumnIndex>(n_)) {
    lp.cost.push_back(model_.cost[j]);
    lp.column_lower.push_back(0.0);
    lp.column_upper.push_back(1.0);
  }
  // Lazy coverage rows: a model with more than kLazyRowsPerColumn rows per column starts with
  // that many of its shortest rows (the hardest to cover) and gets the others when an LP
  // solution violates them (add_violated_rows).
  std::vector<RowIndex> rows;
  for (RowIndex i : index_range<RowIndex>(model_.num_rows()))
    if (model_.demand[i] > 0) rows.push_back(i);
  const std::size_t initial = static_cast<std::size_t>(kLazyRowsPerColumn) * n_;
  if (rows.size() > initial) {
    std::stable_sort(rows.begin(), rows.end(), [&](RowIndex a, RowIndex b) {
      return model_.matrix.row_size(a) < model_.matrix.row_size(b);
    });
    rows.resize(initial);
    std::sort(rows.begin(), rows.end());
  }
  row_in_lp_.assign(static_cast<std::size_t>(model_.num_rows()), 0);
  std::vector<std::int32_t> cols;
  std::vector<double> ones;
  for (RowIndex i : rows) {
    row_in_lp_[static_cast<std::size_t>(i.value())] = 1;
    cols.clear();
    for (ColumnIndex j : model_.matrix.columns_of(i)) cols.push_back(j.value());
    ones.assign(cols.size(), 1.0);
    lp.add_row(cols, ones, model_.demand[i], kLpInfinity);
  }
  for (const auto& clique : conflict_clique_cover(model_)) {
    cols.clear();
    for (ColumnIndex j : clique) cols.push_back(j.value());
    ones.assign(cols.size(), 1.0);
    lp.add_row(cols, ones, -kLpInfinity, 1.0);
  }
  return lp;
}

std::int32_t Search::add_violated_rows() {
  const std::span<const double> x = lp_->x();
  SparseLp rows;
  rows.num_columns = n_;
  std::vector<std::int32_t> cols;
  std::vector<double> ones;
  for (RowIndex i : index_range<RowIndex>(model_.num_rows())) {
    const auto r = static_cast<std::size_t>(i.value());
    if (row_in_lp_[r] || model_.demand[i] <= 0) continue;
    double activity = 0;
    for (ColumnIndex j : model_.matrix.columns_of(i))
      activity += x[static_cast<std::size_t>(j.value())];
    if (activity >= model_.demand[i] - kLazyRowTolerance) continue;
    cols.clear();
    for (ColumnIndex j : model_.matrix.columns_of(i)) cols.push_back(j.value());
    ones.assign(cols.size(), 1.0);
    rows.add_row(cols, ones, model_.demand[i], kLpInfinity);
    row_in_lp_[r] = 1;
  }
  lp_->add_rows(rows);
  lazy_rows_added_ += rows.num_rows();
  return rows.num_rows();
}

// An LP optimum satisfies every coverage row, the lazy ones included; the other outcomes
// (bound, cutoff, infeasibility) hold for the rows in the LP and so for the model.
LpStatus Search::solve_lp(const LpSolveLimits& limits) {
  for (;;) {
    const LpStatus status = lp_->solve(limits);
    if (status != LpStatus::kOptimal || add_violated_rows() == 0) return status;
  }
}

bool Search::fix(std::int32_t column, std::int8_t value) {
  const auto j = static_cast<std::size_t>(column);
  if (value == 1) {
    if (up_[j] == 0) return false;
    if (lo_[j] == 1) return true;
    lo_[j] = 1;
  } else {
    if (lo_[j] == 1) return false;
    if (up_[j] == 0) return true;
    up_[j] = 0;
  }
  trail_.push_back({column, value});
  lp_->set_column_bounds(column, lo_[j], up_[j]);
  bool ok = true;
  for (RowIndex i : model_.matrix.rows_of(ColumnIndex(column))) {
    const auto r = static_cast<std::size_t>(i.value());
    --free_[r];
    if (value == 1) {
      ++ones_[r];
    } else if (ones_[r] + free_[r] <= model_.demand[i]) {
      if (ones_[r] + free_[r] < model_.demand[i])
        ok = false;
      else if (free_[r] > 0)
        forced_rows_.push_back(i.value());
    }
  }
  if (!ok) return false;
  if (value == 1) {
    for (std::int64_t e = conflict_start_[j]; e < conflict_start_[j + 1]; ++e)
      if (!fix(conflict_adjacent_[static_cast<std::size_t>(e)].value(), 0)) return false;
  }
  return true;
}

bool Search::propagate() {
  while (!forced_rows_.empty()) {
    const RowIndex i(forced_rows_.back());
    forced_rows_.pop_back();
    for (ColumnIndex j : model_.matrix.columns_of(i)) {
      if (is_free(j.value()) && !fix(j.value(), 1)) {
        forced_rows_.clear();
        return false;
      }
    }
  }
  return true;
}

void Search::undo_to(std::size_t mark) {
  forced_rows_.clear();
  while (trail_.size() > mark) {
    const TrailEntry e = trail_.back();
    trail_.pop_back();
    const auto j = static_cast<std::size_t>(e.column);
    if (e.value == 1) {
      lo_[j] = 0;
    } else {
      up_[j] = 1;
    }
    for (RowIndex i : model_.matrix.rows_of(ColumnIndex(e.column))) {
      const auto r = static_cast<std::size_t>(i.value());
      ++free_[r];
      if (e.value == 1) --ones_[r];
    }
    lp_->set_column_bounds(e.column, lo_[j], up_[j]);
  }
}

void Search::offer_solution(const std::vector<ColumnIndex>& columns, const char* source) {
  const std::optional<double> feasible = cost_if_feasible(model_, columns);
  if (!feasible) return;
  const double cost = *feasible;
  if (cost < incumbent_cost_ - 1e-12 * std::max(1.0, std::abs(cost))) {
    incumbent_cost_ = cost;
    incumbent_ = columns;
    std::sort(incumbent_.begin(), incumbent_.end());
    incumbent_source_ = source;
    time_best_incumbent_ = clock_.elapsed();
    if (time_first_incumbent_ < 0) time_first_incumbent_ = time_best_incumbent_;
  }
}

void Search::round_lp_solution(std::span<const double> x) {
  ++heuristic_calls_;
  CoverState state(model_);
  for (ColumnIndex j : model_.fixed_columns) state.select(j);
  std::vector<std::int32_t> order;
  for (std::int32_t j = 0; j < n_; ++j)
    if (x[static_cast<std::size_t>(j)] >= 0.5) order.push_back(j);
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return x[static_cast<std::size_t>(a)] != x[static_cast<std::size_t>(b)]
               ? x[static_cast<std::size_t>(a)] > x[static_cast<std::size_t>(b)]
               : a < b;
  });
  for (std::int32_t j : order) {
    const ColumnIndex c(j);
    if (!state.is_selected(c) && state.conflicts_with_selection(c) == 0) state.select(c);
  }
  const GreedyResult result = complete_greedily(state);
  if (result.feasible) offer_solution(result.columns, "lp-rounding");
}

void Search::dive_for_solution() {
  // LP diving: fix the free column with the largest fractional value to 1, propagate (its
  // conflict neighbours go to 0), re-solve, until the LP is integral. When a fixing makes the
  // LP infeasible the dive backs up and sets that column to 0 instead (a few times at most).
  // Tight conflict models defeat greedy completion; the LP knows which views fit together.
  ++heuristic_calls_;
  const std::size_t mark = trail_.size();
  lp_->save(dive_snapshot_);
  struct Step {
    std::size_t mark;
    std::int32_t column;
  };
  std::vector<Step> steps;
  int backtracks = 0;
  auto back_up = [&]() {  // undo the last 1-fixing and try 0; false when nothing is left
    while (!steps.empty() && backtracks < 8) {
      const Step last = steps.back();
      steps.pop_back();
      ++backtracks;
      undo_to(last.mark);
      if (fix(last.column, 0) && propagate()) return true;
    }
    return false;
  };
  for (std::int32_t round = 0; round < 4 * n_; ++round) {
    LpSolveLimits limits;
    limits.cutoff = cutoff();
    limits.deadline = &clock_;
    limits.max_iterations = 500;
    const LpStatus status = lp_->solve(limits);
    if (status == LpStatus::kInfeasible || status == LpStatus::kCutoff) {
      if (back_up()) continue;
      break;
    }
    if (status != LpStatus::kOptimal) break;
    const auto x = lp_->x();
    std::int32_t best = -1;
    double best_value = -1;
    for (std::int32_t j = 0; j < n_; ++j) {
      const double v = x[static_cast<std::size_t>(j)];
      if (is_free(j) && v > kIntegralityTolerance && v < 1 - kIntegralityTolerance &&
          v > best_value) {
        best_value = v;
        best = j;
      }
    }
    if (best < 0) {
      std::vector<ColumnIndex> columns;
      for (std::int32_t j = 0; j < n_; ++j)
        if (x[static_cast<std::size_t>(j)] > 0.5) columns.emplace_back(j);
      offer_solution(columns, "lp-diving");
      break;
    }
    steps.push_back({trail_.size(), best});
    if (!fix(best, 1) || !propagate()) {
      if (back_up()) continue;
      break;
    }
  }
  undo_to(mark);
  lp_->restore(dive_snapshot_);
}

void Search::improve_by_local_search_to(double bound) {
  // A budget of moves, not of time, keeps the search reproducible; it stops early when it meets
  // the root bound (then the proof is immediate).
  const double target = integral_costs_ ? std::ceil(bound - kIntegralityTolerance) : bound;
  if (incumbent_cost_ <= target) return;
  LocalSearchOptions o;
  o.seed = options_.seed;
  o.move_budget = std::min<std::int64_t>(20000, 2000 + 20 * static_cast<std::int64_t>(n_));
  o.time_limit_seconds = std::max(0.0, clock_.remaining());
  o.interrupt = clock_.interrupt_flag();
  o.target_objective = target;
  const LocalSearchResult r = improve_by_local_search(model_, incumbent_, o);
  if (r.feasible) offer_solution(r.columns, "local-search");
}

bool Search::reduced_cost_fixing(double bound) {
  const double limit = cutoff();
  if (!std::isfinite(limit)) return true;
  const std::vector<double> rc = lp_->safe_reduced_costs();
  for (std::int32_t j = 0; j < n_; ++j) {
    if (!is_free(j)) continue;
    const double d = rc[static_cast<std::size_t>(j)];
    if (d > 0 && bound + d >= limit) {
      if (!fix(j, 0)) return false;
    } else if (d < 0 && bound - d >= limit) {
      if (!fix(j, 1)) return false;
    }
  }
  return propagate();
}

void Search::record_pseudocost(std::int32_t column, std::int8_t value, double fraction,
                               double gain) {
  const double unit = value == 1 ? 1.0 - fraction : fraction;
  if (unit < 1e-9) return;
  pc_sum_[value][static_cast<std::size_t>(column)] += std::max(0.0, gain) / unit;
  ++pc_count_[value][static_cast<std::size_t>(column)];
}

double Search::pseudocost_estimate(std::int32_t column, std::int8_t value, double fraction) const {
  const auto j = static_cast<std::size_t>(column);
  double per_unit;
  if (pc_count_[value][j] > 0) {
    per_unit = pc_sum_[value][j] / pc_count_[value][j];
  } else {  // average over all columns with data, 1 when none
    double s = 0;
    std::int64_t c = 0;
    for (std::size_t k = 0; k < pc_sum_[value].size(); ++k) {
      s += pc_sum_[value][k];
      c += pc_count_[value][k];
    }
    per_unit = c > 0 ? s / static_cast<double>(c) : 1.0;
  }
  return per_unit * (value == 1 ? 1.0 - fraction : fraction);
}

double Search::strong_branch(std::int32_t column, std::int8_t value) {
  ++strong_branchings_;
  lp_->save(snapshot_);
  lp_->set_column_bounds(column, value, value);
  LpSolveLimits limits;
  limits.max_iterations = std::clamp(n_ / 10, kStrongBranchingMinPivots, kStrongBranchingMaxPivots);
  limits.cutoff = cutoff();
  limits.deadline = &clock_;
  const LpStatus status = lp_->solve(limits);
  const double bound = status == LpStatus::kInfeasible ? kLpInfinity : lp_->safe_lower_bound();
  lp_->restore(snapshot_);
  return bound;
}

std::int32_t Search::choose_branching_column(std::span<const double> x, double bound,
                                             bool& fixed_something, bool& node_pruned) {
  fixed_something = false;
  node_pruned = false;
  struct Candidate {
    std::int32_t column;
    double fraction;
    double score;
    bool reliable;
  };
  std::vector<Candidate> candidates;
  for (std::int32_t j = 0; j < n_; ++j) {
    if (!is_free(j)) continue;
    const double f = x[static_cast<std::size_t>(j)];
    if (f <= kIntegralityTolerance || f >= 1 - kIntegralityTolerance) continue;
    const double down = pseudocost_estimate(j, 0, f), up = pseudocost_estimate(j, 1, f);
    const bool reliable = std::min(pc_count_[0][static_cast<std::size_t>(j)],
                                   pc_count_[1][static_cast<std::size_t>(j)]) >= kReliability;
    candidates.push_back({j, f, std::max(down, 1e-6) * std::max(up, 1e-6), reliable});
  }
  if (candidates.empty()) return -1;
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.score != b.score ? a.score > b.score : a.column < b.column;
  });
  std::int32_t best = candidates.front().column;
  double best_score = -1;
  int strong = 0, since_improvement = 0;
  const double limit = cutoff();
  for (const Candidate& c : candidates) {
    double score = c.score;
    if (!c.reliable && strong < kStrongBranchingCandidates &&
        since_improvement < kStrongBranchingLookahead) {
      ++strong;
      const double down = strong_branch(c.column, 0);
      const double up = strong_branch(c.column, 1);
      record_pseudocost(c.column, 0, c.fraction, std::min(down, bound + 1e6) - bound);
      record_pseudocost(c.column, 1, c.fraction, std::min(up, bound + 1e6) - bound);
      const bool down_dead = down >= limit, up_dead = up >= limit;
      if (down_dead && up_dead) {
        close_leaf(std::min(down, up));
        node_pruned = true;
        return -1;
      }
      if (down_dead || up_dead) {
        if (down_dead) close_leaf(down);
        if (up_dead) close_leaf(up);
        fixed_something = true;
        if (!fix(c.column, down_dead ? 1 : 0) || !propagate()) node_pruned = true;
        return -1;
      }
      score = std::max(down - bound, 1e-6) * std::max(up - bound, 1e-6);
    }
    if (score > best_score) {
      best_score = score;
      best = c.column;
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
  }
  return best;
}

double Search::root_lp_bound() {
  lp_ = std::make_unique<DualSimplex>(build_lp(), options_.seed);
  for (ColumnIndex j : model_.fixed_columns) lp_->set_column_bounds(j.value(), 1, 1);
  LpSolveLimits limits;
  limits.deadline = &clock_;
  const LpStatus status = solve_lp(limits);
  if (status == LpStatus::kInfeasible) return std::numeric_limits<double>::infinity();
  if (status == LpStatus::kOptimal || status == LpStatus::kCutoff)
    return std::max(0.0, lp_->safe_lower_bound());
  return 0.0;
}

Solution Search::run() {
  Solution s;
  s.backend = "exact";
  s.seed = options_.seed;
  build_conflict_adjacency(model_, conflict_start_, conflict_adjacent_);
  lo_.assign(static_cast<std::size_t>(n_), 0);
  up_.assign(static_cast<std::size_t>(n_), 1);
  ones_.assign(static_cast<std::size_t>(model_.num_rows()), 0);
  free_.resize(static_cast<std::size_t>(model_.num_rows()));
  for (RowIndex i : index_range<RowIndex>(model_.num_rows()))
    free_[static_cast<std::size_t>(i.value())] = model_.matrix.row_size(i);
  for (auto& v : pc_sum_) v.assign(static_cast<std::size_t>(n_), 0.0);
  for (auto& v : pc_count_) v.assign(static_cast<std::size_t>(n_), 0);
  lp_ = std::make_unique<DualSimplex>(build_lp(), options_.seed);

  // Start solutions: the caller's, then greedy.
  if (options_.initial_solution) offer_solution(*options_.initial_solution, "initial");
  {
    CoverState state(model_);
    const GreedyResult g = complete_greedily(state);
    if (g.feasible) offer_solution(g.columns, "greedy");
  }

  bool root_ok = true;
  for (RowIndex i : index_range<RowIndex>(model_.num_rows())) {
    if (model_.demand[i] > 0 && model_.matrix.row_size(i) == model_.demand[i])
      forced_rows_.push_back(i.value());
  }
  for (ColumnIndex j : model_.fixed_columns) root_ok = root_ok && fix(j.value(), 1);
  for (const TrailEntry& f : root_fixings_) root_ok = root_ok && fix(f.column, f.value);
  root_ok = root_ok && propagate();

  std::vector<Node> stack;
  bool timed_out = false;
  if (!root_ok) {
    close_leaf(kLpInfinity);
  } else {
    stack.push_back(Node{-1, 0, trail_.size(), 0.0, 0.0, 0});
  }
  bool at_root = true;
  while (!stack.empty()) {
    if (clock_.expired() || (options_.stop_at_first_solution && std::isfinite(incumbent_cost_))) {
      timed_out = true;
      break;
    }
    const Node node = stack.back();
    stack.pop_back();
    undo_to(node.trail_mark);
    if (node.parent_bound >= cutoff()) {
      close_leaf(node.parent_bound);
      continue;
    }
    if (node.column >= 0 && (!fix(node.column, node.value) || !propagate())) {
      close_leaf(kLpInfinity);
      continue;
    }
    ++nodes_;
    max_depth_ = std::max(max_depth_, node.depth);
    double bound = node.parent_bound;
    bool pruned = false;
    std::int32_t branch_column = -1;
    std::vector<double> x;
    for (;;) {  // evaluate the node; repeated when fixings change the LP
      LpSolveLimits limits;
      limits.cutoff = cutoff();
      limits.deadline = &clock_;
      const LpStatus status = solve_lp(limits);
      if (status == LpStatus::kTimeLimit) {
        stack.push_back(node);  // still open, with its parent's bound
        timed_out = true;
        break;
      }
      if (status == LpStatus::kInfeasible) {
        close_leaf(kLpInfinity);
        pruned = true;
        break;
      }
      const bool lp_solved = status == LpStatus::kOptimal || status == LpStatus::kCutoff;
      if (lp_solved) bound = std::max(bound, lp_->safe_lower_bound());
      if (at_root) root_bound_ = bound;
      if (node.column >= 0 && lp_solved)
        record_pseudocost(node.column, node.value, node.parent_fraction, bound - node.parent_bound);
      if (bound >= cutoff()) {
        close_leaf(bound);
        pruned = true;
        break;
      }
      x.assign(lp_->x().begin(), lp_->x().end());
      if (!lp_solved) {  // no LP information: branch on the first free column
        for (std::int32_t j = 0; j < n_ && branch_column < 0; ++j)
          if (is_free(j)) branch_column = j;
        break;
      }
      const std::size_t before = trail_.size();
      if (!reduced_cost_fixing(bound)) {
        close_leaf(kLpInfinity);
        pruned = true;
        break;
      }
      bool all_integral = true;
      for (std::int32_t j = 0; j < n_ && all_integral; ++j) {
        const double v = x[static_cast<std::size_t>(j)];
        all_integral = v <= kIntegralityTolerance || v >= 1 - kIntegralityTolerance;
      }
      if (all_integral) {
        std::vector<ColumnIndex> columns;
        for (std::int32_t j = 0; j < n_; ++j)
          if (x[static_cast<std::size_t>(j)] > 0.5) columns.emplace_back(j);
        offer_solution(columns, "lp-integral");
      }
      if (at_root || nodes_ % 64 == 0) round_lp_solution(x);
      if (at_root) {
        dive_for_solution();
        improve_by_local_search_to(bound);
      }
      at_root = false;
      if (bound >= cutoff()) {
        close_leaf(bound);
        pruned = true;
        break;
      }
      if (trail_.size() != before) continue;  // fixings: re-solve
      bool fixed = false, dead = false;
      branch_column = choose_branching_column(x, bound, fixed, dead);
      if (dead) {
        pruned = true;
        break;
      }
      if (fixed) continue;
      if (branch_column < 0) {
        // Integral LP solution (offered above), or only fixed columns are fractional.
        close_leaf(bound);
        pruned = true;
      }
      break;
    }
    at_root = false;
    if (timed_out) break;
    if (pruned || branch_column < 0) continue;
    const std::size_t mark = trail_.size();
    const double f = x.empty() ? 0.5 : x[static_cast<std::size_t>(branch_column)];
    // Explore the child with the smaller estimated bound first (pushed last).
    const bool up_first =
        pseudocost_estimate(branch_column, 1, f) <= pseudocost_estimate(branch_column, 0, f);
    const Node down{branch_column, 0, mark, bound, f, node.depth + 1};
    const Node up{branch_column, 1, mark, bound, f, node.depth + 1};
    if (up_first) {
      stack.push_back(down);
      stack.push_back(up);
    } else {
      stack.push_back(up);
      stack.push_back(down);
    }
  }
  double open_bound = std::numeric_limits<double>::infinity();
  for (const Node& node : stack) open_bound = std::min(open_bound, node.parent_bound);
  const double global_bound = std::min({leaf_bound_, open_bound, incumbent_cost_});
  const bool closed = !timed_out && stack.empty();

  if (!incumbent_.empty() || (std::isfinite(incumbent_cost_))) {
    s.columns = incumbent_;
    s.objective = incumbent_cost_;
    s.lower_bound = std::max(0.0, std::min(global_bound, incumbent_cost_));
    s.status = closed ? SolveStatus::kOptimal : SolveStatus::kFeasible;
    if (closed) s.lower_bound = std::max(s.lower_bound, std::min(leaf_bound_, incumbent_cost_));
    if (!closed) s.message = why_unfinished(clock_, options_, true);
  } else if (closed) {
    s.status = SolveStatus::kInfeasible;
    s.lower_bound = std::numeric_limits<double>::infinity();
    s.message = "branch-and-bound proved that no selection satisfies the model";
  } else {
    s.status = SolveStatus::kUnknown;
    s.lower_bound = std::isfinite(global_bound) ? std::max(0.0, global_bound) : 0.0;
    s.message = why_unfinished(clock_, options_, false);
  }
  s.set_statistic("nodes", static_cast<double>(nodes_));
  s.set_statistic("root_bound", root_bound_);
  s.set_statistic("lp_iterations", static_cast<double>(lp_->iterations()));
  s.set_statistic("strong_branchings", static_cast<double>(strong_branchings_));
  s.set_statistic("lazy_rows_added", static_cast<double>(lazy_rows_added_));
  s.set_statistic("max_depth", max_depth_);
  s.set_statistic("time_first_incumbent", time_first_incumbent_);
  s.set_statistic("time_best_incumbent", time_best_incumbent_);
  s.set_statistic("time_to_proof", closed ? clock_.elapsed() : -1.0);
  s.options = {{"time_limit", std::to_string(options_.time_limit_seconds)},
               {"incumbent_source", incumbent_source_}};
  s.seconds = clock_.elapsed();
  return s;
}

}  // namespace

namespace {

// Orbital branching (Ostrowski, Linderoth, Rossi, Smriglio 2011) at the top of the tree. For an
// orbit O of the model's symmetry group and any j in O, every solution either has x_k = 1 for
// all k in O, or has some x_k = 0, and then a symmetry maps it to a solution of the same cost
// with x_j = 0. So the regions "x_j = 0" and "x_O = 1" contain an optimum whenever the model has
// one, and infeasibility of both proves infeasibility. In the region x_j = 0 the symmetries that
// keep j's value (the group of the model with j coloured apart) branch again, down a chain of
// zero fixings, until no orbit of two or more free columns is left. The regions are then solved
// one after the other by the branch-and-bound below, sharing the incumbent.
struct OrbitalRegion {
  std::vector<TrailEntry> fixings;
};

struct OrbitalChain {
  std::vector<OrbitalRegion> regions;  // the deepest "x_j = 0" region first
  std::int32_t levels = 0;
  std::int64_t generators = 0;
  double seconds = 0;
};

constexpr std::int32_t kMaxOrbitalLevels = 32;
constexpr double kSymmetrySeconds = 3.0;
// Larger models are not searched for symmetry: on rail507 (63009 columns, many of them twins)
// the first path alone, one refinement per twin, used the whole 3 s without a generator.
constexpr std::int32_t kMaxSymmetryColumns = 10000;

// Columns a row forces to one once `zero` columns are out (its other columns equal its demand).
std::vector<char> forced_ones(const Instance& model, const std::vector<char>& zero) {
  std::vector<char> one(static_cast<std::size_t>(model.num_columns()), 0);
  for (RowIndex i : index_range<RowIndex>(model.num_rows())) {
    std::int32_t left = 0;
    for (ColumnIndex j : model.matrix.columns_of(i)) left += zero[j.value()] ? 0 : 1;
    if (left == model.demand[i])
      for (ColumnIndex j : model.matrix.columns_of(i))
        if (!zero[j.value()]) one[j.value()] = 1;
  }
  return one;
}

OrbitalChain orbital_chain(const Instance& model, const Deadline& clock) {
  const Deadline timer;
  OrbitalChain chain;
  const std::int32_t n = model.num_columns();
  if (n > kMaxSymmetryColumns) return chain;
  std::vector<std::int32_t> colours(static_cast<std::size_t>(n), 0);  // 1: fixed to zero
  std::vector<char> zero(static_cast<std::size_t>(n), 0);
  std::vector<TrailEntry> zeros;
  // The whole chain may take kSymmetrySeconds or a tenth of the limit, whichever is less.
  const Deadline budget(std::max(0.0, std::min(kSymmetrySeconds, 0.1 * clock.remaining())),
                        clock.interrupt_flag());
  std::vector<OrbitalRegion> ones_regions;
  for (std::int32_t level = 0; level < kMaxOrbitalLevels && !budget.expired(); ++level) {
    SymmetryOptions options;
    options.time_limit_seconds = budget.remaining();
    options.interrupt = clock.interrupt_flag();
    const SymmetryGroup group = find_column_symmetries(model, colours, options);
    if (level == 0) chain.generators = static_cast<std::int64_t>(group.generators.size());
    if (group.generators.empty()) break;
    const std::vector<char> one = forced_ones(model, zero);
    std::vector<std::int32_t> size(static_cast<std::size_t>(n), 0);
    for (std::int32_t j = 0; j < n; ++j)
      if (!zero[static_cast<std::size_t>(j)] && !one[static_cast<std::size_t>(j)] &&
          !model.is_fixed(ColumnIndex(j)))
        ++size[static_cast<std::size_t>(group.orbit[static_cast<std::size_t>(j)])];
    const auto largest = std::max_element(size.begin(), size.end());
    if (*largest < 2) break;
    // The orbit's smallest member is its union-find root: the representative.
    const auto representative = static_cast<std::int32_t>(largest - size.begin());
    OrbitalRegion all_one{zeros};
    for (std::int32_t j = 0; j < n; ++j)
      if (group.orbit[static_cast<std::size_t>(j)] == representative &&
          !zero[static_cast<std::size_t>(j)])
        all_one.fixings.push_back({j, 1});
    ones_regions.push_back(std::move(all_one));
    zeros.push_back({representative, 0});
    zero[static_cast<std::size_t>(representative)] = 1;
    colours[static_cast<std::size_t>(representative)] = 1;
    ++chain.levels;
  }
  if (chain.levels > 0) {
    chain.regions.push_back(OrbitalRegion{zeros});
    for (auto r = ones_regions.rbegin(); r != ones_regions.rend(); ++r)
      chain.regions.push_back(std::move(*r));
  }
  chain.seconds = timer.elapsed();
  return chain;
}

// The regions' results as one: the best solution; optimal (or infeasible) only when every
// region was closed; the bound is the smallest region bound (0 for a region not run).
Solution solve_orbital_regions(const Instance& model, const SolverOptions& options,
                               const OrbitalChain& chain, const Deadline& clock) {
  Solution best;
  best.backend = "exact";
  best.seed = options.seed;
  // The LP bound of the whole model holds in every region: the bound of regions not run. At
  // most a fifth of the time, so that a large model still gets to its regions.
  SolverOptions whole = options;
  whole.time_limit_seconds = 0.2 * clock.remaining();
  const double everywhere = Search(model, whole).root_lp_bound();
  bool have = false, closed = true;
  if (options.initial_solution) {
    if (const std::optional<double> cost = cost_if_feasible(model, *options.initial_solution)) {
      best.columns = *options.initial_solution;
      std::sort(best.columns.begin(), best.columns.end());
      best.objective = *cost;
      have = true;
    }
  }
  if (!have) {  // an incumbent before any region, so that a time limit still returns one
    CoverState state(model);
    const GreedyResult g = complete_greedily(state, &clock);
    if (g.feasible) {
      best.columns = g.columns;
      best.objective = g.cost;
      have = true;
    }
  }
  double bound = std::numeric_limits<double>::infinity();
  double nodes = 0, iterations = 0, strong = 0, depth = 0, first = -1, found = -1;
  std::string message, source;
  for (const OrbitalRegion& region : chain.regions) {
    if (clock.expired() || (options.stop_at_first_solution && have)) {
      closed = false;
      bound = std::min(bound, everywhere);
      if (message.empty()) message = why_unfinished(clock, options, true);
      break;
    }
    SolverOptions sub = options;
    sub.time_limit_seconds = clock.remaining();
    if (have) sub.initial_solution = best.columns;
    const double offset = clock.elapsed();
    Search search(model, sub, region.fixings);
    const Solution r = search.run();
    nodes += r.statistic("nodes");
    iterations += r.statistic("lp_iterations");
    strong += r.statistic("strong_branchings");
    depth = std::max(depth, r.statistic("max_depth"));
    const bool region_closed =
        r.status == SolveStatus::kOptimal || r.status == SolveStatus::kInfeasible;
    closed = closed && region_closed;
    if (!region_closed && message.empty()) message = r.message;
    if (r.status != SolveStatus::kInfeasible) bound = std::min(bound, r.lower_bound);
    if (has_solution(r.status) && (!have || r.objective < best.objective)) {
      if (!have && r.statistic("time_first_incumbent", -1) >= 0)
        first = offset + r.statistic("time_first_incumbent");
      if (r.statistic("time_best_incumbent", -1) >= 0)
        found = offset + r.statistic("time_best_incumbent");
      best.columns = r.columns;
      best.objective = r.objective;
      have = true;
      for (const auto& [k, v] : r.options)
        if (k == "incumbent_source") source = v;
    }
  }
  if (have) {
    best.status = closed ? SolveStatus::kOptimal : SolveStatus::kFeasible;
    best.lower_bound = std::max(0.0, std::min(bound, best.objective));
    if (closed) best.lower_bound = best.objective;
    best.message = closed ? "" : message;
  } else {
    best.status = closed ? SolveStatus::kInfeasible : SolveStatus::kUnknown;
    best.lower_bound = closed ? std::numeric_limits<double>::infinity()
                              : (std::isfinite(bound) ? std::max(0.0, bound) : 0.0);
    best.message = closed ? "branch-and-bound proved that no selection satisfies the model"
                          : why_unfinished(clock, options, false);
  }
  best.set_statistic("nodes", nodes);
  best.set_statistic("root_bound", everywhere);
  best.set_statistic("lp_iterations", iterations);
  best.set_statistic("strong_branchings", strong);
  best.set_statistic("max_depth", depth + chain.levels);
  best.set_statistic("time_first_incumbent", first);
  best.set_statistic("time_best_incumbent", found);
  best.set_statistic("time_to_proof", closed ? clock.elapsed() : -1.0);
  best.set_statistic("orbital_levels", chain.levels);
  best.set_statistic("symmetry_generators", static_cast<double>(chain.generators));
  best.set_statistic("symmetry_seconds", chain.seconds);
  best.options = {{"time_limit", std::to_string(options.time_limit_seconds)},
                  {"incumbent_source", source}};
  best.seconds = clock.elapsed();
  return best;
}

}  // namespace

namespace {

// The row independence bound before any LP (solvers/independence_bound.hpp): a proof of
// infeasibility in microseconds when one row's columns cannot hold its demand without conflicts.
std::optional<Solution> infeasible_by_row_independence(const Instance& model,
                                                       const SolverOptions& options,
                                                       const Deadline& clock) {
  const IndependenceCheck check = check_row_independence(model);
  if (!check.infeasible_row) return std::nullopt;
  const RowIndex i = *check.infeasible_row;
  Solution s;
  s.backend = "exact";
  s.seed = options.seed;
  s.status = SolveStatus::kInfeasible;
  s.lower_bound = std::numeric_limits<double>::infinity();
  s.message =
      "row " + std::to_string(i.value()) + " needs " + std::to_string(model.demand[i]) +
      " of its " + std::to_string(model.matrix.row_size(i)) +
      " columns, but no such number of them are free of conflicts with each other and with the "
      "fixed columns";
  s.set_statistic("nodes", 0);
  s.set_statistic("independence_rows", check.rows_checked);
  s.set_statistic("independence_nodes", static_cast<double>(check.nodes));
  s.set_statistic("time_to_proof", clock.elapsed());
  s.seconds = clock.elapsed();
  return s;
}

}  // namespace

Solution BranchAndBoundBackend::solve(const Instance& model, const SolverOptions& options) {
  const Deadline clock(options.time_limit_seconds, options.interrupt);
  if (std::optional<Solution> proof = infeasible_by_row_independence(model, options, clock))
    return *proof;
  const OrbitalChain chain = orbital_chain(model, clock);
  if (chain.regions.empty()) {
    SolverOptions rest = options;
    rest.time_limit_seconds = clock.remaining();
    Search search(model, rest);
    Solution s = search.run();
    s.set_statistic("orbital_levels", 0);
    s.set_statistic("symmetry_generators", 0);
    s.set_statistic("symmetry_seconds", chain.seconds);
    s.seconds = clock.elapsed();
    return s;
  }
  return solve_orbital_regions(model, options, chain, clock);
}

}  // namespace osvp
