// Symmetry detection is exact (every generator an automorphism, the orbits of known groups),
// and orbital branching in the exact back end keeps its claims: on random models built with a
// symmetry group it proves the brute-force optimum (or infeasibility), and it proves the
// Steiner triple covering optima that need it.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "analysis/verification/checked_solve.hpp"
#include "instances/base/random.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/symmetry.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

// A random model closed under the permutation sigma of the columns (a product of cycles of
// length `cycle`): rows, conflicts, costs, demands and fixed columns are unions of sigma-orbits,
// so <sigma> is a subgroup of its symmetries.
Instance random_symmetric_instance(std::uint64_t seed, std::int32_t columns, std::int32_t cycle,
                                   std::int32_t row_orbits, std::int32_t conflict_orbits,
                                   bool fix_a_cycle) {
  Random rng(seed);
  std::vector<std::int32_t> order(static_cast<std::size_t>(columns));
  for (std::int32_t j = 0; j < columns; ++j) order[static_cast<std::size_t>(j)] = j;
  rng.shuffle(order);
  std::vector<std::int32_t> sigma(static_cast<std::size_t>(columns));
  for (std::int32_t k = 0; k < columns; ++k) {
    const std::int32_t base = k - k % cycle, next = base + (k % cycle + 1) % cycle;
    sigma[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] =
        order[static_cast<std::size_t>(next < columns ? next : base)];
  }
  const auto apply = [&](std::int32_t j, std::int32_t times) {
    for (std::int32_t t = 0; t < times; ++t) j = sigma[static_cast<std::size_t>(j)];
    return j;
  };
  std::set<std::vector<std::int32_t>> row_sets;
  std::vector<std::vector<ColumnIndex>> rows;
  std::vector<std::int32_t> demands;
  for (std::int32_t r = 0; r < row_orbits; ++r) {
    std::vector<std::int32_t> row;
    for (std::int32_t j = 0; j < columns; ++j)
      if (rng.uniform() < 0.3) row.push_back(j);
    if (row.empty()) row.push_back(0);
    const std::int32_t demand =
        1 + static_cast<std::int32_t>(rng.below(std::min<std::uint64_t>(2, row.size())));
    for (std::int32_t t = 0; t < cycle; ++t) {
      std::vector<std::int32_t> image;
      for (std::int32_t j : row) image.push_back(apply(j, t));
      std::sort(image.begin(), image.end());
      if (!row_sets.insert(image).second) continue;
      rows.emplace_back();
      for (std::int32_t j : image) rows.back().emplace_back(j);
      demands.push_back(demand);
    }
  }
  Instance in = make_unicost_instance("symmetric-" + std::to_string(seed),
                                      CoverageMatrix::from_rows(columns, rows));
  for (RowIndex i : index_range<RowIndex>(in.num_rows()))
    in.demand[i] = demands[static_cast<std::size_t>(i.value())];
  std::vector<double> cost(static_cast<std::size_t>(columns), 0);
  for (std::int32_t j = 0; j < columns; ++j) {
    std::int32_t smallest = j;
    for (std::int32_t t = 1; t < cycle; ++t) smallest = std::min(smallest, apply(j, t));
    if (smallest == j) cost[static_cast<std::size_t>(j)] = static_cast<double>(1 + rng.below(3));
  }
  for (std::int32_t j = 0; j < columns; ++j) {
    std::int32_t smallest = j;
    for (std::int32_t t = 1; t < cycle; ++t) smallest = std::min(smallest, apply(j, t));
    in.cost[ColumnIndex(j)] = cost[static_cast<std::size_t>(smallest)];
  }
  std::set<std::pair<std::int32_t, std::int32_t>> pairs;
  for (std::int32_t k = 0; k < conflict_orbits; ++k) {
    const auto a = static_cast<std::int32_t>(rng.below(static_cast<std::uint64_t>(columns)));
    const auto b = static_cast<std::int32_t>(rng.below(static_cast<std::uint64_t>(columns)));
    for (std::int32_t t = 0; t < cycle && a != b; ++t) {
      const std::int32_t x = apply(a, t), y = apply(b, t);
      if (x != y) pairs.insert({std::min(x, y), std::max(x, y)});
    }
  }
  for (const auto& [a, b] : pairs) in.conflicts.push_back({ColumnIndex(a), ColumnIndex(b)});
  if (fix_a_cycle)
    for (std::int32_t t = 0; t < cycle; ++t) in.fixed_columns.emplace_back(apply(order[0], t));
  normalize_and_validate(in);
  return in;
}

