// Own branch-and-bound versus CBC, side by side in one process, on the OR-Library and Steiner
// instances of known-optima.tsv: time, nodes, status, objective, and the geometric-mean time
// ratio own/CBC over the instances both solve to optimality.
//
// Usage: osvp_bench_exact [--filter REGEX] [--time-limit S] [--cbc-time-limit S] [--repeats N]
//   --filter REGEX      only instances whose name matches (std::regex_search; default
//                       ^(scp[456]|scp[abcd]))
//   --time-limit S      seconds per solve, own and CBC (default 60)
//   --cbc-time-limit S  CBC's own limit (default: --time-limit), for instances only our back end
//                       proves in minutes (NRE, NRF): CBC then ends "feasible" and no ratio is
//                       taken
//   --repeats N         median time of N runs of each back end, alternating (default 1)
#include <cmath>
#include <cstdio>
#include <regex>

#include "analysis/verification/checked_solve.hpp"
#include "benchmarks/bench_support.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/cbc_backend.hpp"

int main(int argc, char** argv) {
  using namespace osvp;
  std::string filter = "^(scp[456]|scp[abcd])";
  double time_limit = 60, cbc_time_limit = -1;
  int repeats = 1;
  CLI::App app("Own branch-and-bound versus CBC on the OR-Library and Steiner instances",
               "osvp_bench_exact");
  bench::add_filter_option(app, filter, "only instances whose name matches (std::regex_search)");
  bench::add_time_limit_option(app, time_limit, "seconds per solve, own and CBC");
  app.add_option("--cbc-time-limit", cbc_time_limit,
                 "CBC's own limit (default: --time-limit), for instances only our back end proves "
                 "in minutes (NRE, NRF)")
      ->type_name("S")
      ->check(bench::positive_number());
  bench::add_repeats_option(app, repeats, "median time of N runs of each back end, alternating");
  bench::parse_command_line(app, argc, argv);
  if (cbc_time_limit < 0) cbc_time_limit = time_limit;
  const std::regex pattern(filter);
  std::printf(
      "| instance | optimum | own status | own obj | own s | own nodes | cbc status | cbc obj | "
      "cbc s | cbc nodes | own/cbc |\n");
  std::printf("|---|---:|---|---:|---:|---:|---|---:|---:|---:|---:|\n");
  std::vector<double> ratios;
  int own_proved = 0, cbc_proved = 0, correct = 0, total = 0;
  for (const auto& k : bench::known_optima()) {
    if (!std::regex_search(k.name, pattern)) continue;
    const Instance in = read_instance(bench::data_file("benchmarks/" + k.file));
    SolverOptions options;
    options.time_limit_seconds = time_limit;
    SolverOptions cbc_options = options;
    cbc_options.time_limit_seconds = cbc_time_limit;
    BranchAndBoundBackend own;
    CbcBackend cbc;
    std::vector<double> own_t, cbc_t;
    Solution a, b;
    for (int r = 0; r < repeats; ++r) {  // alternate so both see the same machine state
      own_t.push_back(bench::seconds_of([&] { a = solve_checked(own, in, options); }));
      cbc_t.push_back(bench::seconds_of([&] { b = solve_checked(cbc, in, cbc_options); }));
    }
    const double ta = bench::median(own_t), tb = bench::median(cbc_t);
    ++total;
    own_proved += a.status == SolveStatus::kOptimal;
    cbc_proved += b.status == SolveStatus::kOptimal;
    correct += a.status == SolveStatus::kOptimal && a.objective == k.best;
    const bool both = a.status == SolveStatus::kOptimal && b.status == SolveStatus::kOptimal;
    if (both) ratios.push_back(ta / tb);
    std::printf("| %s | %.0f | %s | %.0f | %.3f | %.0f | %s | %.0f | %.3f | %.0f | %s |\n",
                k.name.c_str(), k.best, status_name(a.status).c_str(), a.objective, ta,
                a.statistic("nodes"), status_name(b.status).c_str(), b.objective, tb,
                b.statistic("nodes"), both ? std::to_string(ta / tb).substr(0, 5).c_str() : "-");
    std::fflush(stdout);
  }
  std::printf(
      "\nown proved %d/%d (%d equal to the known optimum), cbc proved %d/%d; geometric-mean time "
      "ratio own/cbc "
      "over %zu instances both proved: %.3f (time limit %.0f s, cbc %.0f s, median of %d)\n",
      own_proved, total, correct, cbc_proved, total, ratios.size(), bench::geometric_mean(ratios),
      time_limit, cbc_time_limit, repeats);
}
