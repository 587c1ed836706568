// The one assembly of a Solution from what an exact search ended with (own branch-and-bound,
// its orbital regions, CBC), so that status, bound and message mean the same for every search.
//
// Rules (the claims of solvers/solution.hpp):
// - with a selection: optimal when the search closed, else feasible with `unfinished` as the
//   message; lower_bound = bound clamped into [0, objective] (a bound of +inf, as when every
//   other region is infeasible, gives the objective; -inf or NaN give 0);
// - without one: infeasible when the search closed (lower_bound +inf, message `infeasible`),
//   else unknown with lower_bound max(0, bound) when finite, 0 otherwise, message `unfinished`.
// Cost: O(1) plus the move of the columns.
#pragma once

#include <string>
#include <vector>

#include "instances/base/deadline.hpp"
#include "solvers/backend.hpp"
#include "solvers/solution.hpp"

namespace osvp {

// Plain data: what a search has at its end.
struct SearchOutcome {
  bool has_selection = false;
  std::vector<ColumnIndex> columns;  // sorted ascending; meaningful with has_selection
  double objective = 0.0;            // cost of `columns`
  bool closed = false;               // the search proved its claim (optimality, or infeasibility)
  double bound = 0.0;      // a proved lower bound on the optimum (any value; clamped as above)
  std::string unfinished;  // why the search stopped before closing ("" when nothing to say)
  std::string infeasible;  // the statement of the proof, when closed without a selection
};

// Fills columns, objective, status, lower_bound and message; the caller adds back end, seed,
// options, statistics and seconds.
Solution solution_from(SearchOutcome outcome);

// Why a search ended before closing its tree, with or without a selection in hand.
std::string why_unfinished(const Deadline& clock, const SolverOptions& options, bool has_selection);

inline constexpr const char* kProvedInfeasible =
    "branch-and-bound proved that no selection satisfies the model";

}  // namespace osvp
