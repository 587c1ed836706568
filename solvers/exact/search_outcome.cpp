#include "solvers/exact/search_outcome.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osvp {

Solution solution_from(SearchOutcome outcome) {
  Solution s;
  if (outcome.has_selection) {
    s.columns = std::move(outcome.columns);
    s.objective = outcome.objective;
    s.status = outcome.closed ? SolveStatus::kOptimal : SolveStatus::kFeasible;
    // max(0, min(bound, objective)): std::min keeps a NaN bound, std::max then gives 0.
    s.lower_bound = std::max(0.0, std::min(outcome.bound, outcome.objective));
    if (!outcome.closed) s.message = std::move(outcome.unfinished);
  } else if (outcome.closed) {
    s.status = SolveStatus::kInfeasible;
    s.lower_bound = std::numeric_limits<double>::infinity();
    s.message = std::move(outcome.infeasible);
  } else {
    s.status = SolveStatus::kUnknown;
    s.lower_bound = std::isfinite(outcome.bound) ? std::max(0.0, outcome.bound) : 0.0;
    s.message = std::move(outcome.unfinished);
  }
  return s;
}

std::string why_unfinished(const Deadline& clock, const SolverOptions& options,
                           bool has_selection) {
  if (!has_selection)
    return clock.interrupted() ? "interrupted without a solution"
                               : "time limit reached without a solution";
  return clock.interrupted()              ? "interrupted"
         : options.stop_at_first_solution ? "stopped at the first solution"
                                          : "time limit reached";
}

}  // namespace osvp
