#include "solvers/swap_search.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "solvers/greedy.hpp"
#include "solvers/search_run.hpp"

namespace osvp {
namespace {

using local_search_detail::SearchRun;

constexpr std::int64_t kClockInterval = 16;  // moves between two looks at the clock
constexpr std::int64_t kTenure = 1;          // tabu tenure: kTenure + [0, kTenureSpread)
constexpr std::uint64_t kTenureSpread = 3;
constexpr std::int64_t kRestartAfter = 2000;     // moves without a new best before a restart
constexpr std::int64_t kConflictWeightStep = 2;  // breakout raise of a violated conflict

// One move: remove `out`, add `in`, or both (a swap).
struct Move {
  std::optional<ColumnIndex> out, in;
  std::int64_t score = 0;  // decrease of the weighted penalty
};

// For every selected column u and every column v, the interaction of the swap (u out, v in)
// of CoverState::swap_interactions, kept up to date across flips instead of recomputed for every
// u at every step. Recomputing costs the lengths of u's exactly covered rows for each of the
// |S| selected columns (35 x 5000 on knot1 alpha 5, a third of the time); a flip changes the
// exact-cover status of a row only when its coverage crosses demand, and then only the rows of
// the selected columns of that row change, by +-w_i on the row's columns. Row weights change only
// on unsatisfied rows (breakout raises them), which are never exactly covered, so they do not
// touch the interactions; conflict weights do, by the same delta on both orders of the pair.
// Dense n x n storage: the swap search runs on at most kSwapSearchMaxColumns columns.
class PairInteractions {
 public:
  explicit PairInteractions(const CoverState& state)
      : state_(state),
        n_(static_cast<std::size_t>(state.instance().num_columns())),
        value_(n_ * n_, 0),
        scratch_(n_, 0) {}

  // Entry v of the row of a selected u: the interaction of the swap (u out, v in).
  [[nodiscard]] const std::int64_t* of(ColumnIndex u) const { return &value_[offset(u)]; }

  void rebuild() {
    for (ColumnIndex u : state_.selection()) refresh(u);
  }
  // Call right after CoverState::select(j) / deselect(j).
  void after_select(ColumnIndex j) {
    const Instance& in = state_.instance();
    for (RowIndex i : in.matrix.rows_of(j)) {
      const std::int32_t c = state_.coverage(i), d = in.demand[i];
      if (c == d) shift_row(i, state_.weight(i));       // became exactly covered
      if (c == d + 1) shift_row(i, -state_.weight(i));  // was exactly covered
    }
    refresh(j);
  }
  void after_deselect(ColumnIndex j) {
    const Instance& in = state_.instance();
    for (RowIndex i : in.matrix.rows_of(j)) {
      const std::int32_t c = state_.coverage(i), d = in.demand[i];
      if (c == d) shift_row(i, state_.weight(i));
      if (c == d - 1) shift_row(i, -state_.weight(i));
    }
  }
  // Call after CoverState::add_conflict_weight(conflict, delta).
  void after_conflict_weight(std::int32_t conflict, std::int64_t delta) {
    const auto& [a, b] = state_.instance().conflicts[static_cast<std::size_t>(conflict)];
    value_[offset(a) + static_cast<std::size_t>(b.value())] += delta;
    value_[offset(b) + static_cast<std::size_t>(a.value())] += delta;
  }

  // Throws std::logic_error if a kept row differs from CoverState::swap_interactions.
  void check_consistency() {
    for (ColumnIndex u : state_.selection()) {
      state_.swap_interactions(u, scratch_);
      for (ColumnIndex v : index_range<ColumnIndex>(state_.instance().num_columns()))
        if (!state_.is_selected(v) && scratch_[v] != of(u)[v.value()])
          throw std::logic_error("swap search: stale pair interaction");
    }
  }

 private:
  [[nodiscard]] std::size_t offset(ColumnIndex u) const {
    return static_cast<std::size_t>(u.value()) * n_;
  }
  void refresh(ColumnIndex u) {
    state_.swap_interactions(u, scratch_);
    std::copy(scratch_.begin(), scratch_.end(),
              value_.begin() + static_cast<std::ptrdiff_t>(offset(u)));
  }
  // Row i entered (delta = w_i) or left (delta = -w_i) the exactly covered rows.
  void shift_row(RowIndex i, std::int64_t delta) {
    const std::span<const ColumnIndex> columns = state_.instance().matrix.columns_of(i);
    for (ColumnIndex k : columns) {
      if (!state_.is_selected(k)) continue;
      std::int64_t* row = &value_[offset(k)];
      for (ColumnIndex v : columns) row[v.value()] += delta;
    }
  }

