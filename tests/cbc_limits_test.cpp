// CBC at tiny limits never claims infeasibility of a feasible model: a limit that ends CBC (or
// Clp inside its root LP) early is not a proof (solvers/cbc_backend.cpp). The models are feasible
// by construction (no conflicts, no fixed columns, every demand at most its row's size, so all
// columns together cover every row), which the test re-checks before solving.
#include <gtest/gtest.h>

#include <vector>

#include "analysis/verification/checked_solve.hpp"
#include "analysis/verification/checker.hpp"
#include "solvers/backend.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

std::vector<Instance> feasible_models() {
  std::vector<Instance> models;
  for (std::uint64_t seed : {3, 5, 8}) {
    testing::RandomInstanceSpec spec;
    spec.rows = 400;
    spec.columns = 160;
    spec.density = 0.04;
    spec.max_demand = 3;
    spec.conflicts = 0;
    spec.fixed = 0;
    models.push_back(testing::random_instance(seed, spec));
  }
  return models;
}

TEST(CbcTinyLimits, FeasibleModelsAreNeverClaimedInfeasible) {
  auto cbc = make_backend("cbc");
  int solved = 0, limited = 0;
  for (const Instance& model : feasible_models()) {
    std::vector<ColumnIndex> all;
    for (ColumnIndex j : index_range<ColumnIndex>(model.num_columns())) all.push_back(j);
    ASSERT_TRUE(check_selection(model, all).ok) << model.name << " is not feasible";
    for (double limit : {1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1}) {
      for (bool presolve : {true, false}) {
        SolverOptions options;
        options.time_limit_seconds = limit;
        const Solution s = solve_with_presolve_checked(*cbc, model, options, presolve).solution;
        EXPECT_NE(s.status, SolveStatus::kInfeasible)
            << model.name << " at " << limit << " s, presolve " << presolve << ": " << s.message;
        (has_solution(s.status) ? solved : limited) += 1;
      }
    }
  }
  // The limits must bite for the test to mean anything: some runs end without a solution. (How
  // many do depends on the machine's load, so only that some do is asserted.)
  EXPECT_GT(limited, 0);
  // Without a limit CBC solves the first model to optimality: the models are not degenerate.
  const Solution full =
      solve_with_presolve_checked(*cbc, feasible_models().front(), SolverOptions{}, true).solution;
  EXPECT_EQ(full.status, SolveStatus::kOptimal) << full.message;
  (void)solved;
}

}  // namespace
}  // namespace osvp
