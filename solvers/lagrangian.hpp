// Lagrangian relaxation of the coverage rows, optimized by subgradient steps (Held-Karp; the step
// rule of Caprara, Fischetti and Toth, Oper. Res. 47, 1999).
//
// For the model of instances/instance.hpp and multipliers u_i >= 0 on the coverage rows,
//   L(u) = sum_i demand_i u_i + sum_{j fixed} r_j + sum_{j not fixed} min(0, r_j),
//   r_j  = cost_j - sum_{i in rows(j)} u_i   (the reduced cost of column j),
// is the optimum of the model with the rows moved into the objective and the conflicts dropped,
// so L(u) <= the optimum of the model for every u >= 0 (dropping constraints only lowers the
// optimum). max_u L(u) equals the LP bound of the model without conflicts. The subgradient of L
// at u is s_i = demand_i - |{j in columns_of(i) : x_j(u) = 1}|, with x_j(u) = 1 for the fixed
// columns and the columns of negative reduced cost; the step is
//   u_i <- max(0, u_i + lambda (upper - L(u)) s_i / |s|^2)
// with lambda halved when L varied by more than 1 % over the last `step_window` iterations and
// raised by half when by less than 0.1 % (CFT), and s_i = 0 where u_i = 0 and s_i < 0 (the
// projection would undo it anyway; zeroing it keeps |s| honest).
//
// Validity: every reported bound is an evaluation of L at the multipliers it comes with, summed
// in long double, minus a relative margin of 1e-9 for round-off; with integral costs it is
// rounded up to the next integer (minus the margin), as any integral optimum is.
//
// Cost: one iteration is O(nonzeros + rows + columns); the iteration count is a parameter, so
// the result does not depend on the clock (deterministic, no random draws) unless should_stop
// ends it early.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>

#include "instances/instance.hpp"

namespace osvp {

struct LagrangianOptions {
  std::int32_t max_iterations = 1000;
  // Cost of a known feasible solution (the target of the step size); +inf: none known, the step
  // aims 10 % above the current bound instead.
  double upper_bound = std::numeric_limits<double>::infinity();
  double initial_step = 1.0;  // lambda at the start
  std::int32_t step_window = 20;
  double min_step = 1e-4;  // stop when lambda falls below this
  // Stop when the best value has not risen by a relative 1e-6 for this many steps (a bound that
  // the first steps already reach, as the LP bound 576 of scpcyc09, costs no more).
  std::int32_t stall_iterations = 100;
  // Multipliers to start from (one per row, >= 0); null: the start of optimize_lagrangian.
  const RowVector<double>* start = nullptr;
};

struct LagrangianResult {
  RowVector<double> multipliers;                            // u_i >= 0 of the best bound found
  ColumnVector<double> reduced_costs;                       // r_j at those multipliers
  double value = -std::numeric_limits<double>::infinity();  // L(u) at them (unrounded)
  double lower_bound = 0.0;  // valid lower bound on the optimum (see the header comment)
  std::int32_t iterations = 0;
};

// L(u) of the header comment, summed in long double (no margin, no rounding).
double lagrangian_value(const Instance& instance, std::span<const double> multipliers);

// A valid lower bound on the optimum from a value of L: the margin and, for integral costs, the
// rounding of the header comment.
double valid_lower_bound(const Instance& instance, double lagrangian);

// The default start: u_i = min over the columns j of row i of cost_j / |rows(j)| (0 for a row of
// demand 0 or without columns).
RowVector<double> initial_multipliers(const Instance& instance);

// Subgradient optimization from options.start, or else from initial_multipliers(instance).
// `should_stop` is asked before every step; true ends the optimization with the best bound so far
// (still valid): this is how a caller's time limit and Ctrl-C reach the steps, which do not look at
// a clock themselves. Empty: never.
LagrangianResult optimize_lagrangian(const Instance& instance, const LagrangianOptions& options,
                                     const std::function<bool()>& should_stop = {});

}  // namespace osvp