  const CoverState& state_;
  std::size_t n_;
  std::vector<std::int64_t> value_;
  ColumnVector<std::int64_t> scratch_;
};

class SwapSearch : SearchRun {
 public:
  SwapSearch(const Instance& instance, const LocalSearchOptions& options)
      : SearchRun(instance, options),
        enter_after_(static_cast<std::size_t>(instance.num_columns()), -1),
        leave_after_(static_cast<std::size_t>(instance.num_columns()), -1),
        pairs_(state_) {}

  LocalSearchResult run(std::span<const ColumnIndex> start) {
    begin(start);
    while (!stopped(kClockInterval)) {
      ++moves_;
      step();
#ifndef NDEBUG
      if (moves_ % 256 == 0) {
        state_.check_consistency();
        pairs_.check_consistency();
      }
#endif
    }
    return result();
  }

 private:
  void begin(std::span<const ColumnIndex> start) {
    state_.assign(start);
    const GreedyResult greedy = complete_greedily(state_);
    flips_ += static_cast<std::int64_t>(state_.num_selected());
    if (!greedy.feasible) message_ = greedy.message;
    if (state_.is_feasible()) record_best();
    start_cost_ = best_cost_;
    pairs_.rebuild();
  }

  void step() {
    if (best_ && moves_ - std::max(last_restart_, move_of_best_) >= kRestartAfter) restart();
    if (state_.is_feasible()) {
      step_from_feasible();
      return;
    }
    const std::optional<Move> move = best_move();
    if (!move) {
      stuck();
      return;
    }
    if (move->score <= 0) raise_weights();
    if (move->score >= 0) apply(*move);
  }

  void step_from_feasible() {
    drop_redundant_columns();
    record_best();
    const std::optional<ColumnIndex> k = cheapest_removal();
    if (!k) {  // only fixed columns are selected, and they are feasible: nothing is cheaper
      proved_optimal_ = true;
      stop("optimal");
      return;
    }
    remove(*k);
  }

  // No move at all: only fixed columns are selected and no column fits under the best cost or
  // avoids the fixed columns' conflicts, so no cheaper selection exists (or, without a best,
  // none the search can reach).
  void stuck() {
    if (best_) {
      proved_optimal_ = true;
      stop("optimal");
    } else {
      stop("stuck");
      message_ =
          "no solution found: no column can be added without conflicting with a fixed column";
    }
  }

  // A fresh start under the best cost: weights back to 1, tabu cleared, and a random selection
  // of mutually non-conflicting columns (random order, each added if it conflicts with none so
  // far and keeps the cost under the best).
  void restart() {
    last_restart_ = moves_;
    state_.reset_weights();
    const std::vector<ColumnIndex> selected = state_.selection();
    for (ColumnIndex j : selected)
      if (!fixed_[j]) state_.deselect(j);
    std::vector<ColumnIndex> order;
    for (ColumnIndex v : index_range<ColumnIndex>(in_.num_columns()))
      if (!state_.is_selected(v) && !forbidden_[v]) order.push_back(v);
    rng_.shuffle(order);
    for (ColumnIndex v : order)
      if (state_.conflicts_with_selection(v) == 0 && beats_best(state_.cost() + in_.cost[v]))
        state_.select(v);
    flips_ += static_cast<std::int64_t>(selected.size() + state_.selection().size());
    std::fill(enter_after_.begin(), enter_after_.end(), -1);
    std::fill(leave_after_.begin(), leave_after_.end(), -1);
    pairs_.rebuild();
  }

