// The local search on the OR-Library and Steiner instances of known-optima.tsv: best known,
// found, gap, time and move of the best, moves per second; then the targets of issue 6.
//
// Usage: osvp_bench_local_search [--time-limit S] [--unicost-time-limit S] [--seed N]
//                                [--filter REGEX] [--standins]
//   --time-limit S          seconds per weighted instance (default 2)
//   --unicost-time-limit S  seconds per unicost instance (Steiner, scpcyc, scpclr, scpe;
//                           default 10, or S when only --time-limit is given)
//   --seed N                seed of the search (default 1; the 3 s runs of --standins use N + 1)
//   --filter REGEX          only instances whose name matches (std::regex_match)
//   --standins              instead: synthetic view-planning stand-ins (tests/
//                           synthetic_view_planning.hpp, 144 views, alpha 1-7, two betas each)
//                           at 0.1 s against the same search run for 3 s with another seed; the
//                           reference is the better of the two runs, not a proved optimum.
//   --compare               instead: the search before and after core pricing (before:
//                           Lagrangian pricing with full subgradient steps, the configuration
//                           of issue 18's start; after: the defaults, LocalSearchOptions::
//                           core_pricing) side by side in one run, at --limits (default 2,10)
//                           seconds of thread CPU time, seeds --seeds (default 1-5) on the
//                           instances matching --large (default rail, scpcyc, scpclr, stn,
//                           scpnr) and --small-seeds (default 1-1) on the others: best, median,
//                           gap of the median to the best known, median time to best,
//                           Lagrangian bound; a run stops early at a proved optimum of
//                           known-optima.tsv (it cannot improve on it), or when the search
//                           proves optimality itself.
// Every result passes the independent checker (solve_checked). The search runs to the time
// limit (or stops earlier when it proves optimality), so "time to best" is when the best was
// found, on one run with the given seed.
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <string>

#include "analysis/verification/checked_solve.hpp"
#include "benchmarks/bench_support.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/local_search.hpp"
#include "tests/synthetic_view_planning.hpp"

