// Local search on view-planning instances: for each public mesh and alpha 1-7, the model at the
// beta found by the beta search (own exact back end), its proved optimum, and the local search
// with a short time limit: found, gap, time to best. Target: optimal or within 0.5 % on every
// instance in at most 0.1 s.
//
// Usage: osvp_bench_local_search_views [--meshes DIR] [--filter REGEX] [--alphas 1-7]
//                                      [--time-limit 0.1] [--seed 1] [--views FILE] [--no-presolve]
#include <cstdio>
#include <cstring>
#include <regex>

#include "analysis/beta_search.hpp"
#include "analysis/checked_solve.hpp"
#include "analysis/plan/planner.hpp"
#include "benchmarks/bench_support.hpp"
#include "instances/visibility/instance_builder.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/local_search.hpp"

int main(int argc, char** argv) {
  using namespace osvp;
  std::string cache = bench::default_mesh_cache(), filter = ".", views = bench::shared_dir() + "/reference/hemisphere/144.txt";
  int alpha_lo = 1, alpha_hi = 7;
  double limit = 0.1;
  std::uint64_t seed = 1;
  bool presolve = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* next = i + 1 < argc ? argv[i + 1] : "";
    if (a == "--meshes") cache = next;
    if (a == "--filter") filter = next;
    if (a == "--views") views = next;
    if (a == "--time-limit") limit = std::atof(next);
    if (a == "--seed") seed = std::strtoull(next, nullptr, 10);
    if (a == "--alphas") std::sscanf(next, "%d-%d", &alpha_lo, &alpha_hi);
    if (a == "--no-presolve") presolve = false;
  }
  const std::regex pattern(filter);
  std::printf("| mesh | alpha | beta | rows | optimum | found | gap %% | time to best s | moves/s |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  int instances = 0, optimal = 0, within = 0, in_time = 0;
  double worst_gap = 0;
  for (const auto& mesh : bench::mesh_table(cache)) {
    if (!std::regex_search(mesh.name, pattern)) continue;
    InstanceBuildOptions build;
    build.mesh = mesh.file;
    build.views = views;
    const Instance raw = build_visibility_instance(build).instance;
    for (int alpha = alpha_lo; alpha <= alpha_hi; ++alpha) {
      FormulationOptions f;
      f.alpha = alpha;
      f.row_filter = RowFilter::kPaperCompatible;
      f.initial_position = kDefaultInitialView;
      BranchAndBoundBackend exact;
      const BetaSearchResult search =
          search_beta(raw, f, exact, {}, {.mode = BetaSearchMode::kPaperGrid, .optimal_probes = false});
      if (!search.found || search.solution.status != SolveStatus::kOptimal) continue;
      const Instance& model = search.model.model;
      LocalSearchBackend ls;
      SolverOptions so;
      so.time_limit_seconds = limit;
      so.seed = seed;
      const Solution s = solve_with_presolve_checked(ls, model, so, presolve).solution;
      const double opt = search.solution.objective;
      const double gap = has_solution(s.status) ? 100.0 * (s.objective - opt) / opt : 100.0;
      const double to_best = s.statistic("seconds_to_best", s.seconds);
      ++instances;
      optimal += gap <= 1e-9;
      within += gap <= 0.5 + 1e-9;
      in_time += to_best <= 0.1;
      worst_gap = std::max(worst_gap, gap);
      std::printf("| %s | %d | %.1f | %d | %.0f | %.0f | %.2f | %.4f | %.0f |\n", mesh.name.c_str(), alpha, search.beta,
                  model.num_rows(), opt, s.objective, gap, to_best, s.statistic("moves_per_second"));
      std::fflush(stdout);
    }
  }
  std::printf("\n%d instances: %d optimal, %d within 0.5 %%, worst gap %.2f %%, best found within 0.1 s on %d "
              "(time limit %.3f s, seed %llu)\n",
              instances, optimal, within, worst_gap, in_time, limit, static_cast<unsigned long long>(seed));
}
