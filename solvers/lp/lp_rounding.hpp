// From a fractional LP point to integer selections: threshold and randomized rounding, each
// followed by conflict repair, greedy completion and redundancy removal.
//
// Threshold rounding with a guarantee for multi-cover. Work on the rows left after fixing (f_i
// free columns, remaining demand d_i >= 1) and let g = max_i (f_i - d_i + 1); select every free
// column with x_j >= t = 1/g. If a row had only k <= d_i - 1 selected columns, its LP coverage
// would be
//   sum x_j < k + (f_i - k) t <= (d_i - 1) + (f_i - d_i + 1) t <= d_i
// (the middle bound grows with k since t <= 1), contradicting sum x_j >= d_i. So the selection
// covers every row, and it costs at most sum c_j x_j / t = g * LP. For set cover (d = 1) this is
// the classic f-approximation with f = max row length; for multi-cover the guarantee improves as
// demands approach row lengths. Ipopt's x satisfies the rows only to its tolerance, so the
// threshold is lowered by 1e-9 (selecting slightly more) and any remaining deficit is repaired
// greedily.
//
// Conflicts are outside the guarantee (with t <= 1/2 both ends of a conflict may be selected): a
// violated pair loses the endpoint with the smaller x (ties: the more expensive, then the higher
// index; fixed columns are never dropped), then complete_greedily (solvers/greedy.hpp) fills the
// deficits with allowed columns and removes redundant ones. Randomized rounding selects each free
// column independently with probability x_j (one seeded stream, several rounds) and is repaired
// the same way. The cheapest feasible selection wins (ties: the earliest: threshold first).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "instances/base/deadline.hpp"
#include "instances/instance.hpp"

namespace osvp {

// t = 1/g as above (1 when no row is left after fixing).
double rounding_threshold(const Instance& model);

struct RoundingResult {
  bool feasible = false;
  std::vector<ColumnIndex> columns;  // best selection, sorted
  double cost = 0;
  std::string method;  // "threshold" or "random round K"
  double threshold = 1;
  bool threshold_feasible = false;
  double threshold_cost = 0;  // after repair and redundancy removal
  std::int32_t rounds_tried = 0;
  std::int32_t rounds_feasible = 0;
  std::string message;  // why nothing was found
};

// x: one value per column (fixed columns 1). Stops when `deadline` expires: no threshold pass
// after it, the greedy repair of a pass gives up at it, no further random rounds.
RoundingResult round_lp_solution(const Instance& model, const ColumnVector<double>& x,
                                 std::uint64_t seed, std::int32_t random_rounds,
                                 const Deadline& deadline);

}  // namespace osvp
