// Presolve: each reduction on a hand-made case, explained infeasibility, agreement of the
// dominated-row search with a naive one on both of its code paths, and invariance of the optimum
// against brute force and CBC on seeded random multi-cover instances with conflicts.
#include <gtest/gtest.h>

#include <regex>

#include "analysis/verification/checked_solve.hpp"
#include "analysis/verification/checker.hpp"
#include "formulations/presolve.hpp"
#include "instances/base/random.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/greedy.hpp"
#include "solvers/lp/lp_ipopt.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::cols;

Instance make(std::int32_t n, const std::vector<std::vector<ColumnIndex>>& rows,
              std::vector<std::int32_t> demand) {
  Instance in = make_unicost_instance("hand", CoverageMatrix::from_rows(n, rows));
  in.demand = RowVector<std::int32_t>(std::move(demand));
  return in;
}

TEST(Presolve, DuplicateRowsKeepTheLargestDemand) {
  Instance in =
      make(4, {cols({0, 1, 2}), cols({0, 1, 2}), cols({1, 2, 3}), cols({0, 1, 2})}, {1, 2, 1, 1});
  normalize_and_validate(in);
  const PresolveResult p = presolve(in);
  ASSERT_FALSE(p.infeasible);
  EXPECT_EQ(p.reductions.duplicate_rows, 2);
  EXPECT_EQ(p.reduced.num_rows(), 2);
  EXPECT_EQ(p.row_origin, (std::vector<RowIndex>{RowIndex(1), RowIndex(2)}));  // row 1 has demand 2
  EXPECT_EQ(p.reduced.demand, (RowVector<std::int32_t>{2, 1}));
}

TEST(Presolve, DominatedRowsNeedASubsetAndNoSmallerDemand) {
  // Row 1 = {0,1} is inside row 0 = {0,1,2} with the same demand: row 0 is implied.
  // Row 3 = {2,3} d=1 is inside row 2 = {1,2,3} d=2: row 2 is NOT implied (its demand is larger).
  Instance in =
      make(5, {cols({0, 1, 2}), cols({0, 1}), cols({1, 2, 3}), cols({2, 3}), cols({3, 4})},
           {1, 1, 2, 1, 1});
  normalize_and_validate(in);
  const PresolveResult p = presolve(in);
  ASSERT_FALSE(p.infeasible);
  EXPECT_EQ(p.reductions.dominated_rows, 1);
  EXPECT_EQ(p.row_origin,
            (std::vector<RowIndex>{RowIndex(1), RowIndex(2), RowIndex(3), RowIndex(4)}));
}

TEST(Presolve, ForcingPropagatesThroughConflictsAndTightRows) {
  // Column 0 is fixed; it conflicts with 1. Row 0 = {1,2} d=1 then forces 2 in; 2 conflicts with
  // 3, so row 1 = {3,4} d=1 forces 4 in. Row 2 = {0,5} d=1 is satisfied by 0. Column 5 covers
  // nothing left: empty. Row 3 = {5,6,7} d=2 remains.
  Instance in = make(8, {cols({1, 2}), cols({3, 4}), cols({0, 5}), cols({5, 6, 7})}, {1, 1, 1, 2});
  in.fixed_columns = cols({0});
  in.conflicts = {{ColumnIndex(0), ColumnIndex(1)},
                  {ColumnIndex(2), ColumnIndex(3)},
                  {ColumnIndex(6), ColumnIndex(7)}};
  in.cost = ColumnVector<double>{5, 1, 2, 1, 3, 1, 1, 1};
  normalize_and_validate(in);
  const PresolveResult p = presolve(in);
  ASSERT_FALSE(p.infeasible) << p.reason;
  EXPECT_EQ(p.forced_in, cols({0, 2, 4}));
  EXPECT_EQ(p.forced_out, cols({1, 3}));
  EXPECT_EQ(p.objective_offset, 10.0);
  EXPECT_EQ(p.reductions.fixed_columns, 1);
  EXPECT_EQ(p.reductions.forced_in, 2);
  EXPECT_EQ(p.reductions.forced_out, 2);
  EXPECT_EQ(p.reductions.satisfied_rows, 3);
  EXPECT_EQ(p.reductions.empty_columns, 0);
  EXPECT_EQ(p.column_origin, cols({5, 6, 7}));
  EXPECT_EQ(p.reduced.num_rows(), 1);
  EXPECT_EQ(p.reduced.conflicts, (std::vector<ConflictPair>{{ColumnIndex(1), ColumnIndex(2)}}));
  EXPECT_EQ(p.reductions.removed_conflicts, 2);
  EXPECT_TRUE(p.reduced.fixed_columns.empty());
  // Postsolve: reduced {0 (= 5), 1 (= 6)} -> model {0, 2, 4, 5, 6}, feasible.
  const auto model_selection = p.postsolve_columns(cols({0, 1}));
  EXPECT_EQ(model_selection, cols({0, 2, 4, 5, 6}));
  EXPECT_TRUE(check_selection(in, model_selection).ok);
  EXPECT_EQ(testing::brute_force_optimum(in), 12.0);
  EXPECT_EQ(testing::brute_force_optimum(p.reduced), 2.0);
}