  // --- choosing the move --------------------------------------------------------------------
  // The best move over the whole neighbourhood, ties broken uniformly at random: a move that
  // makes the state feasible (score == penalty, the largest score there is) whether tabu or not
  // (aspiration), else the best non-tabu move, else (everything tabu) the best move.
  //
  // All moves are scored into one table first (MoveTable), then the choice is made by plain
  // scans over it: branch-free loops over contiguous scores run at a few moves per nanosecond,
  // where picking on the fly (a compare and a random draw per tie) took most of the step time.
  std::optional<Move> best_move() {
    fill_move_table();
    const std::int64_t penalty = state_.penalty();
    const std::int64_t best_any =
        *std::max_element(table_.block_best_any.begin(), table_.block_best_any.end());
    const std::int64_t best_free =
        *std::max_element(table_.block_best_free.begin(), table_.block_best_free.end());
    if (best_any == kNoScore) return std::nullopt;
    // score <= penalty always; best_any == penalty means a move reaches feasibility.
    const bool any = best_any == penalty || best_free == kNoScore;
    const std::vector<std::int64_t>& pool = any ? table_.score : table_.free_score;
    const std::vector<std::int64_t>& block_best =
        any ? table_.block_best_any : table_.block_best_free;
    const std::int64_t target = any ? best_any : best_free;
    const std::size_t block = table_.block();
    std::uint64_t ties = 0;
    for (std::size_t b = 0; b < block_best.size(); ++b)
      if (block_best[b] == target)
        for (std::size_t t = b * block; t < (b + 1) * block; ++t) ties += pool[t] == target;
    std::uint64_t r = rng_.below(ties);
    for (std::size_t b = 0; b < block_best.size(); ++b)
      if (block_best[b] == target)
        for (std::size_t t = b * block; t < (b + 1) * block; ++t)
          if (pool[t] == target && r-- == 0) return table_.move(t, target);
    return std::nullopt;  // not reached: `ties` counted the same entries
  }

  static constexpr std::int64_t kNoScore = std::numeric_limits<std::int64_t>::min();

  // Every move of one step: block 0 holds the adds (slot 0 unused), block b >= 1 the removal of
  // the b-th leaving column (slot 0) and its swaps (slot 1 + k for the k-th entering column).
  // Moves that would not stay under the best cost score kNoScore; free_score is kNoScore for tabu
  // moves as well.
  struct MoveTable {
    std::vector<ColumnIndex> entering, leaving;
    std::vector<std::int64_t> score, free_score;
    std::vector<std::int64_t> block_best_any, block_best_free;  // largest entry of each block

    [[nodiscard]] std::size_t block() const { return entering.size() + 1; }
    [[nodiscard]] Move move(std::size_t t, std::int64_t s) const {
      const std::size_t b = t / block(), p = t % block();
      Move m;
      m.score = s;
      if (b > 0) m.out = leaving[b - 1];
      if (p > 0) m.in = entering[p - 1];
      return m;
    }
  };

  void fill_move_table() {
    collect_entering();
    const std::size_t e = table_.entering.size(), block = e + 1;
    table_.leaving.clear();
    for (ColumnIndex u : state_.selection())
      if (!fixed_[u]) table_.leaving.push_back(u);
    table_.score.resize(block * (table_.leaving.size() + 1));
    table_.free_score.resize(table_.score.size());
    table_.score[0] = table_.free_score[0] = kNoScore;
    table_.block_best_any.clear();
    table_.block_best_free.clear();
    const double cost = state_.cost();
    score_block(1, 0, nullptr, budget_above(cost), false);
    for (std::size_t b = 1; b <= table_.leaving.size(); ++b) {
      const ColumnIndex u = table_.leaving[b - 1];
      const bool u_tabu = leave_after_[u] >= moves_;
      const std::int64_t leave = state_.remove_score(u);
      table_.score[b * block] = leave;
      table_.free_score[b * block] = u_tabu ? kNoScore : leave;
      score_block(b * block + 1, leave, pairs_.of(u), budget_above(cost - in_.cost[u]), u_tabu);
      table_.block_best_any.back() = std::max(table_.block_best_any.back(), leave);
      if (!u_tabu) table_.block_best_free.back() = std::max(table_.block_best_free.back(), leave);
    }
  }

  // The cost an entering column must stay under for a selection of cost `base` plus it to beat
  // the best (+inf without a best).
  [[nodiscard]] double budget_above(double base) const {
    if (!best_) return std::numeric_limits<double>::infinity();
    return best_cost_ - tolerance_ - base;
  }

  // Scores of adding each entering column (pair == nullptr) or of swapping it in for a leaving
  // column with interactions `pair` and removal score `leave`, into table slots from `first`.
  void score_block(std::size_t first, std::int64_t leave, const std::int64_t* pair, double budget,
                   bool out_tabu) {
    const std::size_t e = table_.entering.size();
    std::int64_t* score = table_.score.data() + first;
    std::int64_t* free_score = table_.free_score.data() + first;
    std::int64_t best_any = kNoScore, best_free = kNoScore;
    for (std::size_t k = 0; k < e; ++k) {
      const std::int64_t s = leave + entering_score_[k] + (pair ? pair[entering_index_[k]] : 0);
      const std::int64_t fitting = entering_cost_[k] < budget ? s : kNoScore;
      const std::int64_t free = out_tabu || entering_tabu_[k] ? kNoScore : fitting;
      score[k] = fitting;
      free_score[k] = free;
      best_any = std::max(best_any, fitting);
      best_free = std::max(best_free, free);
    }
    table_.block_best_any.push_back(best_any);
    table_.block_best_free.push_back(best_free);
  }

