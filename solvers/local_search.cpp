#include "solvers/local_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "solvers/cover_state.hpp"
#include "solvers/deadline.hpp"
#include "solvers/greedy.hpp"
#include "solvers/indexed_heap.hpp"
#include "solvers/search_run.hpp"
#include "solvers/swap_search.hpp"

namespace osvp {
namespace {

using local_search_detail::SearchRun;

constexpr std::int64_t kClockInterval = 256;  // moves between two looks at the clock

// score_a / cost_a > score_b / cost_b, exact for zero costs (a positive score at zero cost is
// infinitely good, a negative one infinitely bad); equal ratios compare the raw scores.
bool better_ratio(std::int64_t score_a, double cost_a, std::int64_t score_b, double cost_b) {
  const double lhs = static_cast<double>(score_a) * cost_b;
  const double rhs = static_cast<double>(score_b) * cost_a;
  if (lhs != rhs) return lhs > rhs;
  return score_a > score_b;
}

// Priority of a selected column for removal: best ratio remove_score / cost first, then the
// larger raw score, then the column flipped longest ago, then the lower index.
struct RemovalKey {
  double ratio;
  std::int64_t score;
  std::int64_t timestamp;
  std::int32_t column;
};
struct BetterRemoval {
  bool operator()(const RemovalKey& a, const RemovalKey& b) const {
    if (a.ratio != b.ratio) return a.ratio > b.ratio;
    if (a.score != b.score) return a.score > b.score;
    if (a.timestamp != b.timestamp) return a.timestamp < b.timestamp;
    return a.column < b.column;
  }
};

double score_per_cost(std::int64_t score, double cost) {
  if (cost > 0) return static_cast<double>(score) / cost;
  if (score == 0) return 0.0;
  return score > 0 ? std::numeric_limits<double>::infinity()
                   : -std::numeric_limits<double>::infinity();
}

class WeightedSearch : SearchRun {
 public:
  WeightedSearch(const Instance& instance, const LocalSearchOptions& options)
      : SearchRun(instance, options),
        timestamp_(static_cast<std::size_t>(instance.num_columns()), 0),
        tabu_until_(static_cast<std::size_t>(instance.num_columns()), -1),
        removals_(instance.num_columns()) {}

  LocalSearchResult run(std::span<const ColumnIndex> start) {
    begin(start);
    while (!stopped(kClockInterval)) {
      ++moves_;
      step();
      if (consistency_check_due()) state_.check_consistency();
    }
    return result();
  }

 private:
  void begin(std::span<const ColumnIndex> start) {
    start_from(start);
    for (ColumnIndex j : state_.selection())
      if (!fixed_[j]) removals_.insert_or_update(j, removal_key(j));
    state_.clear_removal_changes();
  }

  // --- one move -----------------------------------------------------------------------------
  void step() {
    if (state_.is_feasible()) {
      step_from_feasible();
    } else if (!state_.unsatisfied_rows().empty()) {
      step_towards_row();
    } else {
      step_out_of_conflict();
    }
  }

  void step_from_feasible() {
    drop_redundant_columns();
    record_best();
    const std::optional<ColumnIndex> k = best_removal(/*respect_tabu=*/false);
    if (!k) {  // only fixed columns are selected, and they are feasible: nothing is cheaper
      proved_optimal_ = true;
      stop("optimal");
      return;
    }
    remove(*k);
  }

  void step_towards_row() {
    // A removal that lowers the penalty (its conflict relief outweighs the coverage it takes)
    // comes first: without it, adds would pile up conflicts until every row is covered.
    if (state_.violated_conflicts() > 0) {
      const std::optional<ColumnIndex> k = best_removal(/*respect_tabu=*/true);
      if (k && state_.remove_score(*k) > 0) remove(*k);
    }
    RowIndex r = random_unsatisfied_row();
    std::optional<ColumnIndex> j = best_addition(r);
    if (!j || !fits_now(*j)) {
      // RWLS order: remove first, then choose the row and the column again, so that the rows
      // the removal uncovers compete for the addition.
      if (!remove_one_if_possible()) {
        stuck(r);  // only fixed columns selected, so j fitted if it existed
        return;
      }
      r = random_unsatisfied_row();
      j = best_addition(r);
    }
    if (j) {
      make_room_for(*j);
      add(*j);
    }
    raise_weights();
  }

  RowIndex random_unsatisfied_row() {
    const auto& rows = state_.unsatisfied_rows();
    return rows[static_cast<std::size_t>(rng_.below(rows.size()))];
  }

