// The experiments of the paper's evaluation, rebuilt on the public meshes (paper/README.md).
//
// Every run is a plan (analysis/plan/planner.hpp) evaluated on the true mesh with geometric
// coverage proxies (analysis/evaluation/coverage_proxies.hpp). The paper trains Instant-NGP
// and reports PSNR/SSIM; without the generated meshes and a GPU, osvp reports how well the
// planned views see the true surface instead: these are geometric proxies, never PSNR.
#pragma once

#include <string>
#include <vector>

#include "analysis/evaluation/coverage_proxies.hpp"

namespace osvp::paper {

// One planned-and-evaluated run: a row of paper/out/data/runs.csv.
struct Run {
  std::string object;
  std::string experiment;  // "ours", "beta0", "random", "pattern", "prior"
  std::string variant;     // seed of random, pattern source, degradation spec, or ""
  int alpha = 0;
  int views = 0;
  double beta = 0;
  double movement_m = 0;
  double plan_seconds = 0;
  std::string solver_status;  // of the set-covering solve ("-" for baselines)
  bool path_optimal = false;
  CoverageProxies proxies;
};

struct PaperConfig {
  std::string mesh_cache;  // scripts/fetch-meshes.sh's directory
  // The candidate views: "authors" = the paper's 144-view set and its N-view PRV patterns from
  // the data root (analysis/data_root.hpp; missing files are an error, never replaced), or a
  // count N = osvp's own Tammes set of N views with Tammes patterns for the baselines.
  std::string views = "authors";
  std::string out_dir;     // paper/out
  std::vector<int> alphas{1, 2, 3, 4, 5, 6, 7};
  int random_seeds = 3;
  int prior_alpha = 6;
  std::vector<std::string> degradations{"cut:+z:0.25", "noise:0.03:1", "coarse:16"};
  std::string only;  // regex over object names, empty = all
};

std::vector<Run> run_experiments(const PaperConfig& config);
std::string runs_csv(const std::vector<Run>& runs);

}  // namespace osvp::paper
