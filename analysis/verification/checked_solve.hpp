// Every result passes the checker before anyone sees it.
//
// solve_checked runs a back end and verifies the returned solution's claims with the
// independent checker; a rejected result is a bug in osvp, reported as CheckFailure (never
// silently replaced or downgraded), so no table can ever contain an unverified number.
#pragma once

#include <optional>
#include <stdexcept>

#include "formulations/presolve.hpp"
#include "instances/instance.hpp"
#include "solvers/backend.hpp"

namespace osvp {

class CheckFailure : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

Solution solve_checked(Backend& backend, const Instance& model, const SolverOptions& options);

// The default path of `osvp solve`: presolve `model` (formulations/presolve.hpp), run the back end
// on the reduced model and check its result there, map it back onto `model` and check it again
// against `model` itself, the model the user asked about. When presolve decides the model alone
// (infeasible, or nothing left) no back end runs. The time limit covers presolve and solve; an
// initial solution is mapped onto the reduced columns. With use_presolve = false this is
// solve_checked.
struct PresolvedSolve {
  Solution solution;                       // on `model`, checked
  std::optional<PresolveResult> presolve;  // when presolve ran
};
PresolvedSolve solve_with_presolve_checked(Backend& backend, const Instance& model,
                                           const SolverOptions& options, bool use_presolve = true);

}  // namespace osvp
