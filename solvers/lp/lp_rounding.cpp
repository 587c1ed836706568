#include "solvers/lp/lp_rounding.hpp"

#include <algorithm>

#include "instances/base/random.hpp"
#include "solvers/cover_state.hpp"
#include "solvers/greedy.hpp"

namespace osvp {
namespace {

constexpr double kThresholdSlack = 1e-9;

// Columns that can be chosen at all: not fixed (always in) and not in conflict with a fixed one.
ColumnVector<std::uint8_t> free_columns(const Instance& model) {
  ColumnVector<std::uint8_t> free(static_cast<std::size_t>(model.num_columns()), 1);
  for (const auto& p : model.conflicts) {
    if (model.is_fixed(p.first)) free[p.second] = 0;
    if (model.is_fixed(p.second)) free[p.first] = 0;
  }
  for (ColumnIndex j : model.fixed_columns) free[j] = 0;
  return free;
}

// Which endpoint of a violated conflict to drop: smaller x, then more expensive, then higher index.
ColumnIndex endpoint_to_drop(const Instance& model, const ColumnVector<double>& x, ColumnIndex a,
                             ColumnIndex b) {
  if (model.is_fixed(a)) return b;
  if (model.is_fixed(b)) return a;
  if (x[a] != x[b]) return x[a] < x[b] ? a : b;
  if (model.cost[a] != model.cost[b]) return model.cost[a] > model.cost[b] ? a : b;
  return std::max(a, b);
}

// Repairs conflicts, completes greedily and removes redundancy. Returns false if stuck.
bool repair(const Instance& model, const ColumnVector<double>& x, std::vector<std::uint8_t>& chosen,
            std::vector<ColumnIndex>& columns, double& cost, const Deadline& deadline) {
  for (const auto& p : model.conflicts) {
    const auto a = static_cast<std::size_t>(p.first.value()),
               b = static_cast<std::size_t>(p.second.value());
    if (chosen[a] && chosen[b])
      chosen[static_cast<std::size_t>(endpoint_to_drop(model, x, p.first, p.second).value())] = 0;
  }
  CoverState state(model);
  for (ColumnIndex j : index_range<ColumnIndex>(model.num_columns()))
    if (chosen[static_cast<std::size_t>(j.value())]) state.select(j);
  if (state.violated_conflicts() > 0) return false;  // two fixed columns conflict
  GreedyResult completed = complete_greedily(state, &deadline);
  if (!completed.feasible) return false;
  columns = std::move(completed.columns);
  cost = completed.cost;
  return true;
}

std::vector<std::uint8_t> fixed_selection(const Instance& model) {
  std::vector<std::uint8_t> chosen(static_cast<std::size_t>(model.num_columns()), 0);
  for (ColumnIndex j : model.fixed_columns) chosen[static_cast<std::size_t>(j.value())] = 1;
  return chosen;
}

void keep_if_better(RoundingResult& result, std::vector<ColumnIndex>& columns, double cost,
                    const std::string& method) {
  if (result.feasible && cost >= result.cost) return;
  result.feasible = true;
  result.columns = std::move(columns);
  result.cost = cost;
  result.method = method;
}

}  // namespace

double rounding_threshold(const Instance& model) {
  const ColumnVector<std::uint8_t> free = free_columns(model);
  std::int32_t g = 1;
  for (RowIndex i : index_range<RowIndex>(model.num_rows())) {
    std::int32_t fixed = 0, available = 0;
    for (ColumnIndex j : model.matrix.columns_of(i)) {
      fixed += model.is_fixed(j);
      available += free[j];
    }
    const std::int32_t need = model.demand[i] - fixed;
    if (need >= 1) g = std::max(g, available - need + 1);
  }
  return 1.0 / static_cast<double>(g);
}

RoundingResult round_lp_solution(const Instance& model, const ColumnVector<double>& x,
                                 std::uint64_t seed, std::int32_t random_rounds,
                                 const Deadline& deadline) {
  RoundingResult result;
  const ColumnVector<std::uint8_t> free = free_columns(model);
  result.threshold = rounding_threshold(model);
  if (!deadline.expired()) {
    std::vector<std::uint8_t> chosen = fixed_selection(model);
    for (ColumnIndex j : index_range<ColumnIndex>(model.num_columns()))
      if (free[j] && x[j] >= result.threshold - kThresholdSlack)
        chosen[static_cast<std::size_t>(j.value())] = 1;
    std::vector<ColumnIndex> columns;
    double cost = 0;
    if (repair(model, x, chosen, columns, cost, deadline)) {
      result.threshold_feasible = true;
      result.threshold_cost = cost;
      keep_if_better(result, columns, cost, "threshold");
    }
  }
  Random rng(seed);
  for (std::int32_t round = 1; round <= random_rounds && !deadline.expired(); ++round) {
    ++result.rounds_tried;
    std::vector<std::uint8_t> chosen = fixed_selection(model);
    for (ColumnIndex j : index_range<ColumnIndex>(model.num_columns())) {
      const double u = rng.uniform();  // drawn for every column: the stream does not depend on x
      if (free[j] && u < x[j]) chosen[static_cast<std::size_t>(j.value())] = 1;
    }
    std::vector<ColumnIndex> columns;
    double cost = 0;
    if (!repair(model, x, chosen, columns, cost, deadline)) continue;
    ++result.rounds_feasible;
    keep_if_better(result, columns, cost, "random round " + std::to_string(round));
  }
  if (!result.feasible && deadline.expired())
    result.message = std::string("rounding found no feasible selection before the ") +
                     (deadline.interrupted() ? "interrupt" : "time limit");
  else if (!result.feasible)
    result.message = "rounding found no feasible selection (threshold and " +
                     std::to_string(result.rounds_tried) +
                     " random rounds, each repaired greedily)";
  return result;
}

}  // namespace osvp
