// `osvp plan` end to end over the public meshes at alpha 1-7: views, beta, movement cost (m),
// time per stage and end-to-end time (median of repeats); the end-to-end median over objects at
// alpha 6 is the figure of merit (target: at most 1 s on this 2-core machine).
//
// Usage: osvp_bench_plan [--meshes DIR] [--filter REGEX] [--alphas 1-7] [--repeats 3]
//                        [--views 144|FILE]     (default: Tammes 144, cached, as `osvp plan`)
//   --meshes DIR    the mesh cache of scripts/fetch-meshes.sh (default $OSVP_MESH_CACHE, else
//                   ${XDG_CACHE_HOME:-$HOME/.cache}/osvp/meshes)
//   --filter REGEX  only meshes whose name matches (std::regex_search)
//   --alphas LO-HI  the alphas run in turn
//   --repeats N     median of N runs of every plan
//   --views N|FILE  candidate views: N (Tammes on the hemisphere) or a file of unit vectors
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>

#include "analysis/plan/planner.hpp"
#include "benchmarks/bench_support.hpp"

namespace {

// --views as `osvp plan` takes it: a view count N >= 1 (Tammes) or an existing file.
CLI::Validator view_count_or_file() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool count = !text.empty() && text[0] != '0' &&
                           text.find_first_not_of("0123456789") == std::string::npos;
        if (count || std::filesystem::is_regular_file(text)) return {};
        return "must be a view count N >= 1 or an existing file, not '" + text + "'";
      },
      "");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace osvp;
  std::string cache = bench::default_mesh_cache(), filter = ".", views = "144";
  int alpha_lo = 1, alpha_hi = 7, repeats = 3;
  CLI::App app(
      "`osvp plan` end to end over the public meshes: views, beta, movement, time per stage",
      "osvp_bench_plan");
  bench::add_mesh_and_alpha_options(app, cache, filter, alpha_lo, alpha_hi);
  bench::add_repeats_option(app, repeats, "median of N runs of every plan");
  app.add_option("--views", views,
                 "candidate views: N (Tammes on the hemisphere, cached, as `osvp plan`) or a file "
                 "of unit vectors")
      ->type_name("N|FILE")
      ->check(view_count_or_file())
      ->capture_default_str();
  bench::parse_command_line(app, argc, argv);
  const std::regex pattern(filter);
  std::printf(
      "| mesh | alpha | views | beta | movement m | instance s | beta search + solve s | path s | "
      "end-to-end s | solver | path |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
  std::map<int, std::vector<double>> end_to_end;
  std::map<int, std::vector<double>> view_counts, movement;
  for (const auto& mesh : bench::mesh_table(cache)) {
    if (!std::regex_search(mesh.name, pattern)) continue;
    for (int alpha = alpha_lo; alpha <= alpha_hi; ++alpha) {
      PlanOptions o;
      o.mesh = mesh.file;
      o.views = views;
      o.alpha = alpha;
      std::vector<double> total, instance, search, path;
      PlanResult plan;
      for (int r = 0; r < repeats; ++r) {
        plan = run_plan(o);
        double inst = 0, srch = 0, pth = 0;
        for (const auto& t : plan.times) {
          if (t.stage.rfind("beta search", 0) == 0 || t.stage == "solve" || t.stage == "formulate")
            srch += t.seconds;
          else if (t.stage == "path")
            pth += t.seconds;
          else
            inst += t.seconds;
        }
        total.push_back(plan.seconds);
        instance.push_back(inst);
        search.push_back(srch);
        path.push_back(pth);
      }
      const double e2e = bench::median(total);
      end_to_end[alpha].push_back(e2e);
      view_counts[alpha].push_back(static_cast<double>(plan.views.size()));
      movement[alpha].push_back(plan.movement_cost_m());
      std::printf("| %s | %d | %zu | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %s | %s |\n",
                  mesh.name.c_str(), alpha, plan.views.size(), plan.beta, plan.movement_cost_m(),
                  bench::median(instance), bench::median(search), bench::median(path), e2e,
                  status_name(plan.solution->status).c_str(),
                  plan.path.optimal ? "optimal" : "heuristic");
      std::fflush(stdout);
    }
  }
  std::printf(
      "\n| alpha | objects | views mean | movement m mean | end-to-end median s | max s "
      "|\n|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [alpha, times] : end_to_end) {
    double vm = 0, mm = 0;
    for (double v : view_counts[alpha]) vm += v;
    for (double v : movement[alpha]) mm += v;
    std::printf("| %d | %zu | %.1f | %.3f | %.3f | %.3f |\n", alpha, times.size(),
                vm / times.size(), mm / times.size(), bench::median(times),
                *std::max_element(times.begin(), times.end()));
  }
}
