// The core of a large covering model: the columns that Lagrangian pricing rates as likely in a
// good solution, as a model of its own (Caprara, Fischetti and Toth 1999).
//
// With reduced costs r_j (solvers/lagrangian.hpp), the core holds
//   - for every row i, the max(per_row, demand_i) columns of i of smallest r_j (all of them when
//     the row has fewer), so that every row can still be covered;
//   - the columns with r_j < threshold, at most `max_columns` of them, smallest r_j first;
//   - the fixed columns and the `keep` columns (e.g. a start selection).
// Ties on r_j break on the lower index, so the core is a function of its inputs.
//
// The core model is the original restricted to those columns: the same rows and demands, the
// columns renumbered in increasing order (column k of the core is original[k]), the conflicts
// between two core columns, the fixed columns. Any feasible selection of the core model, mapped
// through `original`, is a feasible selection of the original with the same cost; the converse
// does not hold, so the core's optimum is only an upper bound of the original's.
// Cost: O(nonzeros + columns log columns).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "instances/instance.hpp"

namespace osvp {

struct CoreOptions {
  std::int32_t per_row = 5;
  double threshold = 0.1;
  std::int32_t max_columns = 0;  // <= 0: 5 x rows (CFT)
};

struct ColumnCore {
  Instance model;
  std::vector<ColumnIndex> original;  // sorted: core column k is original[k]

  [[nodiscard]] ColumnIndex to_original(ColumnIndex k) const {
    return original[static_cast<std::size_t>(k.value())];
  }
};

// The sorted core columns of the header comment.
std::vector<ColumnIndex> select_core_columns(const Instance& instance,
                                             const ColumnVector<double>& reduced_costs,
                                             std::span<const ColumnIndex> keep,
                                             const CoreOptions& options);

// The model restricted to `columns` (sorted, unique, every fixed column among them).
ColumnCore restrict_to_columns(const Instance& instance, std::vector<ColumnIndex> columns);

}  // namespace osvp
