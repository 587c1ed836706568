#include "analysis/verification/checker.hpp"

#include <cmath>
#include <vector>

namespace osvp {
namespace {

Verdict violation(std::string problem) {
  return {false, std::move(problem)};
}

double objective_tolerance(double objective) {
  return 1e-9 * std::max(1.0, std::abs(objective));
}

}  // namespace

bool bound_proves_optimality(const Instance& instance, double lower_bound, double objective) {
  if (instance.has_integral_costs()) return std::ceil(lower_bound - 1e-6) >= objective - 1e-9;
  return lower_bound >= objective - 1e-6 * std::max(1.0, std::abs(objective));
}

Verdict check_selection(const Instance& instance, std::span<const ColumnIndex> columns) {
  const std::int32_t n = instance.num_columns();
  std::vector<char> chosen(static_cast<std::size_t>(n), 0);
  for (ColumnIndex j : columns) {
    if (j.value() < 0 || j.value() >= n)
      return violation("column " + std::to_string(j.value()) + " is out of range [0, " +
                       std::to_string(n) + ")");
    if (chosen[static_cast<std::size_t>(j.value())])
      return violation("column " + std::to_string(j.value()) + " is selected twice");
    chosen[static_cast<std::size_t>(j.value())] = 1;
  }
  for (ColumnIndex j : instance.fixed_columns)
    if (!chosen[static_cast<std::size_t>(j.value())])
      return violation("fixed column " + std::to_string(j.value()) + " is not selected");
  for (RowIndex i : index_range<RowIndex>(instance.num_rows())) {
    std::int32_t covered = 0;
    for (ColumnIndex j : instance.matrix.columns_of(i))
      covered += chosen[static_cast<std::size_t>(j.value())];
    if (covered < instance.demand[i])
      return violation("row " + std::to_string(i.value()) + " is covered " +
                       std::to_string(covered) + " times but demands " +
                       std::to_string(instance.demand[i]));
  }
  for (const auto& p : instance.conflicts)
    if (chosen[static_cast<std::size_t>(p.first.value())] &&
        chosen[static_cast<std::size_t>(p.second.value())])
      return violation("conflicting columns " + std::to_string(p.first.value()) + " and " +
                       std::to_string(p.second.value()) + " are both selected");
  return {};
}

Verdict check_solution(const Instance& instance, const Solution& solution) {
  // A solution read from a file need not name its back end (osvp verify).
  const std::string who = solution.backend.empty() ? std::string("the solution ")
                                                   : "back end '" + solution.backend + "' ";
  if (!has_solution(solution.status)) {
    if (!solution.columns.empty())
      return violation(who + "reports '" + status_name(solution.status) +
                       "' but lists a selection");
    if (solution.status == SolveStatus::kInfeasible && !std::isinf(solution.lower_bound) &&
        solution.lower_bound < 0)
      return violation(who + "claims infeasibility with a negative bound");
    return {};
  }
  Verdict feasible = check_selection(instance, solution.columns);
  if (!feasible.ok) return violation(who + "selects an infeasible set: " + feasible.problem);
  double objective = 0;
  for (ColumnIndex j : solution.columns) objective += instance.cost[j];
  if (std::abs(objective - solution.objective) > objective_tolerance(objective))
    return violation(who + "reports objective " + std::to_string(solution.objective) +
                     " but the selection costs " + std::to_string(objective));
  if (!std::isfinite(solution.lower_bound) && solution.lower_bound > 0)
    return violation(who + "reports an infinite lower bound together with a solution");
  if (solution.lower_bound > objective + 1e-6 * std::max(1.0, std::abs(objective)))
    return violation(who + "reports lower bound " + std::to_string(solution.lower_bound) +
                     " above the objective " + std::to_string(objective) + " of its own solution");
  if (solution.status == SolveStatus::kOptimal &&
      !bound_proves_optimality(instance, solution.lower_bound, objective))
    return violation(who + "claims optimality but its bound " +
                     std::to_string(solution.lower_bound) + " does not prove objective " +
                     std::to_string(objective));
  return {};
}

}  // namespace osvp
