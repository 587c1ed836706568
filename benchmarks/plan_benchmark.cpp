// `osvp plan` end to end over the public meshes at alpha 1-7: views, beta, movement cost (m),
// time per stage and end-to-end time (median of repeats); the end-to-end median over objects at
// alpha 6 is the figure of merit (target: at most 1 s on this 2-core machine).
//
// Usage: osvp_bench_plan [--meshes DIR] [--filter REGEX] [--alphas 1-7] [--repeats 3]
//                        [--views 144|FILE]     (default: Tammes 144, cached, as `osvp plan`)
//                        [--orders carry,bisect]
//   --meshes DIR    the mesh cache of scripts/fetch-meshes.sh (default $OSVP_MESH_CACHE, else
//                   ${XDG_CACHE_HOME:-$HOME/.cache}/osvp/meshes)
//   --filter REGEX  only meshes whose name matches (std::regex_search)
//   --alphas LO-HI  the alphas run in turn
//   --repeats N     median of N runs of every plan
//   --views N|FILE  candidate views: N (Tammes on the hemisphere) or a file of unit vectors
//   --orders LIST   beta probe orders run in turn on every row (the old order, bisect, beside
//                   the new one in one run of one binary; carry-serial is carry with its final
//                   solve after the last probe instead of on a second core); with two, a
//                   row-by-row table of beta and view count. "cpu s" is the process CPU time of the
//                   plan: on a machine shared with builds it is the figure that means the same
//                   work.
#include <cstdio>
#include <ctime>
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

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Row {
  std::string mesh;
  int alpha = 0;
  std::size_t views = 0;
  double beta = 0, end_to_end = 0, cpu = 0;
  std::string status;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace osvp;
  std::string cache = bench::default_mesh_cache(), filter = ".", views = "144";
  std::vector<std::string> orders{"carry"};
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
  app.add_option("--orders", orders,
                 "beta probe orders, each run on every mesh and alpha in turn (carry, "
                 "carry-serial: carry without the speculative final solve on a second core, "
                 "bisect); "
                 "with two, a table compares beta and views row by row")
      ->delimiter(',')
      ->check(CLI::IsMember({"carry", "carry-serial", "bisect"}))
      ->capture_default_str();
  bench::parse_command_line(app, argc, argv);
  const std::regex pattern(filter);
  std::printf(
      "| mesh | alpha | order | views | beta | probes (exact + heuristic) | proofs (infeasible + "
      "optimal) | movement m | instance s | beta search + solve s | path s | end-to-end s | "
      "cpu s | solver |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  std::map<std::string, std::vector<Row>> rows;  // per order, in run order
  for (const auto& mesh : bench::mesh_table(cache)) {
    if (!std::regex_search(mesh.name, pattern)) continue;
    for (int alpha = alpha_lo; alpha <= alpha_hi; ++alpha) {
      for (const std::string& order : orders) {
        PlanOptions o;
        o.mesh = mesh.file;
        o.views = views;
        o.alpha = alpha;
        const bool serial = order == "carry-serial";
        o.beta_probe_order = *beta_probe_order_from_name(serial ? "carry" : order);
        o.speculative_final = !serial;
        std::vector<double> total, cpu, instance, search, path;
        PlanResult plan;
        for (int r = 0; r < repeats; ++r) {
          const double cpu0 = process_cpu_seconds();
          plan = run_plan(o);
          cpu.push_back(process_cpu_seconds() - cpu0);
          double inst = 0, srch = 0, pth = 0;
          for (const auto& t : plan.times) {
            if (t.stage.rfind("beta search", 0) == 0 || t.stage == "solve" ||
                t.stage == "formulate")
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
        Row row{mesh.name,
                alpha,
                plan.views.size(),
                plan.beta,
                bench::median(total),
                bench::median(cpu),
                status_name(plan.solution->status)};
        if (plan.search && !(plan.search->decided && !plan.search->heuristic))
          row.status += " (beta not proved)";
        const BetaSearchResult& b = *plan.search;
        std::printf(
            "| %s | %d | %s | %zu | %.2f | %zu (%d + %d) | %d + %d | %.3f | %.3f | %.3f | %.3f | "
            "%.3f | %.3f | %s |\n",
            mesh.name.c_str(), alpha, order.c_str(), plan.views.size(), plan.beta, b.probes.size(),
            b.backend_probes(), b.heuristic_probes(), b.infeasibility_proofs(),
            b.optimality_proofs(), plan.movement_cost_m(), bench::median(instance),
            bench::median(search), bench::median(path), row.end_to_end, row.cpu,
            row.status.c_str());
        std::fflush(stdout);
        rows[order].push_back(row);
      }
    }
  }
  std::printf(
      "\n| order | alpha | objects | views mean | end-to-end median s | max s | cpu median s | "
      "cpu max s |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& order : orders) {
    std::map<int, std::vector<const Row*>> by_alpha;
    for (const Row& r : rows[order]) by_alpha[r.alpha].push_back(&r);
    std::vector<double> all_wall, all_cpu;
    for (const auto& [alpha, list] : by_alpha) {
      std::vector<double> wall, cpu;
      double vm = 0;
      for (const Row* r : list) {
        wall.push_back(r->end_to_end);
        cpu.push_back(r->cpu);
        vm += static_cast<double>(r->views);
      }
      all_wall.insert(all_wall.end(), wall.begin(), wall.end());
      all_cpu.insert(all_cpu.end(), cpu.begin(), cpu.end());
      std::printf("| %s | %d | %zu | %.1f | %.3f | %.3f | %.3f | %.3f |\n", order.c_str(), alpha,
                  list.size(), vm / static_cast<double>(list.size()), bench::median(wall),
                  *std::max_element(wall.begin(), wall.end()), bench::median(cpu),
                  *std::max_element(cpu.begin(), cpu.end()));
    }
    if (!all_wall.empty())
      std::printf("| %s | all | %zu | | %.3f | %.3f | %.3f | %.3f |\n", order.c_str(),
                  all_wall.size(), bench::median(all_wall),
                  *std::max_element(all_wall.begin(), all_wall.end()), bench::median(all_cpu),
                  *std::max_element(all_cpu.begin(), all_cpu.end()));
  }
  if (orders.size() == 2) {
    const auto& a = rows[orders[0]];
    const auto& b = rows[orders[1]];
    std::printf("\n| mesh | alpha | beta %s | beta %s | views %s | views %s | same |\n",
                orders[0].c_str(), orders[1].c_str(), orders[0].c_str(), orders[1].c_str());
    std::printf("|---|---:|---:|---:|---:|---:|---|\n");
    std::size_t same = 0;
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
      const bool equal = a[k].beta == b[k].beta && a[k].views == b[k].views;
      same += equal ? 1 : 0;
      std::printf("| %s | %d | %.2f | %.2f | %zu | %zu | %s |\n", a[k].mesh.c_str(), a[k].alpha,
                  a[k].beta, b[k].beta, a[k].views, b[k].views, equal ? "yes" : "NO");
    }
    std::printf("\n%zu of %zu rows: same beta and view count\n", same,
                std::min(a.size(), b.size()));
  }
}
