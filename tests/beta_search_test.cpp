// The beta search: monotone binary search over the paper grid and the exact breakpoints, with
// every probe recorded, agreeing between the own exact back end and CBC.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "analysis/plan/beta_search.hpp"
#include "analysis/verification/checked_solve.hpp"
#include "formulations/distance_constraints.hpp"
#include "instances/base/deadline.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/cbc_backend.hpp"
#include "solvers/greedy.hpp"
#include "solvers/local_search.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

// Views: osvp's 40-view Tammes set at radius 3. Elements: random directions; a view sees an
// element when their angle is below 50 degrees (a stand-in for visibility of a convex object).
Instance cap_instance_on(const std::vector<Eigen::Vector3d>& views, std::uint64_t seed,
                         int elements);

Instance cap_instance(std::uint64_t seed, int elements) {
  std::vector<Eigen::Vector3d> views;
  for (const auto& d : testing::tammes_directions(40)) views.push_back(3.0 * d);
  return cap_instance_on(views, seed, elements);
}

// n views on a Fibonacci spiral over the upper hemisphere, radius 3 (no data files).
std::vector<Eigen::Vector3d> spiral_views(int n) {
  std::vector<Eigen::Vector3d> views;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (k + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    views.push_back(3.0 * Eigen::Vector3d(r * std::cos(golden * k), r * std::sin(golden * k), z));
  }
  return views;
}

Instance cap_instance_on(const std::vector<Eigen::Vector3d>& views, std::uint64_t seed,
                         int elements) {
  Random rng(seed);
  std::vector<std::vector<ColumnIndex>> rows;
  std::vector<Eigen::Vector3d> centres;
  while (static_cast<int>(rows.size()) < elements) {
    Eigen::Vector3d u(2 * rng.uniform() - 1, 2 * rng.uniform() - 1, rng.uniform());
    if (u.norm() < 0.1 || u.norm() > 1) continue;
    u.normalize();
    std::vector<ColumnIndex> row;
    for (std::size_t j = 0; j < views.size(); ++j)
      if (u.dot(views[j].normalized()) > std::cos(50.0 * M_PI / 180))
        row.emplace_back(static_cast<std::int32_t>(j));
    if (row.size() < 4) continue;
    rows.push_back(row);
    centres.push_back(u);
  }
  Instance instance = make_unicost_instance(
      "caps", CoverageMatrix::from_rows(static_cast<std::int32_t>(views.size()), rows));
  instance.view_positions = views;
  instance.element_positions = centres;
  normalize_and_validate(instance);
  return instance;
}

FormulationOptions alpha(int a) {
  FormulationOptions f;
  f.alpha = a;
  f.row_filter = RowFilter::kStated;
  f.start_view = ColumnIndex(0);
  return f;
}

TEST(BetaSearch, GridSearchIsMonotoneAndAgreesWithCbc) {
  const Instance raw = cap_instance(7, 120);
  BranchAndBoundBackend exact;
  CbcBackend cbc;
  for (int a : {1, 2, 3}) {
    const BetaSearchOptions bisect{.mode = BetaSearchMode::kPaperGrid,
                                   .order = BetaProbeOrder::kBisect};
    const BetaSearchResult own = search_beta(raw, alpha(a), exact, {}, bisect);
    const BetaSearchResult ref = search_beta(raw, alpha(a), cbc, {}, bisect);
    ASSERT_TRUE(own.found) << "alpha " << a;
    EXPECT_TRUE(own.decided);
    EXPECT_FALSE(own.heuristic);
    EXPECT_EQ(own.beta, ref.beta) << "alpha " << a;
    EXPECT_EQ(own.solution.objective, ref.solution.objective) << "alpha " << a;
    ASSERT_EQ(own.probes.size(), ref.probes.size());
    for (std::size_t k = 0; k < own.probes.size(); ++k) {
      EXPECT_EQ(own.probes[k].beta, ref.probes[k].beta);
      EXPECT_EQ(own.probes[k].status, ref.probes[k].status)
          << "alpha " << a << " beta " << own.probes[k].beta;
      if (has_solution(own.probes[k].status)) {
        EXPECT_EQ(own.probes[k].objective, ref.probes[k].objective);
      }
    }
    // Every probe at or below the result is feasible, every one above infeasible.
    for (const auto& p : own.probes) {
      if (p.beta <= own.beta) {
        EXPECT_TRUE(has_solution(p.status)) << p.beta;
      } else
        EXPECT_EQ(p.status, SolveStatus::kInfeasible) << p.beta;
    }
    EXPECT_GT(own.next_candidate, own.beta);
    EXPECT_NEAR(own.next_candidate - own.beta, own.beta == 0 ? 1.0 : 0.1, 1e-9);
  }
}

