// Row independence bounds: hand-checked odd holes, brute force on random graphs, and the exact
// back end's proof of infeasibility where the LP with clique rows is still feasible.
#include <gtest/gtest.h>

#include "analysis/verification/checked_solve.hpp"
#include "instances/base/random.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/independence_bound.hpp"

namespace osvp {
namespace {

// Columns 0-4 and 5-9 each form a 5-cycle of conflicts; one row holds all ten with `demand`.
Instance two_pentagons(std::int32_t demand) {
  std::vector<std::vector<ColumnIndex>> rows(1);
  for (std::int32_t j = 0; j < 10; ++j) rows[0].emplace_back(j);
  Instance m = make_unicost_instance("pentagons", CoverageMatrix::from_rows(10, rows));
  m.demand[RowIndex(0)] = demand;
  for (std::int32_t base : {0, 5})
    for (std::int32_t k = 0; k < 5; ++k)
      m.conflicts.push_back({ColumnIndex(base + k), ColumnIndex(base + (k + 1) % 5)});
  normalize_and_validate(m);
  return m;
}

TEST(IndependenceBound, TwoPentagonsHoldFourNotFive) {
  // Each pentagon holds 2 independent columns, so the row holds 4; the LP with the conflict
  // pairs (the only cliques) allows x = 1/2 everywhere, 5 in the row.
  EXPECT_FALSE(check_row_independence(two_pentagons(4)).infeasible_row);
  const IndependenceCheck five = check_row_independence(two_pentagons(5));
  ASSERT_TRUE(five.infeasible_row);
  EXPECT_EQ(five.infeasible_row->value(), 0);

  BranchAndBoundBackend exact;
  const Solution four = solve_checked(exact, two_pentagons(4), {});
  EXPECT_EQ(four.status, SolveStatus::kOptimal);
  EXPECT_EQ(four.objective, 4);
  const Solution none = solve_checked(exact, two_pentagons(5), {});
  EXPECT_EQ(none.status, SolveStatus::kInfeasible);
  EXPECT_EQ(none.statistic("nodes"), 0) << "proved before any LP";
  EXPECT_NE(none.message.find("row 0"), std::string::npos) << none.message;
}

TEST(IndependenceBound, FixedColumnsCountAndExcludeTheirNeighbours) {
  Instance m = two_pentagons(4);
  m.fixed_columns.push_back(ColumnIndex(0));  // counts 1; its neighbours 1 and 4 are out
  normalize_and_validate(m);
  EXPECT_FALSE(check_row_independence(m).infeasible_row);  // 0, 2 or 3, and 2 of 5-9
  m.demand[RowIndex(0)] = 5;
  EXPECT_TRUE(check_row_independence(m).infeasible_row);
}

// Largest independent set by enumeration of all subsets.
std::int32_t brute_force(std::int32_t n, const std::vector<std::pair<int, int>>& edges) {
  std::int32_t best = 0;
  for (std::uint32_t s = 0; s < (1U << n); ++s) {
    bool ok = true;
    for (const auto& [a, b] : edges) ok = ok && !(((s >> a) & 1U) && ((s >> b) & 1U));
    if (ok) best = std::max(best, static_cast<std::int32_t>(std::popcount(s)));
  }
  return best;
}

TEST(IndependenceBound, AgreesWithEnumerationOnRandomGraphs) {
  Random rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const std::int32_t n = 6 + trial % 9;
    const double density = 0.15 + 0.05 * (trial % 8);
    std::vector<std::pair<int, int>> edges;
    std::vector<std::vector<ColumnIndex>> rows(1);
    for (std::int32_t j = 0; j < n; ++j) rows[0].emplace_back(j);
    Instance m = make_unicost_instance("random", CoverageMatrix::from_rows(n, rows));
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (rng.uniform() < density) {
          edges.emplace_back(a, b);
          m.conflicts.push_back({ColumnIndex(a), ColumnIndex(b)});
        }
    normalize_and_validate(m);
    const std::int32_t alpha = brute_force(n, edges);
    const ConflictIndependence graph(m);
    for (std::int32_t target = 1; target <= n; ++target) {
      const std::optional<bool> holds = graph.holds_independent_set(rows[0], target, 1000000);
      ASSERT_TRUE(holds.has_value());
      EXPECT_EQ(*holds, target <= alpha) << "trial " << trial << " target " << target;
    }
  }
}

}  // namespace
}  // namespace osvp
