// A cheap feasibility test of a selection S of columns against the model of instances/instance.hpp:
// every index in range and listed once, fixed columns in S, |S ∩ columns_of(i)| >= demand_i for
// every row, no conflict pair inside S. O(columns + nonzeros + conflicts).
//
// The solvers' own check before they trust a selection from outside (an
// initial solution, a heuristic's); analysis/verification/checker.hpp re-checks every reported
// solution independently, with a reason for each failure.
#pragma once

#include <optional>
#include <span>

#include "instances/instance.hpp"

namespace osvp {

// The cost of `columns` when they are a feasible selection of `model`, else nullopt.
std::optional<double> cost_if_feasible(const Instance& model, std::span<const ColumnIndex> columns);

// The sum of the costs of `columns` (indices in range; feasibility is not checked), in their order.
double selection_cost(const Instance& model, std::span<const ColumnIndex> columns);

}  // namespace osvp