TEST(BetaSearch, ExactModeFindsTheLargestConflictSet) {
  const Instance raw = cap_instance(11, 100);
  BranchAndBoundBackend exact;
  const BetaSearchResult grid =
      search_beta(raw, alpha(2), exact, {}, {.mode = BetaSearchMode::kPaperGrid});
  const BetaSearchResult best =
      search_beta(raw, alpha(2), exact, {}, {.mode = BetaSearchMode::kExactBreakpoints});
  ASSERT_TRUE(grid.found && best.found);
  // The exact result's conflict set contains the grid result's, and the next breakpoint is
  // infeasible: nothing between the two can be feasible.
  EXPECT_GE(best.model.model.conflicts.size(), grid.model.model.conflicts.size());
  EXPECT_GT(best.next_candidate, grid.beta);
  const auto breakpoints = beta_breakpoints(raw.view_positions);
  EXPECT_TRUE(std::binary_search(breakpoints.begin(), breakpoints.end(), best.beta) ||
              best.beta == 0);
  FormulationOptions above = alpha(2);
  above.beta = best.next_candidate;
  EXPECT_EQ(solve_checked(exact, formulate(raw, above).model, {}).status, SolveStatus::kInfeasible);
}

TEST(BetaSearch, HeuristicBackEndIsLabelled) {
  const Instance raw = cap_instance(3, 80);
  GreedyBackend greedy;
  // Without presolve (which can prove infeasibility itself) greedy decides nothing.
  const BetaSearchResult r = search_beta(raw, alpha(1), greedy, {},
                                         {.mode = BetaSearchMode::kPaperGrid, .presolve = false});
  EXPECT_TRUE(r.heuristic);
  EXPECT_NE(r.note.find("heuristic search"), std::string::npos) << r.note;
  for (const auto& p : r.probes)
    EXPECT_NE(p.status, SolveStatus::kInfeasible) << "greedy proves nothing";
}

// An exact back end that "times out" (unknown, no solution) on models with many conflicts.
class TimingOutBackend final : public Backend {
 public:
  explicit TimingOutBackend(std::size_t max_conflicts) : max_conflicts_(max_conflicts) {}
  [[nodiscard]] std::string name() const override { return "timing-out"; }
  [[nodiscard]] bool is_exact() const override { return true; }
  Solution solve(const Instance& model, const SolverOptions& options) override {
    if (model.conflicts.size() <= max_conflicts_) return exact_.solve(model, options);
    Solution s;
    s.backend = name();
    s.status = SolveStatus::kUnknown;
    s.message = "time limit reached without a solution";
    return s;
  }

 private:
  std::size_t max_conflicts_;
  BranchAndBoundBackend exact_;
};

TEST(BetaSearch, TimedOutProbeIsUnknownNotInfeasible) {
  const Instance raw = cap_instance(5, 150);
  BranchAndBoundBackend exact;
  const BetaSearchOptions bisect{
      .mode = BetaSearchMode::kPaperGrid, .presolve = false, .order = BetaProbeOrder::kBisect};
  const BetaSearchResult truth = search_beta(raw, alpha(1), exact, {}, bisect);
  ASSERT_TRUE(truth.found && truth.beta > 1.0);
  // Every model with more conflicts than the one at beta 1.0 "times out".
  FormulationOptions at_one = alpha(1);
  at_one.beta = 1.0;
  TimingOutBackend flaky(formulate(raw, at_one).model.conflicts.size());
  const BetaSearchResult r = search_beta(raw, alpha(1), flaky, {}, bisect);
  EXPECT_FALSE(r.decided);
  EXPECT_TRUE(r.found);
  EXPECT_LE(r.beta, 1.0);
  EXPECT_NE(r.note.find("may not be the largest"), std::string::npos) << r.note;
  for (const auto& p : r.probes)
    EXPECT_NE(p.status, SolveStatus::kInfeasible) << "nothing was proved infeasible";
}

