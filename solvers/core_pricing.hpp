// Subgradient optimization on a core, priced on the full model (Caprara, Fischetti and Toth,
// Oper. Res. 47, 1999, "pricing").
//
// With multipliers u >= 0 on the coverage rows (solvers/lagrangian.hpp), one round
//   1. selects the core C(u) of solvers/column_core.hpp from the full model's reduced costs
//      r_j(u) (plus the `keep` columns),
//   2. runs optimize_lagrangian on the model restricted to C(u), from u, and
//   3. prices the result u' on the full model: L(u') and every r_j(u'), one pass over the
//      nonzeros; u' becomes the start of the next round.
// The core's value L_C(u') is an upper estimate of L(u') (the columns outside C(u) that have
// r_j(u') < 0 are missing from it), so only full evaluations are reported: the best L(u') over
// the rounds, with its multipliers and full reduced costs. The bound is therefore as valid as
// optimize_lagrangian's (lagrangian_value in long double, valid_lower_bound's margin and
// rounding).
//
// Why: a subgradient step costs O(nonzeros of the model it runs on). On rail507 (63009 columns,
// 409349 nonzeros) a core holds 2000-2700 columns, about 4 % of them, so the steps are that much
// cheaper, and the full pass of step 3 is the cost of one full step.
//
// Cost: rounds x (core selection O(nonzeros + columns log columns) + the core's steps + one
// full pricing pass). Deterministic (no random draws); `should_stop` is asked before every core
// step and before every round, so a caller's clock reaches every loop.
#pragma once

#include <cstdint>
#include <functional>
#include <span>

#include "instances/instance.hpp"
#include "solvers/column_core.hpp"
#include "solvers/lagrangian.hpp"

namespace osvp {

struct CorePricingOptions {
  CoreOptions core;
  // Per round, on the core: max_iterations, initial_step, upper_bound, stall_iterations, ... as
  // optimize_lagrangian takes them; `start` is the start of the first round (null: the start of
  // optimize_lagrangian).
  LagrangianOptions lagrangian;
  std::int32_t rounds = 4;
};

// The multipliers of the best full evaluation of the header comment, with the full model's
// reduced costs at them; `iterations` counts the core steps of all rounds.
LagrangianResult optimize_lagrangian_on_cores(const Instance& instance,
                                              std::span<const ColumnIndex> keep,
                                              const CorePricingOptions& options,
                                              const std::function<bool()>& should_stop = {});

// r_j = cost_j - sum of u over rows(j), for every column of `instance` (one pass, O(nonzeros)).
ColumnVector<double> reduced_costs(const Instance& instance, std::span<const double> multipliers);

}  // namespace osvp
