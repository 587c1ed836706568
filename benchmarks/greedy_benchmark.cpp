// Greedy on every instance of known-optima.tsv: rows, columns, objective, best known, gap, time.
// Usage: osvp_bench_greedy [--repeats N]   (median time of N runs, default 5)
#include <cmath>
#include <cstdio>

#include "analysis/verification/checked_solve.hpp"
#include "benchmarks/bench_support.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/greedy.hpp"

int main(int argc, char** argv) {
  using namespace osvp;
  int repeats = 5;
  CLI::App app(
      "Greedy on every instance of known-optima.tsv: objective, gap to the best known, time",
      "osvp_bench_greedy");
  bench::add_repeats_option(app, repeats, "median time of N runs");
  bench::parse_command_line(app, argc, argv);
  std::printf(
      "| instance | rows | columns | greedy | best known | gap %% | time ms (median of %d) |\n",
      repeats);
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  std::vector<double> gaps;
  for (const auto& k : bench::known_optima()) {
    const Instance in = read_instance(bench::data_file("benchmarks/" + k.file));
    GreedyBackend greedy;
    Solution s;
    const double t = bench::median_seconds(repeats, [&] { s = solve_checked(greedy, in, {}); });
    const double gap = 100.0 * (s.objective - k.best) / k.best;
    gaps.push_back(gap);
    std::printf("| %s | %d | %d | %.0f | %.0f%s | %.2f | %.2f |\n", k.name.c_str(), in.num_rows(),
                in.num_columns(), s.objective, k.best, k.proven ? "" : " (BKS)", gap, 1000 * t);
  }
  double mean = 0;
  for (double g : gaps) mean += g;
  std::printf("\nmean gap %.2f %% over %zu instances\n", mean / static_cast<double>(gaps.size()),
              gaps.size());
}