// The carry order (heuristic checks, reach jumps, one back-end probe above the largest known
// feasible candidate) gives the bisection's beta and optimum, with fewer back-end probes, and
// CBC agrees on the model one candidate above it being infeasible.
TEST(BetaSearch, CarryOrderAgreesWithBisection) {
  BranchAndBoundBackend exact;
  CbcBackend cbc;
  int fewer = 0, cases = 0;
  for (std::uint64_t seed : {7, 11, 5}) {
    const Instance raw = cap_instance_on(spiral_views(40), seed, 120);
    for (int a : {1, 2, 3}) {
      const BetaSearchResult bisect = search_beta(raw, alpha(a), exact, {},
                                                  {.mode = BetaSearchMode::kPaperGrid,
                                                   .optimal_probes = false,
                                                   .order = BetaProbeOrder::kBisect});
      const BetaSearchResult carry = search_beta(raw, alpha(a), exact, {},
                                                 {.mode = BetaSearchMode::kPaperGrid,
                                                  .optimal_probes = false,
                                                  .order = BetaProbeOrder::kCarry});
      ASSERT_TRUE(bisect.found && carry.found) << "seed " << seed << " alpha " << a;
      EXPECT_EQ(carry.order, BetaProbeOrder::kCarry);
      EXPECT_TRUE(carry.decided);
      EXPECT_EQ(carry.beta, bisect.beta) << "seed " << seed << " alpha " << a;
      EXPECT_EQ(carry.next_candidate, bisect.next_candidate);
      EXPECT_EQ(carry.solution.status, SolveStatus::kOptimal);
      EXPECT_EQ(carry.solution.objective, bisect.solution.objective);
      EXPECT_EQ(carry.model.options.beta, carry.beta);
      for (const auto& p : carry.probes) {
        if (p.beta <= carry.beta) {
          EXPECT_NE(p.status, SolveStatus::kInfeasible) << p.beta;
        } else
          EXPECT_FALSE(has_solution(p.status)) << p.beta;
      }
      ++cases;
      fewer += carry.backend_probes() < bisect.backend_probes() ? 1 : 0;
      if (std::isfinite(carry.next_candidate)) {
        FormulationOptions above = alpha(a);
        above.beta = carry.next_candidate;
        EXPECT_EQ(solve_checked(cbc, formulate(raw, above).model, {}).status,
                  SolveStatus::kInfeasible);
      }
    }
  }
  EXPECT_GT(fewer, cases / 2) << "the carry order should need fewer back-end probes";
}

// The speculative final solve (on a second thread, while the back end decides the candidate
// above) changes nothing but time: the same probes, statuses, objectives and selection.
TEST(BetaSearch, SpeculativeFinalGivesTheSameSearch) {
  BranchAndBoundBackend exact;
  for (std::uint64_t seed : {7, 11}) {
    const Instance raw = cap_instance_on(spiral_views(40), seed, 120);
    for (int a : {2, 3}) {
      BetaSearchOptions serial{.mode = BetaSearchMode::kPaperGrid, .optimal_probes = false};
      serial.speculative_final = false;
      BetaSearchOptions speculative = serial;
      speculative.speculative_final = true;
      const BetaSearchResult one = search_beta(raw, alpha(a), exact, {}, serial);
      const BetaSearchResult two = search_beta(raw, alpha(a), exact, {}, speculative);
      ASSERT_TRUE(one.found && two.found);
      EXPECT_EQ(two.beta, one.beta);
      EXPECT_EQ(two.next_candidate, one.next_candidate);
      EXPECT_EQ(two.solution.columns, one.solution.columns);
      EXPECT_EQ(two.solution.status, SolveStatus::kOptimal);
      ASSERT_EQ(two.probes.size(), one.probes.size());
      for (std::size_t k = 0; k < one.probes.size(); ++k) {
        EXPECT_EQ(two.probes[k].beta, one.probes[k].beta) << k;
        EXPECT_EQ(two.probes[k].status, one.probes[k].status) << k;
        EXPECT_EQ(two.probes[k].views, one.probes[k].views) << k;
        EXPECT_EQ(two.probes[k].method, one.probes[k].method) << k;
      }
    }
  }
}

