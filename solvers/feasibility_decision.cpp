#include "solvers/feasibility_decision.hpp"

#include <algorithm>

#include "instances/base/deadline.hpp"
#include "instances/selection_check.hpp"
#include "solvers/cdcl_backend.hpp"
#include "solvers/exact/node_search.hpp"
#include "solvers/exact/search_outcome.hpp"

namespace osvp {
namespace {

// The budgets grow by 4 per round up to this round (the clock ends longer decisions).
constexpr int kLastGrowingRound = 12;

std::int64_t round_budget(std::int64_t base, int round) {
  return base << (2 * std::min(round, kLastGrowingRound));
}

// One round of the node search: true when it decided (`outcome` filled).
bool search_round(const Instance& model, const SolverOptions& options, const Deadline& clock,
                  int round, SearchOutcome& outcome) {
  SolverOptions first = options;
  first.stop_at_first_solution = true;
  first.time_limit_seconds = clock.remaining();
  const SearchResult r =
      NodeSearch(model, first, stopping_after(round_budget(kDecisionNodes, round))).run();
  if (has_solution(r.solution.status)) {
    outcome.has_selection = true;
    outcome.columns = r.solution.columns;
    outcome.objective = r.solution.objective;
    return true;
  }
  if (r.solution.status == SolveStatus::kInfeasible) {
    outcome.closed = true;
    outcome.infeasible = kProvedInfeasible;
    return true;
  }
  return false;
}

}  // namespace

Solution FeasibilityDecider::solve(const Instance& model, const SolverOptions& options) {
  const Deadline clock(options.time_limit_seconds, options.interrupt);
  CdclDecision cdcl(model, clock);
  SearchOutcome outcome;
  std::string by;
  int round = 0;
  for (;; ++round) {
    const CdclDecision::Answer a = cdcl.solve(round_budget(kDecisionConflicts, round));
    if (a != CdclDecision::Answer::kUndecided) {
      by = "cdcl";
      if (a == CdclDecision::Answer::kFeasible) {
        outcome.has_selection = true;
        outcome.columns = cdcl.selection();
        outcome.objective = selection_cost(model, outcome.columns);
      } else {
        outcome.closed = true;
        outcome.infeasible = kCdclProvedInfeasible;
      }
      break;
    }
    if (clock.expired()) break;
    if (search_round(model, options, clock, round, outcome)) {
      by = "branch-and-bound";
      break;
    }
    if (clock.expired()) break;
  }
  outcome.unfinished = why_unfinished(clock, options, outcome.has_selection);
  if (outcome.has_selection && !options.stop_at_first_solution)
    outcome.unfinished = "a feasibility decision does not minimize";
  Solution s = solution_from(std::move(outcome));
  s.backend = name();
  s.seed = options.seed;
  s.options = {{"decided_by", by.empty() ? "none" : by}};
  s.set_statistic("decision_rounds", round + 1);
  s.seconds = clock.elapsed();
  return s;
}

}  // namespace osvp
