// The experiments of the paper's evaluation, rebuilt on the public meshes (paper/README.md).
//
// Every run is a plan (analysis/plan/planner.hpp) evaluated on the true mesh with geometric
// coverage proxies (analysis/evaluation/coverage_proxies.hpp) and, with image metrics on, with
// the PSNR and SSIM of a CPU radiance field trained on the planned views of the true mesh
// (analysis/evaluation/reconstruction_evaluation.hpp, as `osvp evaluate`; the paper trains
// Instant-NGP on a GPU). The proxies say how well the views see the true surface; the image
// metrics are what the paper reports.
//
// Parts, each runnable alone (--parts): table1 (ours at every alpha), ablation (beta = 0 beside
// ours), baselines (random and pattern at ours' view counts), prior (plans from degraded priors
// at prior_alpha). Every part needs the ours runs, which are always made.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/evaluation/coverage_proxies.hpp"
#include "analysis/evaluation/reconstruction_evaluation.hpp"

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
  // Image metrics (config.image_metrics): means over the test views.
  std::optional<double> psnr, ssim;
  double evaluate_seconds = 0;
};

struct PaperConfig {
  std::string mesh_cache;  // scripts/fetch-meshes.sh's directory
  // The candidate views: "authors" = the paper's 144-view set and its N-view PRV patterns from
  // the data root (analysis/environment/data_root.hpp; missing files are an error, never replaced),
  // or a count N = osvp's own Tammes set of N views with Tammes patterns for the baselines.
  std::string views = "authors";
  std::string out_dir;  // paper/out
  std::vector<int> alphas{1, 2, 3, 4, 5, 6, 7};
  int random_seeds = 3;
  int prior_alpha = 6;
  std::vector<std::string> degradations{"cut:+z:0.25", "noise:0.03:1", "coarse:16"};
  std::string only;  // regex over object names, empty = all
  std::vector<std::string> parts{"table1", "ablation", "baselines", "prior"};
  bool image_metrics = false;     // PSNR / SSIM of every run (slow: see paper/README.md)
  EvaluationSettings evaluation;  // their settings; the field's seed is 1 for every run
  [[nodiscard]] bool has_part(const std::string& part) const;
};

// The parts known to run_experiments.
const std::vector<std::string>& paper_parts();

std::vector<Run> run_experiments(const PaperConfig& config);
std::string runs_csv(const std::vector<Run>& runs);

}  // namespace osvp::paper
