// Core pricing (solvers/core_pricing.hpp): with the whole model as the core it is exactly one run
// of the subgradient; with a partial core its bound stays below the brute-force optimum and the
// LP optimum of the dual simplex (an independent implementation) while close to the latter, its
// value and reduced costs are the full model's at its multipliers, and a caller's stop ends it.
#include <gtest/gtest.h>

#include <algorithm>

#include "solvers/core_pricing.hpp"
#include "solvers/lp/covering_lp.hpp"
#include "solvers/lp/dual_simplex.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

double lp_optimum(const Instance& in) {
  DualSimplex lp(covering_lp_relaxation(in));
  EXPECT_EQ(lp.solve(), LpStatus::kOptimal) << in.name;
  return lp.primal_objective();
}

// Every reported quantity is the full model's at the reported multipliers.
void expect_priced_on_the_full_model(const Instance& in, const LagrangianResult& r) {
  EXPECT_DOUBLE_EQ(r.value, lagrangian_value(in, r.multipliers.raw())) << in.name;
  EXPECT_EQ(r.lower_bound, valid_lower_bound(in, r.value)) << in.name;
  const ColumnVector<double> expected = reduced_costs(in, r.multipliers.raw());
  ASSERT_EQ(r.reduced_costs.size(), expected.size());
  for (ColumnIndex j : index_range<ColumnIndex>(in.num_columns()))
    EXPECT_EQ(r.reduced_costs[j], expected[j]) << in.name << " column " << j.value();
}

TEST(CorePricing, WholeModelAsCoreIsOneRunOfTheSubgradient) {
  const Instance in = testing::random_instance(
      5, {.rows = 20, .columns = 30, .density = 0.2, .max_demand = 2, .conflicts = 0});
  CorePricingOptions options;
  options.core.per_row = in.num_columns();  // every column of every row: the core is the model
  options.rounds = 1;
  options.lagrangian.max_iterations = 200;
  options.lagrangian.upper_bound = 1e3;
  const LagrangianResult on_cores = optimize_lagrangian_on_cores(in, {}, options);
  const LagrangianResult direct = optimize_lagrangian(in, options.lagrangian);
  EXPECT_EQ(on_cores.iterations, direct.iterations);
  EXPECT_EQ(on_cores.value, direct.value);
  EXPECT_EQ(on_cores.multipliers.raw(), direct.multipliers.raw());
  expect_priced_on_the_full_model(in, on_cores);
}

TEST(CorePricing, BoundOfPartialCoresIsValidAndNearTheLpOptimum) {
  int close = 0, total = 0, partial = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Instance in = testing::random_instance(
        seed, {.rows = 10, .columns = 16, .density = 0.3, .max_demand = 1, .conflicts = 0});
    const auto opt = testing::brute_force_optimum(in);
    if (!opt) continue;
    CorePricingOptions options;
    options.core = {.per_row = 2, .threshold = 0.0, .max_columns = 3};
    options.rounds = 6;
    options.lagrangian.upper_bound = *opt;
    const LagrangianResult r = optimize_lagrangian_on_cores(in, {}, options);
    ++total;
    expect_priced_on_the_full_model(in, r);
    const double lp = lp_optimum(in);
    EXPECT_LE(r.value, lp + 1e-7) << in.name;
    EXPECT_LE(r.lower_bound, *opt) << in.name;
    if (r.value >= lp - 0.05 * std::max(1.0, lp)) ++close;
    partial += select_core_columns(in, r.reduced_costs, {}, options.core).size() <
               static_cast<std::size_t>(in.num_columns());
  }
  EXPECT_GE(total, 15);
  EXPECT_GE(partial, total / 2);
  EXPECT_GE(close, total * 8 / 10) << close << " of " << total;
}

// A model with many columns per row, as the rail instances: the cores are a small part of it.
TEST(CorePricing, ReachesTheLpBoundOnAModelWithManyColumnsPerRow) {
  const Instance in = testing::random_instance(
      11, {.rows = 30, .columns = 900, .density = 0.05, .max_demand = 1, .conflicts = 0});
  CorePricingOptions options;
  options.rounds = 10;
  options.lagrangian.max_iterations = 300;
  const LagrangianResult r = optimize_lagrangian_on_cores(in, {}, options);
  expect_priced_on_the_full_model(in, r);
  const double lp = lp_optimum(in);
  EXPECT_LE(r.value, lp + 1e-7);
  EXPECT_GE(r.value, 0.98 * lp) << "LP " << lp;
  EXPECT_LT(select_core_columns(in, r.reduced_costs, {}, options.core).size(), 300u);
}

TEST(CorePricing, StopsWhenAskedWithAValidBound) {
  const Instance in = testing::random_instance(
      7, {.rows = 30, .columns = 300, .density = 0.05, .max_demand = 1, .conflicts = 0});
  CorePricingOptions options;
  options.rounds = 50;
  options.lagrangian.max_iterations = 1000;
  options.lagrangian.stall_iterations = 1000;
  int asked = 0;
  const LagrangianResult r =
      optimize_lagrangian_on_cores(in, {}, options, [&asked] { return ++asked > 5; });
  // Asked before the first round (1) and before each of its steps (2-5 answered no, 6 stops
  // the steps), then before the second round (7, stops the rounds).
  EXPECT_EQ(asked, 7);
  EXPECT_EQ(r.iterations, 4);
  expect_priced_on_the_full_model(in, r);
  EXPECT_LE(r.value, lp_optimum(in) + 1e-7);
}

}  // namespace
}  // namespace osvp
