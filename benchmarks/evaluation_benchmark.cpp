// `osvp evaluate` over the public meshes: plan at alpha 6, then the seconds of each phase of the
// evaluation (ground-truth renders, training, field renders at the test views, metrics) and the
// mean PSNR / SSIM; target at most 60 s per plan at the default settings on this 2-core machine.
// With --convergence every plan is evaluated again with twice the iterations and with twice the
// final grid resolution (the same seed), and the changes of mean PSNR are printed (at the
// defaults they should be < 0.3 dB).
//
// Usage: osvp_bench_evaluate [--meshes DIR] [--filter REGEX] [--alphas 6-6] [--test-views 100]
//                            [--width 200 --height 150] [--iterations 0] [--seed 1]
//                            [--convergence]
//   --meshes DIR    the mesh cache of scripts/fetch-meshes.sh
//   --filter REGEX  only meshes whose name matches (std::regex_search)
//   --alphas LO-HI  the alphas planned (default 6 only)
//   --iterations N  training iterations (0: the field's default)
#include <cstdio>
#include <ctime>
#include <regex>

#include "analysis/evaluation/plan_scene.hpp"
#include "analysis/evaluation/reconstruction_evaluation.hpp"
#include "analysis/plan/planner.hpp"
#include "benchmarks/bench_support.hpp"
#include "instances/visibility/instance_builder.hpp"

namespace {

// Process CPU seconds of all threads: on a machine shared with other jobs the wall times above
// grow with their load, the CPU seconds much less (at most 2 x wall on 2 cores when alone).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace osvp;
  std::string cache = bench::default_mesh_cache(), filter = ".";
  int alpha_lo = 6, alpha_hi = 6;
  EvaluationSettings settings;
  bool convergence = false;
  CLI::App app("`osvp evaluate` over the public meshes: seconds of each phase, PSNR and SSIM",
               "osvp_bench_evaluate");
  bench::add_mesh_and_alpha_options(app, cache, filter, alpha_lo, alpha_hi);
  app.add_option("--test-views", settings.test_views.count, "novel test views")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--width", settings.width, "evaluation image width")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--height", settings.height, "evaluation image height")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--iterations", settings.field.iterations, "training iterations (0: default)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  bench::add_seed_option(app, settings.field.seed, "seed of the field's training");
  app.add_flag("--convergence", convergence,
               "evaluate every plan again with twice the iterations: the change of mean PSNR");
  bench::parse_command_line(app, argc, argv);
  const std::regex pattern(filter);
  std::printf(
      "| mesh | alpha | views | render s | train s | render test s | metrics s | total s | "
      "CPU s | iterations | grid | PSNR dB | SSIM |%s\n",
      convergence ? " PSNR at 2x iterations | change dB | PSNR at 2x final grid | change dB |"
                  : "");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|%s\n",
              convergence ? "---:|---:|---:|---:|" : "");
  std::vector<double> totals, psnrs, ssims, changes;
  for (const auto& mesh : bench::mesh_table(cache)) {
    if (!std::regex_search(mesh.name, pattern)) continue;
    const TriangleMesh truth = load_mesh_source(mesh.file);
    for (int alpha = alpha_lo; alpha <= alpha_hi; ++alpha) {
      PlanOptions o;
      o.mesh = mesh.file;
      o.alpha = alpha;
      const PlanResult plan = run_plan(o);
      const EvaluationScene scene = scene_of_plan(plan, truth);
      const double cpu_start = cpu_seconds();
      const EvaluationResult r = evaluate_reconstruction(scene, settings);
      const double cpu = cpu_seconds() - cpu_start;
      const EvaluationTimes& t = r.seconds;
      totals.push_back(t.total);
      psnrs.push_back(r.psnr_mean);
      ssims.push_back(r.ssim_mean);
      std::printf(
          "| %s | %d | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %d | %d | %.2f | %.4f |",
          mesh.name.c_str(), alpha, r.training_views, t.render_training + t.render_test, t.train,
          t.render_field, t.metrics, t.total, cpu, r.field.iterations, r.field.final_grid,
          r.psnr_mean, r.ssim_mean);
      if (convergence) {
        EvaluationSettings doubled = settings;
        doubled.field.iterations = 2 * r.field.iterations;
        EvaluationSettings finer = settings;
        finer.field.grid_sizes.back() *= 2;
        for (const EvaluationSettings* s : {&doubled, &finer}) {
          const EvaluationResult d = evaluate_reconstruction(scene, *s);
          changes.push_back(d.psnr_mean - r.psnr_mean);
          std::printf(" %.2f | %+.2f |", d.psnr_mean, d.psnr_mean - r.psnr_mean);
        }
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  if (totals.empty()) return 0;
  double psnr = 0, ssim = 0, worst_change = 0;
  for (double v : psnrs) psnr += v;
  for (double v : ssims) ssim += v;
  for (double c : changes) worst_change = std::max(worst_change, std::abs(c));
  std::printf(
      "\n| plans | evaluation median s | max s | mean PSNR dB | mean SSIM "
      "|%s\n|---:|---:|---:|---:|"
      "---:|%s\n| %zu | %.2f | %.2f | %.2f | %.4f |",
      convergence ? " largest PSNR change at 2x iterations or 2x final grid dB |" : "",
      convergence ? "---:|" : "", totals.size(), bench::median(totals),
      *std::max_element(totals.begin(), totals.end()), psnr / psnrs.size(), ssim / ssims.size());
  if (convergence) std::printf(" %.2f |", worst_change);
  std::printf("\n");
}
