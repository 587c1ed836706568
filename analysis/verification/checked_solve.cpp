#include "analysis/verification/checked_solve.hpp"

#include <algorithm>

#include "analysis/verification/checker.hpp"
#include "solvers/postsolve.hpp"

namespace osvp {

Solution solve_checked(Backend& backend, const Instance& model, const SolverOptions& options) {
  Solution solution = backend.solve(model, options);
  if (solution.backend.empty()) solution.backend = backend.name();
  const Verdict verdict = check_solution(model, solution);
  if (!verdict.ok)
    throw CheckFailure("checker rejected the result on " + model.name + ": " + verdict.problem);
  return solution;
}

namespace {

void check_or_throw(const Instance& model, const Solution& solution, const std::string& where) {
  const Verdict verdict = check_solution(model, solution);
  if (!verdict.ok)
    throw CheckFailure("checker rejected the result on " + model.name + " (" + where +
                       "): " + verdict.problem);
}

// The reduced columns of a model selection (forced and removed columns dropped).
std::vector<ColumnIndex> to_reduced_columns(const PresolveResult& presolve,
                                            const std::vector<ColumnIndex>& columns) {
  std::vector<ColumnIndex> out;
  for (ColumnIndex j : columns) {
    const auto it =
        std::lower_bound(presolve.column_origin.begin(), presolve.column_origin.end(), j);
    if (it != presolve.column_origin.end() && *it == j)
      out.emplace_back(static_cast<std::int32_t>(it - presolve.column_origin.begin()));
  }
  return out;
}

}  // namespace

PresolvedSolve solve_with_presolve_checked(Backend& backend, const Instance& model,
                                           const SolverOptions& options, bool use_presolve) {
  PresolvedSolve out;
  if (!use_presolve) {
    out.solution = solve_checked(backend, model, options);
    out.solution.options.emplace_back("presolve", "off");
    return out;
  }
  out.presolve = presolve(model);
  const PresolveResult& p = *out.presolve;
  if (presolve_decided(p)) {
    out.solution = solution_from_presolve(p, backend.name());
  } else {
    SolverOptions reduced_options = options;
    reduced_options.time_limit_seconds = std::max(1e-3, options.time_limit_seconds - p.seconds);
    if (options.initial_solution)
      reduced_options.initial_solution = to_reduced_columns(p, *options.initial_solution);
    Solution reduced = backend.solve(p.reduced, reduced_options);
    if (reduced.backend.empty()) reduced.backend = backend.name();
    check_or_throw(p.reduced, reduced, "presolved model");
    out.solution = postsolve_solution(p, reduced);
    out.solution.seconds += p.seconds;
  }
  out.solution.options.emplace_back("presolve", "on");
  record_presolve_statistics(p, out.solution);
  check_or_throw(model, out.solution, "after postsolve");
  return out;
}

}  // namespace osvp