TEST(Presolve, EmptyColumnsLeave) {
  Instance in = make(3, {cols({0, 1})}, {1});
  normalize_and_validate(in);
  const PresolveResult p = presolve(in);
  EXPECT_EQ(p.reductions.empty_columns, 1);
  EXPECT_EQ(p.column_origin, cols({0, 1}));
}

std::string infeasibility(const Instance& in) {
  const PresolveResult p = presolve(in);
  return p.infeasible ? p.reason : "";
}

TEST(Presolve, InfeasibilityIsExplained) {
  Instance fixed_conflict = make(3, {cols({0, 1, 2})}, {1});
  fixed_conflict.fixed_columns = cols({0, 2});
  fixed_conflict.conflicts = {{ColumnIndex(0), ColumnIndex(2)}};
  normalize_and_validate(fixed_conflict);
  EXPECT_EQ(
      infeasibility(fixed_conflict),
      "presolve proved the model infeasible: column 2 (fixed) conflicts with column 0 (fixed)");
  Instance row = make(3, {cols({0, 1, 2})}, {3});
  row.fixed_columns = cols({0});
  row.conflicts = {{ColumnIndex(0), ColumnIndex(1)}};
  normalize_and_validate(row);
  EXPECT_EQ(infeasibility(row),
            "presolve proved the model infeasible: row 0 demands 3 of its 3 columns, but 1 are "
            "excluded by conflicts with forced columns, so at most 2 can be selected");
  // A row forcing two columns that conflict with each other.
  Instance forced = make(2, {cols({0, 1})}, {2});
  forced.conflicts = {{ColumnIndex(0), ColumnIndex(1)}};
  normalize_and_validate(forced);
  EXPECT_NE(infeasibility(forced).find("row 0 demands 2"), std::string::npos)
      << infeasibility(forced);
}

// Naive dominated/duplicate count over the rows left after forcing (no fixed columns here, so
// these are the model's rows): row a is removed if some b has cols(b) a subset of cols(a),
// demand(b) >= demand(a), and (b strictly smaller, or equal with larger demand, or equal with
// equal demand and lower index).
std::int32_t naive_removed_rows(const Instance& in) {
  std::int32_t removed = 0;
  for (RowIndex a : index_range<RowIndex>(in.num_rows())) {
    const auto ca = in.matrix.columns_of(a);
    for (RowIndex b : index_range<RowIndex>(in.num_rows())) {
      if (a == b) continue;
      const auto cb = in.matrix.columns_of(b);
      if (!std::includes(ca.begin(), ca.end(), cb.begin(), cb.end()) || in.demand[b] < in.demand[a])
        continue;
      const bool strict = cb.size() < ca.size() || in.demand[b] > in.demand[a] || b < a;
      if (strict) {
        ++removed;
        break;
      }
    }
  }
  return removed;
}

// Rows that are subsets or supersets of each other, over `n` columns.
Instance nested_rows_instance(std::uint64_t seed, std::int32_t n, std::int32_t m) {
  Random rng(seed);
  std::vector<std::vector<ColumnIndex>> rows;
  for (std::int32_t i = 0; i < m; ++i) {
    std::vector<ColumnIndex> row;
    if (i > 0 && rng.below(2) == 0) {  // a superset or subset of an earlier row
      row = rows[rng.below(static_cast<std::uint64_t>(i))];
      if (rng.below(2) == 0 && row.size() > 2) {
        row.erase(row.begin() + static_cast<std::ptrdiff_t>(rng.below(row.size())));
      } else {
        row.emplace_back(static_cast<std::int32_t>(rng.below(static_cast<std::uint64_t>(n))));
      }
    } else {
      for (int k = 0; k < 6; ++k)
        row.emplace_back(static_cast<std::int32_t>(rng.below(static_cast<std::uint64_t>(n))));
    }
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    if (row.size() < 2)
      row.insert(row.begin() + (row[0].value() + 1 == n ? 0 : 1),
                 ColumnIndex((row[0].value() + 1) % n));
    rows.push_back(row);
  }
  Instance in = make_unicost_instance("nested", CoverageMatrix::from_rows(n, rows));
  // Demands below the row length, so that no row forces its columns and the rows the naive
  // search sees are the rows presolve compares.
  for (RowIndex i : index_range<RowIndex>(m))
    in.demand[i] = 1 + static_cast<std::int32_t>(
                           rng.below(std::min<std::uint64_t>(3, in.matrix.row_size(i) - 1)));
  normalize_and_validate(in);
  return in;
}