  void step_out_of_conflict() {
    if (!remove_one_if_possible()) {
      stop("stuck");
      message_ = "no solution found: the fixed columns conflict with each other";
      return;
    }
    raise_weights();
  }

  // With only fixed columns selected and no column of r usable, no selection cheaper than the
  // best (or, without a best, no selection at all that avoids the fixed columns' conflicts)
  // covers r.
  void stuck(RowIndex r) {
    if (best_) {
      proved_optimal_ = true;
      stop("optimal");
    } else {
      stop("stuck");
      message_ = "no solution found: row " + std::to_string(r.value()) +
                 " cannot reach its demand with columns that avoid the fixed columns' conflicts";
    }
  }

  // --- candidate choice ---------------------------------------------------------------------
  bool fits_now(ColumnIndex j) const { return beats_best(state_.cost() + in_.cost[j]); }

  // Best unselected column of row r by add ratio; prefers columns whose configuration changed,
  // then the oldest timestamp.
  std::optional<ColumnIndex> best_addition(RowIndex r) const {
    std::optional<ColumnIndex> best, best_unchecked;
    for (ColumnIndex j : in_.matrix.columns_of(r)) {
      if (state_.is_selected(j) || forbidden_[j] || !could_fit(j)) continue;
      std::optional<ColumnIndex>& slot = state_.configuration_changed(j) ? best : best_unchecked;
      if (!slot || better_addition(j, *slot)) slot = j;
    }
    return best ? best : best_unchecked;
  }
  bool better_addition(ColumnIndex a, ColumnIndex b) const {
    const std::int64_t sa = state_.add_score(a), sb = state_.add_score(b);
    const double ca = in_.cost[a], cb = in_.cost[b];
    if (better_ratio(sa, ca, sb, cb)) return true;
    if (better_ratio(sb, cb, sa, ca)) return false;
    return timestamp_[a] < timestamp_[b];
  }

  // Best selected non-fixed column by removal priority; with respect_tabu, the best one whose
  // tabu tenure has expired, or the best one when all are tabu.
  std::optional<ColumnIndex> best_removal(bool respect_tabu) const {
    if (removals_.empty()) return std::nullopt;
    if (respect_tabu) {
      const std::optional<ColumnIndex> k =
          removals_.best_allowed([this](ColumnIndex j) { return tabu_until_[j] < moves_; });
      if (k) return k;
    }
    return removals_.top();
  }
  RemovalKey removal_key(ColumnIndex j) const {
    const std::int64_t score = state_.remove_score(j);
    return {score_per_cost(score, in_.cost[j]), score, timestamp_[j], j.value()};
  }
  // Brings the removal queue in step with the state after flips and weight changes.
  void sync_removals() {
    for (ColumnIndex j : state_.removal_changes()) {
      if (state_.is_selected(j) && !fixed_[j]) {
        removals_.insert_or_update(j, removal_key(j));
      } else {
        removals_.erase(j);
      }
    }
    state_.clear_removal_changes();
  }

  // --- applying moves -----------------------------------------------------------------------
  void make_room_for(ColumnIndex j) {
    while (!fits_now(j)) {
      const std::optional<ColumnIndex> k = best_removal(/*respect_tabu=*/true);
      if (!k) return;  // cannot happen: could_fit(j) holds with only the fixed columns
      remove(*k);
    }
  }

  bool remove_one_if_possible() {
    const std::optional<ColumnIndex> k = best_removal(/*respect_tabu=*/true);
    if (!k) return false;
    remove(*k);
    return true;
  }

  // Moves during which a just-added column may not be removed: 1 (RWLS) for small selections,
  // uniform in [1, |S| / 64] (at most 16) for large ones, where many near-equal removal
  // candidates let a tenure of 1 cycle (scpcyc09 needed it; the view-planning stand-ins, with
  // |S| < 64, are hurt by any longer tenure).
  std::int64_t tabu_tenure() {
    const auto range = std::clamp<std::int64_t>(state_.num_selected() / 64, 1, 16);
    return 1 + static_cast<std::int64_t>(rng_.below(static_cast<std::uint64_t>(range)));
  }

  void add(ColumnIndex j) {
    state_.select(j);
    timestamp_[j] = moves_;
    tabu_until_[j] = moves_ + tabu_tenure();
    ++flips_;
    sync_removals();
  }

