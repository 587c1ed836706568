// The CBC reference back end: the same model through COIN-OR CBC's library (C interface).
//
// CBC is the independent reference the exact back end is measured and tested against, so it
// gets the model exactly as written (coverage rows A x >= d, conflict rows x_a + x_b <= 1, fixed
// columns as lower bounds 1) with no osvp presolve, single-threaded, with CBC's own default
// strategy (its presolve, cuts and heuristics). Its claims go through the checker like any other
// back end's: "optimal" only when CBC reports a proof and its best possible bound proves the
// objective, "infeasible" only when CBC proves it. The reported objective is the cost of the
// selected columns (recomputed exactly); CBC's own floating value is kept as a statistic.
//
// Time limit and Ctrl-C. CBC looks at its clock only between phases and spends seconds in its
// set-up on a large model (rail507: ~6 s before the first check), and while it runs it takes
// over SIGINT. So with a finite limit or an interrupt flag the solve runs in a child process
// (instances/base/child_process.hpp) that is killed at the limit plus 5 % plus 30 ms, or as soon as
// the flag is set: the caller gets "unknown" with bound 0 instead of an overrun. When CBC stops
// itself in time, its incumbent and bound come back unchanged.
#pragma once

#include "solvers/backend.hpp"

namespace osvp {

class CbcBackend final : public Backend {
 public:
  [[nodiscard]] std::string name() const override { return "cbc"; }
  [[nodiscard]] bool is_exact() const override { return true; }
  Solution solve(const Instance& model, const SolverOptions& options) override;
};

std::string cbc_version();

}  // namespace osvp