TEST(Presolve, DominatedRowSearchMatchesNaiveOnBitsetAndSignaturePaths) {
  for (std::int32_t n : {100, 3000}) {  // <= 1024 columns: bitsets; more: signatures + merge
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Instance in = nested_rows_instance(seed, n, 120);
      const PresolveResult p = presolve(in);
      ASSERT_FALSE(p.infeasible);
      const std::int32_t removed = p.reductions.duplicate_rows + p.reductions.dominated_rows;
      EXPECT_EQ(removed, naive_removed_rows(in)) << "n " << n << " seed " << seed;
      EXPECT_GT(removed, 10) << "the generator should nest rows";
    }
  }
}

// Objective printed by `cbc FILE solve quit`, nullopt when cbc reports infeasibility.
std::optional<double> cbc_optimum(const Instance& in) {
  testing::TempDir dir;
  write_instance(in, dir.file("m.lp"));
  const auto r = testing::run_command("cbc '" + dir.file("m.lp") + "' solve quit");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::smatch m;
  if (std::regex_search(r.out, m, std::regex("Objective value:\\s+([-0-9.eE+]+)")))
    return std::stod(m[1]);
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;
  return std::nullopt;
}

testing::RandomInstanceSpec random_spec(std::uint64_t seed) {
  return {.rows = 10 + static_cast<std::int32_t>(seed % 8),
          .columns = 12,
          .density = 0.3 + 0.05 * static_cast<double>(seed % 4),
          .max_demand = 3,
          .conflicts = static_cast<std::int32_t>(seed % 7),
          .fixed = static_cast<std::int32_t>(seed % 3)};
}

TEST(Presolve, NeverChangesTheOptimumBruteForce) {
  int infeasible = 0, reduced_something = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Instance in = testing::random_instance(seed, random_spec(seed));
    const auto opt = testing::brute_force_optimum(in);
    const PresolveResult p = presolve(in);
    reduced_something +=
        p.reductions.removed_rows() + p.reductions.forced_in + p.reductions.forced_out > 0;
    if (p.infeasible) {
      ++infeasible;
      EXPECT_FALSE(opt.has_value()) << "seed " << seed << ": presolve claims " << p.reason;
      continue;
    }
    const auto reduced_opt = testing::brute_force_optimum(p.reduced);
    ASSERT_EQ(reduced_opt.has_value(), opt.has_value()) << "seed " << seed;
    if (opt) {
      EXPECT_NEAR(*reduced_opt + p.objective_offset, *opt, 1e-9) << "seed " << seed;
    }
  }
  EXPECT_GT(infeasible, 10);
  EXPECT_GT(reduced_something, 100);
}

TEST(Presolve, NeverChangesTheOptimumCbc) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Instance in = testing::random_instance(seed, random_spec(seed));
    const PresolveResult p = presolve(in);
    const auto opt = cbc_optimum(in);
    if (p.infeasible) {
      EXPECT_FALSE(opt.has_value()) << "seed " << seed;
      continue;
    }
    const auto reduced =
        p.reduced.num_rows() > 0 ? cbc_optimum(p.reduced) : std::optional<double>(0.0);
    ASSERT_EQ(reduced.has_value(), opt.has_value()) << "seed " << seed;
    if (opt) {
      EXPECT_NEAR(*reduced + p.objective_offset, *opt, 1e-6) << "seed " << seed;
    }
  }
}

TEST(Presolve, PostsolvedSolutionsAreCheckedOnTheOriginalModel) {
  // solve_with_presolve_checked checks on both models (it throws CheckFailure otherwise); the
  // postsolved objective is never below the brute-force optimum, and an optimal claim matches it.
  LpIpoptBackend lp;
  GreedyBackend greedy;
  int optimal = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Instance in = testing::random_instance(seed, random_spec(seed));
    const auto opt = testing::brute_force_optimum(in);
    for (Backend* backend : {static_cast<Backend*>(&lp), static_cast<Backend*>(&greedy)}) {
      const PresolvedSolve r = solve_with_presolve_checked(*backend, in, {});
      ASSERT_TRUE(r.presolve.has_value());
      if (r.solution.status == SolveStatus::kInfeasible) {
        EXPECT_FALSE(opt.has_value()) << seed;
      }
      if (has_solution(r.solution.status)) {
        ASSERT_TRUE(opt.has_value()) << seed;
        EXPECT_GE(r.solution.objective, *opt - 1e-9) << seed;
        EXPECT_LE(r.solution.lower_bound, *opt + 1e-6) << seed;
      }
      if (r.solution.status == SolveStatus::kOptimal) {
        ++optimal;
        EXPECT_NEAR(r.solution.objective, *opt, 1e-9) << seed;
      }
    }
  }
  EXPECT_GT(optimal, 10);
}

}  // namespace
}  // namespace osvp
