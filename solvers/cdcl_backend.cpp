#include "solvers/cdcl_backend.hpp"

#include <cadical.hpp>

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

#include "instances/base/deadline.hpp"
#include "instances/selection_check.hpp"
#include "solvers/cover_moves.hpp"
#include "solvers/cover_state.hpp"
#include "solvers/exact/search_outcome.hpp"

namespace osvp {
namespace {

// CaDiCaL asks this between its steps; true ends the solve with "unknown".
class DeadlineTerminator final : public CaDiCaL::Terminator {
 public:
  explicit DeadlineTerminator(const Deadline& clock) : clock_(clock) {}
  bool terminate() override { return clock_.expired(); }

 private:
  const Deadline& clock_;
};

enum class Verdict { kSatisfiable, kUnsatisfiable, kUnknown };

// The formula of the header over one CaDiCaL solver. Literal of column j: j + 1; counter
// variables follow. A literal 0 stands for the constant false in the counters.
class Formula {
 public:
  Formula(const Instance& model, const Deadline& clock) : model_(model), terminator_(clock) {
    solver_.set("quiet", 1);
    next_variable_ = model.num_columns() + 1;
    for (ColumnIndex j : model.fixed_columns) clause({literal(j)});
    for (const ConflictPair& c : model.conflicts) clause({-literal(c.first), -literal(c.second)});
    // A large model's counters take a while to build: the clock is looked at between rows, and
    // a formula left incomplete is never solved.
    for (RowIndex i(0); i < RowIndex(model.num_rows()); ++i) {
      if (clock.expired()) return;
      add_row(i);
    }
    complete_ = true;
    solver_.connect_terminator(&terminator_);
  }
  ~Formula() {
    if (complete_) solver_.disconnect_terminator();
  }
  Formula(const Formula&) = delete;
  Formula& operator=(const Formula&) = delete;

  // Solves under `assumption` (0: none), within `conflicts` more conflicts (< 0: no limit).
  Verdict solve(int assumption = 0, std::int64_t conflicts = -1) {
    if (!complete_) return Verdict::kUnknown;
    if (assumption != 0) solver_.assume(assumption);
    if (conflicts >= 0)
      solver_.limit("conflicts", static_cast<int>(std::min<std::int64_t>(
                                     conflicts, std::numeric_limits<int>::max())));
    const int answer = solver_.solve();
    return answer == 10   ? Verdict::kSatisfiable
           : answer == 20 ? Verdict::kUnsatisfiable
                          : Verdict::kUnknown;
  }
  // The columns true in the last satisfying assignment, ascending.
  [[nodiscard]] std::vector<ColumnIndex> selection() {
    std::vector<ColumnIndex> out;
    for (ColumnIndex j(0); j < ColumnIndex(model_.num_columns()); ++j)
      if (solver_.val(literal(j)) > 0) out.push_back(j);
    return out;
  }
  // Adds the counter u over all columns up to `limit` and returns, for k = 1..limit, the
  // literal u_{n,k} ("at least k columns chosen") at index k - 1.
  std::vector<int> add_selection_counter(std::int32_t limit);

 private:
  static int literal(ColumnIndex j) { return j.value() + 1; }
  int new_variable() { return next_variable_++; }
  void clause(std::initializer_list<int> literals) {
    for (int l : literals)
      if (l != 0) solver_.add(l);
    solver_.add(0);
  }
  void add_row(RowIndex i);

