// Lagrangian pricing and the column core: hand-checked values, the bound never above a
// brute-force optimum and never above the LP optimum of the dual simplex (an independent
// implementation) while close to it, and a core model whose selections are feasible originals.
#include <gtest/gtest.h>

#include "analysis/verification/checker.hpp"
#include "solvers/column_core.hpp"
#include "solvers/lagrangian.hpp"
#include "solvers/lp/covering_lp.hpp"
#include "solvers/lp/dual_simplex.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

// Rows {0,1}, {1,2}, {0,2}: the LP optimum is 3/2 (every x_j = 1/2), the integral optimum 2.
Instance triangle() {
  return make_unicost_instance("triangle",
                               CoverageMatrix::from_rows(3, {{ColumnIndex(0), ColumnIndex(1)},
                                                             {ColumnIndex(1), ColumnIndex(2)},
                                                             {ColumnIndex(0), ColumnIndex(2)}}));
}

TEST(Lagrangian, HandCheckedValuesOnTheTriangle) {
  const Instance in = triangle();
  // u = 1/2: 3/2 from the rows, every reduced cost 1 - 1 = 0.
  EXPECT_DOUBLE_EQ(lagrangian_value(in, std::vector<double>{0.5, 0.5, 0.5}), 1.5);
  // u = (1, 1, 0): 2 from the rows; column 1 (rows 0, 1) has reduced cost -1, the others 0.
  EXPECT_DOUBLE_EQ(lagrangian_value(in, std::vector<double>{1, 1, 0}), 1.0);
  // A fixed column counts with its reduced cost whatever its sign: u = 0 gives cost 1.
  Instance fixed = in;
  fixed.fixed_columns = {ColumnIndex(2)};
  EXPECT_DOUBLE_EQ(lagrangian_value(fixed, std::vector<double>{0, 0, 0}), 1.0);
  // Integral costs: the bound rounds up, 3/2 -> 2, but an integer stays itself.
  EXPECT_EQ(valid_lower_bound(in, 1.5), 2.0);
  EXPECT_EQ(valid_lower_bound(in, 2.0), 2.0);
  const LagrangianResult r = optimize_lagrangian(in, {.upper_bound = 2});
  EXPECT_LE(r.value, 1.5 + 1e-12);
  EXPECT_GE(r.value, 1.49);
  EXPECT_EQ(r.lower_bound, 2.0);
  EXPECT_DOUBLE_EQ(r.value, lagrangian_value(in, r.multipliers.raw()));
}

double lp_optimum(const Instance& in) {
  DualSimplex lp(covering_lp_relaxation(in));
  EXPECT_EQ(lp.solve(), LpStatus::kOptimal) << in.name;
  return lp.primal_objective();
}

TEST(Lagrangian, BoundIsValidAndNearTheLpOptimum) {
  int close = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Instance in = testing::random_instance(
        seed, {.rows = 16, .columns = 14, .density = 0.3, .max_demand = 2, .conflicts = 0});
    const auto opt = testing::brute_force_optimum(in);
    if (!opt) continue;
    const double lp = lp_optimum(in);
    const LagrangianResult r = optimize_lagrangian(in, {.upper_bound = *opt});
    ++total;
    EXPECT_LE(r.value, lp + 1e-7) << in.name;
    EXPECT_LE(r.lower_bound, *opt) << in.name;
    if (r.value >= lp - 0.02 * std::max(1.0, lp)) ++close;
  }
  EXPECT_GT(total, 20);
  EXPECT_GE(close, total * 9 / 10) << close << " of " << total;
}

TEST(Lagrangian, BoundIgnoresConflictsAndStaysValidWithThem) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Instance in = testing::random_instance(
        seed, {.rows = 14, .columns = 12, .density = 0.35, .max_demand = 2, .conflicts = 8});
    const auto opt = testing::brute_force_optimum(in);
    if (!opt) continue;
    const LagrangianResult r = optimize_lagrangian(in, {});
    EXPECT_LE(r.lower_bound, *opt) << in.name;
  }
}

