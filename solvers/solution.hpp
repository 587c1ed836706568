// What every back end returns: a selection of columns and the claims made about it.
//
// "optimal" and "infeasible" are claims with proof obligations: optimal means the back end proved
// lower_bound == objective (for integral costs, ceil(lower_bound) >= objective); infeasible means
// it proved that no selection satisfies the model. A back end that stops without a solution and
// without a proof says "unknown" ("no solution found"), never "infeasible". The checker in
// analysis/ re-verifies every claim it can before a result is reported.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "instances/base/enum_names.hpp"
#include "instances/base/strong_index.hpp"

namespace osvp {

enum class SolveStatus {
  kOptimal,     // feasible, and proved optimal
  kFeasible,    // feasible, optimality not proved (time limit, heuristic)
  kInfeasible,  // proved that no feasible selection exists
  kUnknown,     // no feasible selection found and no proof of infeasibility
};

inline constexpr EnumNames<SolveStatus, 4> kSolveStatusNames{
    {{SolveStatus::kOptimal, "optimal"},
     {SolveStatus::kFeasible, "feasible"},
     {SolveStatus::kInfeasible, "infeasible"},
     {SolveStatus::kUnknown, "unknown"}}};

std::string status_name(SolveStatus status);
bool status_from_name(const std::string& name, SolveStatus& status);
inline bool has_solution(SolveStatus s) {
  return s == SolveStatus::kOptimal || s == SolveStatus::kFeasible;
}

struct Solution {
  std::vector<ColumnIndex> columns;                            // selected columns, sorted ascending
  double objective = std::numeric_limits<double>::infinity();  // +inf without a solution
  SolveStatus status = SolveStatus::kUnknown;
  double lower_bound = 0.0;  // proved lower bound on the optimum (costs are >= 0)
  std::string backend;
  double seconds = 0.0;
  std::uint64_t seed = 0;
  std::string message;  // why: infeasibility reason, "time limit", ...
  // Effective options and per-back-end statistics (nodes, moves, iterations, ...), in order.
  std::vector<std::pair<std::string, std::string>> options;
  std::vector<std::pair<std::string, double>> statistics;

  void set_statistic(const std::string& key, double value);
  [[nodiscard]] double statistic(const std::string& key, double fallback = 0.0) const;
  // Relative gap (objective - bound) / objective, 0 when optimal, +inf without a solution.
  [[nodiscard]] double gap() const;
};

}  // namespace osvp
