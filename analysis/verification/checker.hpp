// The independent checker: recomputes a solution from the instance alone and tests every claim.
//
// It shares no code with the back ends (not even CoverState), so a bug in the incremental state
// or a solver cannot hide itself. It names the first violation: a row index with its coverage
// and demand, a conflict pair, a missing fixed column, a wrong objective or an unproved claim.
#pragma once

#include <span>
#include <string>

#include "instances/instance.hpp"
#include "solvers/solution.hpp"

namespace osvp {

struct Verdict {
  bool ok = true;
  std::string problem;  // the first violation, empty when ok
};

// Is the selection feasible (indices valid and unique, fixed columns in, demands met, no
// conflict violated)?
Verdict check_selection(const Instance& instance, std::span<const ColumnIndex> columns);

// Are the solution's claims true: feasibility for optimal/feasible, recomputed objective equal
// to the reported one, lower bound not above the objective, optimality proved by the bound, and
// no selection reported with infeasible/unknown?
Verdict check_solution(const Instance& instance, const Solution& solution);

// Does `lower_bound` prove that `objective` is optimal? With integral costs every objective is an
// integer, so a bound of 12.0000001 or 11.2 proves 12.
bool bound_proves_optimality(const Instance& instance, double lower_bound, double objective);

}  // namespace osvp