// A caller's stop (time limit, Ctrl-C) ends the steps at once, with the bound of the steps taken.
TEST(Lagrangian, StopsWhenAskedWithTheBoundOfTheStepsTaken) {
  const Instance in = testing::random_instance(
      7, {.rows = 40, .columns = 30, .density = 0.2, .max_demand = 1, .conflicts = 0});
  LagrangianOptions options;
  options.max_iterations = 1000;
  options.stall_iterations = 1000;
  int asked = 0;
  const LagrangianResult r = optimize_lagrangian(in, options, [&asked] { return ++asked > 3; });
  EXPECT_EQ(r.iterations, 3);
  EXPECT_EQ(asked, 4);
  EXPECT_DOUBLE_EQ(r.value, lagrangian_value(in, r.multipliers.raw()));
  const LagrangianResult full = optimize_lagrangian(in, options);
  EXPECT_GT(full.iterations, 3);
  EXPECT_LE(r.value, full.value + 1e-12);
}

TEST(ColumnCore, KeepsEnoughColumnsPerRowAndMapsSelectionsBack) {
  const Instance in = testing::random_instance(
      3, {.rows = 20, .columns = 400, .density = 0.08, .max_demand = 3, .conflicts = 30});
  const LagrangianResult prices = optimize_lagrangian(in, {});
  const std::vector<ColumnIndex> keep = {ColumnIndex(7), ColumnIndex(399)};
  const std::vector<ColumnIndex> columns =
      select_core_columns(in, prices.reduced_costs, keep, {.per_row = 4, .max_columns = 30});
  ASSERT_TRUE(std::is_sorted(columns.begin(), columns.end()));
  EXPECT_LT(columns.size(), 200u);
  for (ColumnIndex j : keep) EXPECT_TRUE(std::binary_search(columns.begin(), columns.end(), j));
  for (ColumnIndex j : in.fixed_columns)
    EXPECT_TRUE(std::binary_search(columns.begin(), columns.end(), j));
  const ColumnCore core = restrict_to_columns(in, columns);
  ASSERT_NO_THROW(validate_instance(core.model));
  for (RowIndex i : index_range<RowIndex>(in.num_rows())) {
    const std::int32_t expected = std::min(in.matrix.row_size(i), std::max(4, in.demand[i]));
    EXPECT_GE(core.model.matrix.row_size(i), expected) << i.value();
    // The core row is the original row restricted to the core, renumbered.
    for (ColumnIndex k : core.model.matrix.columns_of(i))
      EXPECT_TRUE(in.matrix.contains(i, core.to_original(k)));
    // Among the original row's columns, the core holds the `expected` smallest reduced costs.
    std::vector<double> all, kept;
    for (ColumnIndex j : in.matrix.columns_of(i)) all.push_back(prices.reduced_costs[j]);
    std::sort(all.begin(), all.end());
    for (ColumnIndex k : core.model.matrix.columns_of(i))
      kept.push_back(prices.reduced_costs[core.to_original(k)]);
    std::sort(kept.begin(), kept.end());
    for (std::int32_t t = 0; t < expected; ++t)
      EXPECT_EQ(kept[static_cast<std::size_t>(t)], all[static_cast<std::size_t>(t)]);
  }
  for (const ConflictPair& p : core.model.conflicts)
    EXPECT_TRUE(
        std::binary_search(in.conflicts.begin(), in.conflicts.end(),
                           ConflictPair{core.to_original(p.first), core.to_original(p.second)}));
  for (ColumnIndex k : core.model.fixed_columns) EXPECT_TRUE(in.is_fixed(core.to_original(k)));
  EXPECT_EQ(core.model.fixed_columns.size(), in.fixed_columns.size());
}

}  // namespace
}  // namespace osvp