  const Instance& model_;
  CaDiCaL::Solver solver_;
  DeadlineTerminator terminator_;
  int next_variable_ = 1;
  bool complete_ = false;  // every row is in the formula
};

// At least d of the row's columns: the sequential counter of the header, r_{t,e} for e <= d.
// r_{t,e} with t < e is false (literal 0) and never created.
void Formula::add_row(RowIndex i) {
  const std::span<const ColumnIndex> columns = model_.matrix.columns_of(i);
  const std::int32_t d = model_.demand[i];
  if (d <= 0) return;
  if (d == 1) {
    for (ColumnIndex j : columns) solver_.add(literal(j));
    solver_.add(0);  // an empty row is the empty clause: infeasible
    return;
  }
  if (static_cast<std::int32_t>(columns.size()) < d) {
    clause({});
    return;
  }
  std::vector<int> previous(static_cast<std::size_t>(d) + 1, 0), current(previous.size(), 0);
  for (std::size_t t = 0; t < columns.size(); ++t) {
    const int x = literal(columns[t]);
    const std::size_t top = std::min<std::size_t>(d, t + 1);
    for (std::size_t e = 1; e <= top; ++e) {
      const int r = new_variable();
      current[e] = r;
      clause({-r, previous[e], x});
      if (e > 1) clause({-r, previous[e], previous[e - 1]});
    }
    std::swap(previous, current);
  }
  clause({previous[static_cast<std::size_t>(d)]});
}

// u_{t,e}: implied upwards (x_t and u_{t-1,e-1} give u_{t,e}; u_{t-1,e} gives u_{t,e}), so any
// assignment with k chosen columns makes u_{n,k} true, and assuming -u_{n,k} allows fewer only.
// u_{t,e} with t < e is false (literal 0) and never created; with fewer than `limit` columns the
// missing u_{n,k} are 0 too, and the caller never assumes them.
std::vector<int> Formula::add_selection_counter(std::int32_t limit) {
  std::vector<int> previous(static_cast<std::size_t>(limit) + 1, 0), current(previous.size(), 0);
  for (ColumnIndex j(0); j < ColumnIndex(model_.num_columns()); ++j) {
    const int x = literal(j);
    const std::size_t top = std::min<std::size_t>(limit, static_cast<std::size_t>(j.value()) + 1);
    for (std::size_t e = 1; e <= top; ++e) {
      const int u = new_variable();
      current[e] = u;
      if (previous[e] != 0) clause({-previous[e], u});
      if (e == 1)
        clause({-x, u});
      else if (previous[e - 1] != 0)
        clause({-x, -previous[e - 1], u});
    }
    std::swap(previous, current);
  }
  return {previous.begin() + 1, previous.end()};
}

// The selection of a satisfying assignment without its redundant columns (most expensive first,
// the higher index first among equal costs), so that what is reported and carried is lean.
std::vector<ColumnIndex> without_redundant(const Instance& model,
                                           const std::vector<ColumnIndex>& selection) {
  CoverState state(model);
  for (ColumnIndex j : selection) state.select(j);
  remove_redundant_columns(state, RedundancyTieBreak::kHigherIndex);
  std::vector<ColumnIndex> out = state.selection();
  std::sort(out.begin(), out.end());
  return out;
}

bool has_equal_costs(const Instance& model) {
  return std::adjacent_find(model.cost.begin(), model.cost.end(), std::not_equal_to<>()) ==
         model.cost.end();
}

// Descends on the number of columns until the formula says no fewer exist (header). `outcome`
// holds a selection on entry.
void minimize(Formula& formula, const Instance& model, const Deadline& clock,
              const SolverOptions& options, SearchOutcome& outcome) {
  const auto count = static_cast<std::int32_t>(outcome.columns.size());
  if (static_cast<std::int64_t>(model.num_columns()) * count > kMaxCounterLiterals) {
    outcome.unfinished = "not minimized: the selection counter would exceed " +
                         std::to_string(kMaxCounterLiterals) + " variables";
    return;
  }
  const std::vector<int> at_least = formula.add_selection_counter(count);
  for (;;) {
    const std::int32_t k = static_cast<std::int32_t>(outcome.columns.size());
    const Verdict v = formula.solve(-at_least[static_cast<std::size_t>(k) - 1]);
    if (v == Verdict::kUnsatisfiable) {  // no selection of fewer than k columns
      outcome.closed = true;
      outcome.bound = outcome.objective;
      return;
    }
    if (v == Verdict::kUnknown) {
      outcome.unfinished = why_unfinished(clock, options, true);
      return;
    }
    outcome.columns = without_redundant(model, formula.selection());
    outcome.objective = selection_cost(model, outcome.columns);
  }
}

}  // namespace

struct CdclDecision::Impl {
  Impl(const Instance& m, const Deadline& clock) : model(m), formula(m, clock) {}
  const Instance& model;
  Formula formula;
  std::vector<ColumnIndex> selection;
};

CdclDecision::CdclDecision(const Instance& model, const Deadline& clock)
    : impl_(std::make_unique<Impl>(model, clock)) {}
CdclDecision::~CdclDecision() = default;

CdclDecision::Answer CdclDecision::solve(std::int64_t conflicts) {
  const Verdict v = impl_->formula.solve(0, conflicts);
  if (v == Verdict::kUnsatisfiable) return Answer::kInfeasible;
  if (v == Verdict::kUnknown) return Answer::kUndecided;
  impl_->selection = without_redundant(impl_->model, impl_->formula.selection());
  return Answer::kFeasible;
}

std::vector<ColumnIndex> CdclDecision::selection() const {
  return impl_->selection;
}

Solution CdclBackend::solve(const Instance& model, const SolverOptions& options) {
  const Deadline clock(options.time_limit_seconds, options.interrupt);
  Formula formula(model, clock);
  SearchOutcome outcome;
  const Verdict v = formula.solve();
  if (v == Verdict::kUnsatisfiable) {
    outcome.closed = true;
    outcome.infeasible = kCdclProvedInfeasible;
  } else if (v == Verdict::kUnknown) {
    outcome.unfinished = why_unfinished(clock, options, false);
  } else {
    outcome.has_selection = true;
    outcome.columns = without_redundant(model, formula.selection());
    outcome.objective = selection_cost(model, outcome.columns);
    if (options.stop_at_first_solution)
      outcome.unfinished = why_unfinished(clock, options, true);
    else if (!has_equal_costs(model) || model.num_columns() == 0)
      outcome.unfinished = "not minimized: the CDCL back end minimizes equal costs only";
    else
      minimize(formula, model, clock, options, outcome);
  }
  Solution s = solution_from(std::move(outcome));
  s.backend = name();
  s.seed = options.seed;
  s.seconds = clock.elapsed();
  return s;
}

}  // namespace osvp
