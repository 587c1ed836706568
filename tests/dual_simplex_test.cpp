// The dual simplex's lazy rows: rows added after a solve give the optimum of the LP built with
// them from the start.
#include <gtest/gtest.h>

#include <stdexcept>

#include "solvers/lp/covering_lp.hpp"
#include "solvers/lp/dual_simplex.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

// The rows [from, to) of `lp` as a SparseLp of their own.
SparseLp row_range(const SparseLp& lp, std::int32_t from, std::int32_t to) {
  SparseLp out;
  out.num_columns = lp.num_columns;
  for (std::int32_t i = from; i < to; ++i) {
    const auto a = static_cast<std::size_t>(lp.row_start[static_cast<std::size_t>(i)]);
    const auto b = static_cast<std::size_t>(lp.row_start[static_cast<std::size_t>(i) + 1]);
    out.add_row({lp.row_columns.data() + a, b - a}, {lp.row_values.data() + a, b - a},
                lp.row_lower[static_cast<std::size_t>(i)],
                lp.row_upper[static_cast<std::size_t>(i)]);
  }
  return out;
}

TEST(DualSimplex, AddedRowsGiveTheOptimumOfTheWholeLp) {
  int changed = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Instance in = testing::random_instance(
        seed, {.rows = 60, .columns = 20, .density = 0.2, .max_demand = 2, .conflicts = 5});
    const SparseLp whole = covering_lp_relaxation(in);
    DualSimplex reference(whole);
    const LpStatus expected = reference.solve();
    // First a third of the rows, then the rest in two batches, each after a solve.
    const std::int32_t m = whole.num_rows();
    SparseLp first = row_range(whole, 0, m / 3);
    first.cost = whole.cost;
    first.column_lower = whole.column_lower;
    first.column_upper = whole.column_upper;
    DualSimplex lazy(first);
    const LpStatus partial = lazy.solve();
    const double partial_objective = lazy.primal_objective();
    lazy.add_rows(row_range(whole, m / 3, 2 * m / 3));
    lazy.solve();
    lazy.add_rows(row_range(whole, 2 * m / 3, m));
    EXPECT_EQ(lazy.num_rows(), m);
    const LpStatus status = lazy.solve();
    ASSERT_EQ(status, expected) << "seed " << seed;
    if (status != LpStatus::kOptimal) continue;
    EXPECT_NEAR(lazy.primal_objective(), reference.primal_objective(), 1e-7) << "seed " << seed;
    EXPECT_LE(lazy.safe_lower_bound(), reference.primal_objective() + 1e-7);
    EXPECT_GE(lazy.safe_lower_bound(), reference.primal_objective() - 1e-6);
    if (partial == LpStatus::kOptimal && partial_objective < lazy.primal_objective() - 1e-6)
      ++changed;
  }
  EXPECT_GT(changed, 10) << "the added rows should raise the optimum on most instances";
}

TEST(DualSimplex, SnapshotFromBeforeAddedRowsIsRefused) {
  const Instance in = testing::random_instance(
      3, {.rows = 20, .columns = 10, .density = 0.3, .max_demand = 1, .conflicts = 0});
  const SparseLp whole = covering_lp_relaxation(in);
  SparseLp first = row_range(whole, 0, 10);
  first.cost = whole.cost;
  first.column_lower = whole.column_lower;
  first.column_upper = whole.column_upper;
  DualSimplex lp(first);
  lp.solve();
  DualSimplex::Snapshot before;
  lp.save(before);
  lp.add_rows(row_range(whole, 10, whole.num_rows()));
  EXPECT_THROW(lp.restore(before), std::logic_error);
}

}  // namespace
}  // namespace osvp
