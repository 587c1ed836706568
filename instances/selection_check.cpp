#include "instances/selection_check.hpp"

#include <cstdint>

namespace osvp {

std::optional<double> cost_if_feasible(const Instance& model,
                                       std::span<const ColumnIndex> columns) {
  ColumnVector<std::uint8_t> chosen(static_cast<std::size_t>(model.num_columns()), 0);
  double cost = 0;
  for (ColumnIndex j : columns) {
    if (j.value() < 0 || j.value() >= model.num_columns() || chosen[j]) return std::nullopt;
    chosen[j] = 1;
    cost += model.cost[j];
  }
  for (ColumnIndex j : model.fixed_columns)
    if (!chosen[j]) return std::nullopt;
  for (const ConflictPair& p : model.conflicts)
    if (chosen[p.first] && chosen[p.second]) return std::nullopt;
  for (RowIndex i : index_range<RowIndex>(model.num_rows())) {
    std::int32_t c = 0;
    for (ColumnIndex j : model.matrix.columns_of(i)) c += chosen[j];
    if (c < model.demand[i]) return std::nullopt;
  }
  return cost;
}

double selection_cost(const Instance& model, std::span<const ColumnIndex> columns) {
  double cost = 0;
  for (ColumnIndex j : columns) cost += model.cost[j];
  return cost;
}

}  // namespace osvp