namespace {

using namespace osvp;

struct Args {
  double weighted_limit = 2.0;
  double unicost_limit = 10.0;
  std::uint64_t seed = 1;
  std::string filter = ".*";
  bool standins = false;
  bool compare = false;
  std::vector<double> limits = {2.0, 10.0};
  std::uint64_t first_seed = 1, last_seed = 5;
  std::uint64_t first_small_seed = 1, last_small_seed = 1;
  std::string large = "rail.*|scpcyc.*|scpclr.*|stn.*|scpnr.*";
};

bool parse_seeds(const std::string& text, const char* flag, std::uint64_t& lo, std::uint64_t& hi) {
  int a = 0, b = 0;
  if (!bench::parse_alpha_range(text, a, b)) {
    std::fprintf(stderr,
                 "osvp_bench_local_search: error: %s must be LO-HI with 1 <= LO <= HI, not '%s'\n",
                 flag, text.c_str());
    return false;
  }
  lo = static_cast<std::uint64_t>(a);
  hi = static_cast<std::uint64_t>(b);
  return true;
}

Args parse(int argc, char** argv) {
  Args args;
  CLI::App app("The local search on the OR-Library and Steiner instances of known-optima.tsv",
               "osvp_bench_local_search");
  const CLI::Option* weighted =
      bench::add_time_limit_option(app, args.weighted_limit, "seconds per weighted instance");
  const CLI::Option* unicost =
      app.add_option("--unicost-time-limit", args.unicost_limit,
                     "seconds per unicost instance (Steiner, scpcyc, scpclr, scpe; default 10, or "
                     "--time-limit when only that is given)")
          ->type_name("S")
          ->check(bench::positive_number());
  bench::add_seed_option(app, args.seed,
                         "seed of the search (the 3 s runs of --standins use N + 1)");
  bench::add_filter_option(app, args.filter,
                           "only instances whose name matches (std::regex_match)");
  app.add_flag("--standins", args.standins,
               "instead: synthetic view-planning stand-ins at 0.1 s against 3 s with another seed");
  app.add_flag("--compare", args.compare,
               "instead: without and with Lagrangian pricing, side by side (thread CPU time)");
  app.add_option("--limits", args.limits, "--compare: seconds of thread CPU time per run")
      ->delimiter(',')
      ->check(bench::positive_number())
      ->capture_default_str();
  std::string seeds = "1-5", small_seeds = "1-1";
  app.add_option("--seeds", seeds, "--compare: seeds LO-HI of the --large instances")
      ->capture_default_str();
  app.add_option("--small-seeds", small_seeds, "--compare: seeds LO-HI of the other instances")
      ->capture_default_str();
  app.add_option("--large", args.large, "--compare: instances (regex) run with --seeds")
      ->capture_default_str();
  bench::parse_command_line(app, argc, argv);
  if (!parse_seeds(seeds, "--seeds", args.first_seed, args.last_seed) ||
      !parse_seeds(small_seeds, "--small-seeds", args.first_small_seed, args.last_small_seed))
    std::exit(2);
  if (weighted->count() > 0 && unicost->count() == 0) args.unicost_limit = args.weighted_limit;
  return args;
}

bool is_unicost_kind(const std::string& kind) {
  return kind == "unicost" || kind == "steiner";
}

// Instances of the weighted target (scp4*-scp6*, A-D).
bool in_weighted_target(const std::string& name) {
  return std::regex_match(name, std::regex("scp[4-6][0-9]+|scp[a-d][0-9]+"));
}

Solution run(const Instance& in, double seconds, std::uint64_t seed) {
  SolverOptions options;
  options.seed = seed;
  options.time_limit_seconds = seconds;
  LocalSearchBackend backend;
  return solve_checked(backend, in, options);
}

void print_targets(const std::vector<double>& target_gaps,
                   const std::map<std::string, double>& found) {
  std::printf("\n");
  if (!target_gaps.empty()) {
    double mean = 0;
    for (double g : target_gaps) mean += g;
    mean /= static_cast<double>(target_gaps.size());
    std::printf("weighted target (scp4-6, A-D, %zu instances): mean gap %.3f %% (<= 0.5 %%): %s\n",
                target_gaps.size(), mean, mean <= 0.5 ? "met" : "MISSED");
  }
  const std::vector<std::pair<std::string, double>> unicost_targets = {
      {"stn81", 61},     {"stn135", 103},   {"stn243", 198},  {"scpcyc06", 60}, {"scpcyc07", 144},
      {"scpcyc08", 342}, {"scpcyc09", 772}, {"scpclr10", 25}, {"scpclr11", 23}};
  for (const auto& [name, target] : unicost_targets) {
    const auto it = found.find(name);
    if (it == found.end()) continue;
    std::printf("unicost target %s <= %.0f: found %.0f: %s\n", name.c_str(), target, it->second,
                it->second <= target ? "met" : "MISSED");
  }
}

void known_optima_table(const Args& args) {
  const std::regex pattern(args.filter);
  std::printf("local search, seed %llu, %.3g s per weighted and %.3g s per unicost instance\n\n",
              static_cast<unsigned long long>(args.seed), args.weighted_limit, args.unicost_limit);
  std::printf(
      "| instance | rows | columns | best known | greedy | found | gap %% | time to best s | "
      "move of best | moves/s | status |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  std::vector<double> target_gaps;
  std::map<std::string, double> found;
  for (const auto& k : bench::known_optima()) {
    if (!std::regex_match(k.name, pattern)) continue;
    const Instance in = read_instance(bench::data_file("benchmarks/" + k.file));
    const Solution s =
        run(in, is_unicost_kind(k.kind) ? args.unicost_limit : args.weighted_limit, args.seed);
    const double gap = has_solution(s.status) ? 100.0 * (s.objective - k.best) / k.best : NAN;
    if (in_weighted_target(k.name)) target_gaps.push_back(gap);
    found[k.name] = s.objective;
    std::printf("| %s | %d | %d | %.0f%s | %.0f | %.0f | %.2f | %.3f | %.0f | %.3g | %s |\n",
                k.name.c_str(), in.num_rows(), in.num_columns(), k.best, k.proven ? "" : " (BKS)",
                s.statistic("start_objective", NAN), s.objective, gap,
                s.statistic("seconds_to_best"), s.statistic("move_of_best"),
                s.statistic("moves_per_second"), status_name(s.status).c_str());
    std::fflush(stdout);
  }
  print_targets(target_gaps, found);
}

void standin_table(const Args& args) {
  // Near the largest beta at which each alpha is still feasible on these stand-ins.
  const double betas[8][2] = {{0, 0},     {3.1, 3.3}, {2.3, 2.5}, {1.8, 2.0},
                              {1.7, 1.9}, {1.3, 1.5}, {1.1, 1.3}, {1.0, 1.2}};
  std::printf("synthetic view-planning stand-ins: 0.1 s (seed %llu) against 3 s (seed %llu)\n\n",
              static_cast<unsigned long long>(args.seed),
              static_cast<unsigned long long>(args.seed + 1));
  std::printf(
      "| instance | rows | conflicts | greedy | 0.1 s | time to best s | moves/s | 3 s | reached "
      "|\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  int reached = 0, total = 0;
  for (std::uint64_t s = 1; s <= 3; ++s) {
    for (std::int32_t alpha = 1; alpha <= 7; ++alpha) {
      for (double beta : betas[alpha]) {
        const Instance in =
            testing::view_planning_stand_in({.seed = s, .alpha = alpha, .beta = beta});
        if (!std::regex_match(in.name, std::regex(args.filter))) continue;
        const Solution fast = run(in, 0.1, args.seed);
        const Solution slow = run(in, 3.0, args.seed + 1);
        const double reference = std::min(fast.objective, slow.objective);
        const bool ok = has_solution(fast.status) && fast.objective <= reference;
        reached += ok;
        ++total;
        std::printf("| %s | %d | %zu | %.0f | %.0f | %.4f | %.3g | %.0f | %s |\n", in.name.c_str(),
                    in.num_rows(), in.conflicts.size(), fast.statistic("start_objective", NAN),
                    fast.objective, fast.statistic("seconds_to_best"),
                    fast.statistic("moves_per_second"), slow.objective, ok ? "yes" : "no");
        std::fflush(stdout);
      }
    }
  }
  std::printf("\n0.1 s reached the better of both runs on %d of %d stand-ins\n", reached, total);
}

struct CompareRow {
  double best = NAN, median = NAN, median_seconds_to_best = NAN, bound = NAN;
  int at_best_known = 0;
};

CompareRow compare_runs(const Instance& in, const bench::KnownOptimum& k, double limit, bool after,
                        std::uint64_t first_seed, std::uint64_t last_seed) {
  LocalSearchOptions defaults;
  defaults.clock = LocalSearchClock::kThreadCpu;
  defaults.core_pricing = after;
  if (k.proven) defaults.target_objective = k.best;
  LocalSearchBackend backend(defaults);
  std::vector<double> found, to_best, bounds;
  CompareRow row;
  for (std::uint64_t seed = first_seed; seed <= last_seed; ++seed) {
    SolverOptions options;
    options.seed = seed;
    options.time_limit_seconds = limit;
    const Solution s = solve_checked(backend, in, options);
    const double objective = has_solution(s.status) ? s.objective : INFINITY;
    found.push_back(objective);
    to_best.push_back(s.statistic("seconds_to_best"));
    bounds.push_back(s.lower_bound);
    row.at_best_known += objective <= k.best + 1e-9;
  }
  row.best = *std::min_element(found.begin(), found.end());
  row.median = bench::median(found);
  row.median_seconds_to_best = bench::median(to_best);
  row.bound = *std::max_element(bounds.begin(), bounds.end());
  return row;
}

void compare_table(const Args& args) {
  const std::regex pattern(args.filter), large(args.large);
  std::printf(
      "local search before (full subgradient steps) and after core pricing, thread CPU time "
      "limits, seeds %llu-%llu on the instances matching '%s', %llu-%llu on the others; a run "
      "stops at a proved optimum\n\n",
      static_cast<unsigned long long>(args.first_seed),
      static_cast<unsigned long long>(args.last_seed), args.large.c_str(),
      static_cast<unsigned long long>(args.first_small_seed),
      static_cast<unsigned long long>(args.last_small_seed));
  std::printf(
      "| instance | best known | limit s | method | best | median | median gap %% | "
      "at best known | median time to best s | lower bound |\n");
  std::printf("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& k : bench::known_optima()) {
    if (!std::regex_match(k.name, pattern)) continue;
    const bool is_large = std::regex_match(k.name, large);
    const std::uint64_t lo = is_large ? args.first_seed : args.first_small_seed;
    const std::uint64_t hi = is_large ? args.last_seed : args.last_small_seed;
    const Instance in = read_instance(bench::data_file("benchmarks/" + k.file));
    for (double limit : args.limits) {
      for (const bool after : {false, true}) {
        const CompareRow r = compare_runs(in, k, limit, after, lo, hi);
        std::printf(
            "| %s | %.0f%s | %.3g | %s | %.0f | %.1f | %.2f | %d/%llu | %.3f | %.1f |\n",
            k.name.c_str(), k.best, k.proven ? "" : " (BKS)", limit, after ? "after" : "before",
            r.best, r.median, 100.0 * (r.median - k.best) / k.best, r.at_best_known,
            static_cast<unsigned long long>(hi - lo + 1), r.median_seconds_to_best, r.bound);
        std::fflush(stdout);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  if (args.compare) {
    compare_table(args);
  } else if (args.standins) {
    standin_table(args);
  } else {
    known_optima_table(args);
  }
  return 0;
}