  // The unselected columns that may enter (not forbidden, not alone over the best cost), with
  // their add score, cost and tabu flag of this step in contiguous arrays.
  void collect_entering() {
    table_.entering.clear();
    entering_index_.clear();
    entering_score_.clear();
    entering_cost_.clear();
    entering_tabu_.clear();
    for (ColumnIndex v : index_range<ColumnIndex>(in_.num_columns())) {
      if (state_.is_selected(v) || forbidden_[v] || !could_fit(v)) continue;
      table_.entering.push_back(v);
      entering_index_.push_back(v.value());
      entering_score_.push_back(state_.add_score(v));
      entering_cost_.push_back(in_.cost[v]);
      entering_tabu_.push_back(enter_after_[v] >= moves_ ? 1 : 0);
    }
  }

  // In a feasible state: the non-fixed column whose removal loses the least weighted coverage
  // per unit cost (remove_score = -loss there); ties to the lower index.
  std::optional<ColumnIndex> cheapest_removal() const {
    std::optional<ColumnIndex> best;
    for (ColumnIndex j : state_.selection()) {
      if (fixed_[j]) continue;
      if (!best || better_removal(j, *best)) best = j;
    }
    return best;
  }
  bool better_removal(ColumnIndex a, ColumnIndex b) const {
    // loss_a / c_a < loss_b / c_b by cross-multiplication (exact for zero costs).
    const double lhs = static_cast<double>(state_.loss(a)) * in_.cost[b];
    const double rhs = static_cast<double>(state_.loss(b)) * in_.cost[a];
    if (lhs != rhs) return lhs < rhs;
    if (in_.cost[a] != in_.cost[b]) return in_.cost[a] > in_.cost[b];
    return a < b;
  }

  // --- applying moves -----------------------------------------------------------------------
  std::int64_t tenure() {
    return kTenure + static_cast<std::int64_t>(rng_.below(kTenureSpread));
  }

  void apply(const Move& m) {
    if (m.out) remove(*m.out);
    if (m.in) add(*m.in);
  }

  void add(ColumnIndex j) {
    state_.select(j);
    pairs_.after_select(j);
    leave_after_[j] = moves_ + tenure();
    ++flips_;
  }

  void remove(ColumnIndex k) {
    state_.deselect(k);
    pairs_.after_deselect(k);
    enter_after_[k] = moves_ + tenure();
    ++flips_;
  }

  // Redundant: removing the column leaves every row satisfied (loss 0); most expensive first,
  // ties to the higher index (as greedy's redundancy removal).
  void drop_redundant_columns() {
    for (;;) {
      std::optional<ColumnIndex> best;
      for (ColumnIndex j : state_.selection()) {
        if (fixed_[j] || state_.loss(j) != 0) continue;
        if (!best || in_.cost[j] > in_.cost[*best] || (in_.cost[j] == in_.cost[*best] && j > *best))
          best = j;
      }
      if (!best) return;
      remove(*best);
    }
  }

  void raise_weights() {
    for (RowIndex i : state_.unsatisfied_rows()) state_.add_weight(i, 1);
    for (std::int32_t e : state_.violated_conflict_list()) {
      state_.add_conflict_weight(e, kConflictWeightStep);
      pairs_.after_conflict_weight(e, kConflictWeightStep);
    }
  }

  std::int64_t last_restart_ = 0;
  ColumnVector<std::int64_t> enter_after_;  // a removed column may not enter up to this move
  ColumnVector<std::int64_t> leave_after_;  // an added column may not leave up to this move
  MoveTable table_;
  std::vector<std::int32_t> entering_index_;  // column numbers of table_.entering
  std::vector<std::int64_t> entering_score_;  // add scores
  std::vector<double> entering_cost_;
  std::vector<std::uint8_t> entering_tabu_;
  PairInteractions pairs_;
};

}  // namespace

LocalSearchResult run_swap_search(const Instance& instance, std::span<const ColumnIndex> start,
                                  const LocalSearchOptions& options) {
  SwapSearch search(instance, options);
  return search.run(start);
}

}  // namespace osvp