// The decider (alternating, CDCL alone or the back end) changes who proves, not what: the same
// beta, the same candidate proved infeasible above it and the same optimum; the deciders do
// decide.
TEST(BetaSearch, DecidersGiveTheSameBetaAndOptimum) {
  BranchAndBoundBackend exact;
  int decisions = 0;
  for (std::uint64_t seed : {7, 11, 13}) {
    const Instance raw = cap_instance_on(spiral_views(40), seed, 120);
    for (int a : {2, 3, 4}) {
      BetaSearchOptions by_backend{.mode = BetaSearchMode::kPaperGrid, .optimal_probes = false};
      by_backend.decider = BetaDecider::kBackend;
      const BetaSearchResult one = search_beta(raw, alpha(a), exact, {}, by_backend);
      ASSERT_TRUE(one.found && one.decided);
      EXPECT_EQ(one.decider_probes(), 0);
      for (BetaDecider d : {BetaDecider::kAlternate, BetaDecider::kCdcl}) {
        BetaSearchOptions by = by_backend;
        by.decider = d;
        const BetaSearchResult two = search_beta(raw, alpha(a), exact, {}, by);
        ASSERT_TRUE(two.found && two.decided);
        EXPECT_EQ(two.beta, one.beta);
        EXPECT_EQ(two.next_candidate, one.next_candidate);
        EXPECT_EQ(two.solution.status, SolveStatus::kOptimal);
        EXPECT_EQ(two.solution.objective, one.solution.objective);
        EXPECT_EQ(two.decider, d);
        decisions += two.decider_probes();
      }
    }
  }
  EXPECT_GE(decisions, 18) << "every search should end with at least one decision";
}

TEST(BetaSearch, SelectionReachIsTheLargestCandidateBelowEveryThreshold) {
  // Four views on a line at 0, 1, 3, 7: d_min = 1, 1, 2, 4.
  const std::vector<Eigen::Vector3d> p{{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {7, 0, 0}};
  const std::vector<double> grid = beta_candidates(BetaSearchMode::kPaperGrid, p);
  // {0, 2}: d = 3, max(d_min) = 2: threshold 1.5, so reach is beta 1.4 (1.5 conflicts).
  const std::int32_t r02 = selection_reach(grid, p, {ColumnIndex(0), ColumnIndex(2)});
  EXPECT_DOUBLE_EQ(grid[static_cast<std::size_t>(r02)], 1.4);
  // {1, 3}: d = 6, max(d_min) = 4: threshold 1.5 as well; with 0 added, {0, 1} at d = 1 / 1 = 1.
  const std::int32_t r013 =
      selection_reach(grid, p, {ColumnIndex(0), ColumnIndex(1), ColumnIndex(3)});
  EXPECT_EQ(r013, 0) << "beta 1.0 already forbids views 0 and 1; only beta 0 is left";
  // A single view conflicts with nothing: every candidate.
  EXPECT_EQ(selection_reach(grid, p, {ColumnIndex(2)}), static_cast<std::int32_t>(grid.size()) - 1);
  // The reach agrees with the formulation's own conflicts at every candidate.
  for (std::size_t t = 1; t < grid.size(); ++t) {
    const auto conflicts = distance_conflicts(p, grid[t]);
    const bool has = std::find(conflicts.begin(), conflicts.end(),
                               ConflictPair{ColumnIndex(0), ColumnIndex(2)}) != conflicts.end();
    EXPECT_EQ(has, static_cast<std::int32_t>(t) > r02) << grid[t];
  }
}

TEST(BetaSearch, HeuristicBackEndGetsAMoveBudgetPerProbe) {
  const Instance raw = cap_instance_on(spiral_views(40), 3, 80);
  LocalSearchBackend local;
  SolverOptions so;
  so.time_limit_seconds = 30;  // would be spent in full by every probe without a budget
  const Deadline clock;
  const BetaSearchResult r =
      search_beta(raw, alpha(2), local, so, {.mode = BetaSearchMode::kPaperGrid});
  EXPECT_LT(clock.elapsed(), 10.0);
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.heuristic);
  EXPECT_NE(r.note.find("cannot prove infeasibility"), std::string::npos) << r.note;
}

TEST(BetaSearch, NeedsViewGeometry) {
  Instance raw = cap_instance(3, 20);
  raw.view_positions.clear();
  BranchAndBoundBackend exact;
  EXPECT_THROW(search_beta(raw, alpha(1), exact, {}, {}), InputError);
}

}  // namespace
}  // namespace osvp
