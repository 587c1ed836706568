#include "solvers/swap_search.hpp"

#include <optional>

#include "solvers/greedy.hpp"
#include "solvers/search_run.hpp"

namespace osvp {
namespace {

using local_search_detail::SearchRun;

constexpr std::int64_t kClockInterval = 16;  // moves between two looks at the clock
constexpr std::int64_t kTenure = 3;          // tabu tenure: kTenure + [0, kTenureSpread)
constexpr std::uint64_t kTenureSpread = 3;

// One move: remove `out`, add `in`, or both (a swap).
struct Move {
  std::optional<ColumnIndex> out, in;
  std::int64_t score = 0;  // decrease of the weighted penalty
};

class SwapSearch : SearchRun {
 public:
  SwapSearch(const Instance& instance, const LocalSearchOptions& options)
      : SearchRun(instance, options),
        enter_after_(static_cast<std::size_t>(instance.num_columns()), -1),
        leave_after_(static_cast<std::size_t>(instance.num_columns()), -1),
        interaction_(static_cast<std::size_t>(instance.num_columns()), 0) {}

  LocalSearchResult run(std::span<const ColumnIndex> start) {
    begin(start);
    while (!stopped(kClockInterval)) {
      ++moves_;
      step();
#ifndef NDEBUG
      if (moves_ % 256 == 0) state_.check_consistency();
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
  }

  void step() {
    if (state_.is_feasible()) {
      step_from_feasible();
      return;
    }
    std::optional<Move> move = best_move(/*respect_tabu=*/true);
    if (!move) move = best_move(/*respect_tabu=*/false);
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

  // --- choosing the move --------------------------------------------------------------------
  // The best move over the whole neighbourhood; ties are broken uniformly at random (reservoir
  // sampling over the deterministic scan order).
  std::optional<Move> best_move(bool respect_tabu) {
    collect_entering(respect_tabu);
    std::optional<Move> best;
    std::uint64_t ties = 0;
    const std::int64_t penalty = state_.penalty();
    auto offer = [&](std::optional<ColumnIndex> out, std::optional<ColumnIndex> in,
                     std::int64_t score, bool tabu) {
      if (tabu && score != penalty) return;  // aspiration: a tabu move must reach feasibility
      if (best && score < best->score) return;
      if (best && score == best->score) {
        if (rng_.below(++ties) != 0) return;
      } else {
        ties = 1;
      }
      best = Move{out, in, score};
    };
    const double cost = state_.cost();
    for (const Entering& e : entering_)
      if (beats_best(cost + in_.cost[e.column])) offer(std::nullopt, e.column, e.score, e.tabu);
    for (ColumnIndex u : state_.selection()) {
      if (fixed_[u]) continue;
      const bool u_tabu = respect_tabu && leave_after_[u] >= moves_;
      const std::int64_t leave_score = state_.remove_score(u);
      offer(u, std::nullopt, leave_score, u_tabu);
      state_.swap_interactions(u, interaction_);
      const double without_u = cost - in_.cost[u];
      for (const Entering& e : entering_) {
        if (!beats_best(without_u + in_.cost[e.column])) continue;
        offer(u, e.column, leave_score + e.score + interaction_[e.column],
              u_tabu || e.tabu);
      }
    }
    return best;
  }

  struct Entering {
    ColumnIndex column;
    std::int64_t score;  // add_score
    bool tabu;
  };
  // The unselected columns that may enter: not forbidden and not alone over the best cost.
  void collect_entering(bool respect_tabu) {
    entering_.clear();
    for (ColumnIndex v : index_range<ColumnIndex>(in_.num_columns())) {
      if (state_.is_selected(v) || forbidden_[v] || !could_fit(v)) continue;
      entering_.push_back({v, state_.add_score(v), respect_tabu && enter_after_[v] >= moves_});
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
    leave_after_[j] = moves_ + tenure();
    ++flips_;
  }

  void remove(ColumnIndex k) {
    state_.deselect(k);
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
        if (!best || in_.cost[j] > in_.cost[*best] ||
            (in_.cost[j] == in_.cost[*best] && j > *best))
          best = j;
      }
      if (!best) return;
      remove(*best);
    }
  }

  void raise_weights() {
    for (RowIndex i : state_.unsatisfied_rows()) state_.add_weight(i, 1);
    for (std::int32_t e : state_.violated_conflict_list()) state_.add_conflict_weight(e, 1);
  }

  ColumnVector<std::int64_t> enter_after_;  // a removed column may not enter up to this move
  ColumnVector<std::int64_t> leave_after_;  // an added column may not leave up to this move
  ColumnVector<std::int64_t> interaction_;  // scratch of CoverState::swap_interactions
  std::vector<Entering> entering_;
};

}  // namespace

LocalSearchResult run_swap_search(const Instance& instance, std::span<const ColumnIndex> start,
                                  const LocalSearchOptions& options) {
  SwapSearch search(instance, options);
  return search.run(start);
}

}  // namespace osvp