TEST(Symmetry, EveryGeneratorIsAnAutomorphismAndTheOrbitsContainTheBuiltInGroup) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Instance in = random_symmetric_instance(seed, 16, 2 + seed % 3, 5, 2, seed % 4 == 0);
    const SymmetryGroup g = find_column_symmetries(in, {});
    EXPECT_TRUE(g.complete);
    EXPECT_FALSE(g.generators.empty()) << "seed " << seed;
    for (const auto& gen : g.generators) EXPECT_TRUE(is_column_automorphism(in, {}, gen));
    // Every orbit is closed under each generator.
    for (const auto& gen : g.generators)
      for (std::int32_t j = 0; j < in.num_columns(); ++j)
        EXPECT_EQ(g.orbit[static_cast<std::size_t>(j)],
                  g.orbit[static_cast<std::size_t>(gen[static_cast<std::size_t>(j)])]);
  }
}

TEST(Symmetry, KnownGroupsAndNonAutomorphisms) {
  // Steiner triple system on 9 points (the affine plane AG(2, 3)): the group is transitive.
  const Instance stn9 = read_instance(testing::data_path("benchmarks/steiner/data.9"));
  const SymmetryGroup g = find_column_symmetries(stn9, {});
  for (std::int32_t j = 0; j < 9; ++j) EXPECT_EQ(g.orbit[static_cast<std::size_t>(j)], 0);
  // A colour that tells column 0 apart: its orbit is itself, the other 8 stay one orbit.
  std::vector<std::int32_t> colours(9, 0);
  colours[0] = 1;
  const SymmetryGroup h = find_column_symmetries(stn9, colours);
  EXPECT_EQ(h.orbit[0], 0);
  for (std::int32_t j = 1; j < 9; ++j) EXPECT_EQ(h.orbit[static_cast<std::size_t>(j)], 1);
  for (const auto& gen : h.generators) EXPECT_EQ(gen[0], 0);
  // A transposition of two points is no automorphism of a Steiner triple system.
  std::vector<std::int32_t> swap = {1, 0, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_FALSE(is_column_automorphism(stn9, {}, swap));
  std::vector<std::int32_t> identity = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_TRUE(is_column_automorphism(stn9, {}, identity));
  EXPECT_FALSE(
      is_column_automorphism(stn9, colours, std::vector<std::int32_t>{1, 2, 0, 3, 4, 5, 6, 7, 8}));
  // No symmetry: distinct costs.
  Instance asymmetric = stn9;
  for (ColumnIndex j : index_range<ColumnIndex>(9)) asymmetric.cost[j] = 1 + j.value();
  EXPECT_TRUE(find_column_symmetries(asymmetric, {}).generators.empty());
}

TEST(Symmetry, OrbitalBranchingProvesTheBruteForceOptimum) {
  BranchAndBoundBackend exact;
  int with_symmetry = 0, infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    const Instance in = random_symmetric_instance(
        seed, 14 + static_cast<std::int32_t>(seed % 6), 2 + static_cast<std::int32_t>(seed % 4),
        4 + seed % 4, static_cast<std::int32_t>(seed % 3), seed % 5 == 0);
    const auto opt = testing::brute_force_optimum(in);
    const Solution s = solve_checked(exact, in, {});
    with_symmetry += s.statistic("orbital_levels") > 0;
    if (opt) {
      ASSERT_EQ(s.status, SolveStatus::kOptimal) << "seed " << seed << " " << s.message;
      EXPECT_DOUBLE_EQ(s.objective, *opt) << "seed " << seed;
      EXPECT_GT(s.lower_bound, *opt - 1) << "seed " << seed;  // integral costs: rounds up
      EXPECT_LE(s.lower_bound, *opt + 1e-9) << "seed " << seed;
    } else {
      ++infeasible;
      EXPECT_EQ(s.status, SolveStatus::kInfeasible) << "seed " << seed;
    }
  }
  // Most models reach the branching; a few infeasible ones are proved by the independence bound
  // (solvers/independence_bound.hpp) before any branching.
  EXPECT_GE(with_symmetry, 55) << "orbital branching should run on most of these";
  EXPECT_GT(infeasible, 0) << "the sample should contain infeasible models too";
}

TEST(Symmetry, SteinerTripleCoveringOptimaAreProved) {
  BranchAndBoundBackend exact;
  for (const auto& [file, optimum] : std::vector<std::pair<std::string, double>>{
           {"data.27", 18}, {"data.45", 30}, {"data.81", 61}}) {
    const Instance in = read_instance(testing::data_path("benchmarks/steiner/" + file));
    SolverOptions options;
    options.time_limit_seconds = 120;
    const Solution s = solve_checked(exact, in, options);
    EXPECT_EQ(s.status, SolveStatus::kOptimal) << file;
    EXPECT_EQ(s.objective, optimum) << file;
    EXPECT_GT(s.statistic("orbital_levels"), 0) << file;
  }
}

}  // namespace
}  // namespace osvp
