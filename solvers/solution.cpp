#include "solvers/solution.hpp"

#include <cmath>

namespace osvp {

std::string status_name(SolveStatus status) {
  return std::string(name_of(kSolveStatusNames, status));
}

bool status_from_name(const std::string& name, SolveStatus& status) {
  const std::optional<SolveStatus> s = value_of(kSolveStatusNames, name);
  if (s) status = *s;
  return s.has_value();
}

void Solution::set_statistic(const std::string& key, double value) {
  for (auto& [k, v] : statistics) {
    if (k == key) {
      v = value;
      return;
    }
  }
  statistics.emplace_back(key, value);
}

double Solution::statistic(const std::string& key, double fallback) const {
  for (const auto& [k, v] : statistics)
    if (k == key) return v;
  return fallback;
}

double Solution::gap() const {
  if (!has_solution(status)) return std::numeric_limits<double>::infinity();
  if (status == SolveStatus::kOptimal) return 0.0;
  if (objective <= 0) return 0.0;
  return std::max(0.0, (objective - lower_bound) / objective);
}

}  // namespace osvp