  void remove(ColumnIndex k) {
    state_.deselect(k);
    state_.clear_configuration_changed(k);
    timestamp_[k] = moves_;
    ++flips_;
    sync_removals();
  }

  // Redundant: removing the column leaves every row satisfied (loss 0); most expensive first.
  // In a feasible state remove_score = -loss <= 0, so a negative top means none is redundant.
  void drop_redundant_columns() {
    for (;;) {
      if (removals_.empty() || state_.remove_score(removals_.top()) < 0) return;
      std::optional<ColumnIndex> best;
      for (ColumnIndex j : state_.selection()) {
        if (fixed_[j] || state_.loss(j) != 0) continue;
        if (!best || in_.cost[j] > in_.cost[*best] ||
            (in_.cost[j] == in_.cost[*best] && timestamp_[j] < timestamp_[*best]))
          best = j;
      }
      if (!best) return;
      remove(*best);
    }
  }

  void raise_weights() {
    for (RowIndex i : state_.unsatisfied_rows()) state_.add_weight(i, 1);
    for (std::int32_t e : state_.violated_conflict_list()) state_.add_conflict_weight(e, 1);
    sync_removals();
  }

  ColumnVector<std::int64_t> timestamp_;   // move of the column's last flip
  ColumnVector<std::int64_t> tabu_until_;  // an added column is not removed up to this move
  IndexedHeap<RemovalKey, BetterRemoval> removals_;  // selected non-fixed columns
};

}  // namespace

bool uses_swap_search(const Instance& instance, LocalSearchMethod method) {
  switch (method) {
    case LocalSearchMethod::kRowWeighting:
      return false;
    case LocalSearchMethod::kSwap:
      return true;
    case LocalSearchMethod::kAuto:
      break;
  }
  return !instance.conflicts.empty() && instance.num_columns() <= kSwapSearchMaxColumns;
}

LocalSearchResult improve_by_local_search(const Instance& instance,
                                          std::span<const ColumnIndex> start,
                                          const LocalSearchOptions& options) {
  for (ColumnIndex j : start)
    if (j.value() < 0 || j.value() >= instance.num_columns())
      throw InputError("initial solution: column " + std::to_string(j.value()) +
                       " is out of range (instance " + instance.name + " has " +
                       std::to_string(instance.num_columns()) + " columns)");
  if (uses_swap_search(instance, options.method)) return run_swap_search(instance, start, options);
  WeightedSearch search(instance, options);
  return search.run(start);
}

Solution LocalSearchBackend::solve(const Instance& model, const SolverOptions& options) {
  LocalSearchOptions ls = defaults_;
  ls.time_limit_seconds = options.time_limit_seconds;
  ls.move_budget = options.move_budget;
  ls.seed = options.seed;
  ls.interrupt = options.interrupt;
  ls.verbosity = options.verbosity;
  const std::vector<ColumnIndex> none;
  const LocalSearchResult r = improve_by_local_search(
      model,
      options.initial_solution ? std::span<const ColumnIndex>(*options.initial_solution)
                               : std::span<const ColumnIndex>(none),
      ls);
  Solution s;
  s.backend = name();
  s.seed = options.seed;
  s.seconds = r.seconds;
  s.lower_bound = r.lower_bound;
  if (r.feasible) {
    s.status = r.proved_optimal ? SolveStatus::kOptimal : SolveStatus::kFeasible;
    s.columns = r.columns;
    s.objective = r.cost;
  } else {
    s.status = SolveStatus::kUnknown;
    s.message = r.message;
  }
  if (s.message.empty()) s.message = r.stop_reason;
  s.options = {{"seed", std::to_string(options.seed)},
               {"move_budget", std::to_string(options.move_budget)},
               {"time_limit_seconds", std::to_string(options.time_limit_seconds)},
               {"initial_solution", options.initial_solution ? "given" : "greedy"},
               {"method", uses_swap_search(model, ls.method) ? "swap" : "row-weighting"}};
  s.set_statistic("moves", static_cast<double>(r.moves));
  s.set_statistic("flips", static_cast<double>(r.flips));
  s.set_statistic("moves_per_second",
                  r.seconds > 0 ? static_cast<double>(r.moves) / r.seconds : 0.0);
  s.set_statistic("seconds_to_best", r.seconds_to_best);
  s.set_statistic("move_of_best", static_cast<double>(r.move_of_best));
  if (std::isfinite(r.start_cost)) s.set_statistic("start_objective", r.start_cost);
  return s;
}

}  // namespace osvp
