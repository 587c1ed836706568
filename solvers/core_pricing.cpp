#include "solvers/core_pricing.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace osvp {

ColumnVector<double> reduced_costs(const Instance& in, std::span<const double> u) {
  ColumnVector<double> reduced(static_cast<std::size_t>(in.num_columns()), 0.0);
  for (ColumnIndex j : index_range<ColumnIndex>(in.num_columns())) {
    double r = in.cost[j];
    for (RowIndex i : in.matrix.rows_of(j)) r -= u[static_cast<std::size_t>(i.value())];
    reduced[j] = r;
  }
  return reduced;
}

LagrangianResult optimize_lagrangian_on_cores(const Instance& in, std::span<const ColumnIndex> keep,
                                              const CorePricingOptions& options,
                                              const std::function<bool()>& should_stop) {
  LagrangianResult best;
  best.multipliers =
      options.lagrangian.start != nullptr ? *options.lagrangian.start : initial_multipliers(in);
  best.reduced_costs = reduced_costs(in, best.multipliers.raw());
  best.value = lagrangian_value(in, best.multipliers.raw());
  RowVector<double> u = best.multipliers;
  ColumnVector<double> reduced = best.reduced_costs;
  for (std::int32_t round = 0; round < options.rounds; ++round) {
    if (should_stop && should_stop()) break;
    const ColumnCore core =
        restrict_to_columns(in, select_core_columns(in, reduced, keep, options.core));
    LagrangianOptions on_core = options.lagrangian;
    on_core.start = &u;
    const LagrangianResult r = optimize_lagrangian(core.model, on_core, should_stop);
    best.iterations += r.iterations;
    u = r.multipliers;
    reduced = reduced_costs(in, u.raw());
    const double value = lagrangian_value(in, u.raw());
    if (value > best.value) {
      best.value = value;
      best.multipliers = u;
      best.reduced_costs = reduced;
    }
  }
  best.lower_bound = valid_lower_bound(in, best.value);
  return best;
}

}  // namespace osvp
