#include "solvers/exact/split_regions.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <thread>

#include "solvers/exact/region_fold.hpp"
#include "solvers/exact/search_outcome.hpp"

namespace osvp {
namespace {

// What one region's search ended with, and when it started on the caller's clock.
struct RegionRun {
  SearchResult result;
  double offset = 0.0;
  bool ran = false;
};

// Phase 2's shared inputs.
struct Regions {
  const Instance& model;
  SolverOptions options;  // with phase 1's incumbent as the initial solution
  const std::vector<std::vector<Fixing>>& fixings;
  const Pseudocosts& pseudocosts;
  const Deadline& clock;
};

// Runs region t = next++ until none is left or the clock expires.
void work(const Regions& regions, std::atomic<std::size_t>& next, std::vector<RegionRun>& runs) {
  for (std::size_t t = next++; t < regions.fixings.size(); t = next++) {
    if (regions.clock.expired()) return;
    SolverOptions sub = regions.options;
    sub.time_limit_seconds = regions.clock.remaining();
    runs[t].offset = regions.clock.elapsed();
    NodeSearchStart start;
    start.root_fixings = regions.fixings[t];
    start.pseudocosts = &regions.pseudocosts;
    start.root_heuristics = false;
    runs[t].result = NodeSearch(regions.model, sub, std::move(start)).run();
    runs[t].ran = true;
  }
}

std::vector<RegionRun> run_regions(const Regions& regions, std::int32_t threads) {
  std::vector<RegionRun> runs(regions.fixings.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> helpers;
  const auto workers = std::min<std::size_t>(static_cast<std::size_t>(threads), runs.size());
  for (std::size_t w = 1; w < workers; ++w)
    helpers.emplace_back([&] { work(regions, next, runs); });
  work(regions, next, runs);
  for (std::thread& t : helpers) t.join();
  return runs;
}

// Folds the regions into phase 1's result, in region order (header). Phase 1's bound already
// covers the regions left unsearched.
SearchResult combine(SearchResult first, const std::vector<RegionRun>& runs,
                     const SolverOptions& options, const Deadline& clock) {
  RegionFold fold;
  const Solution& p = first.solution;
  fold.incumbent.has_selection = has_solution(p.status);
  fold.incumbent.columns = p.columns;
  fold.incumbent.objective = p.objective;
  fold.bound = p.lower_bound;
  fold.statistics = first.statistics;
  for (const RegionRun& run : runs) {
    if (run.ran)
      fold.add(run.result, run.offset);
    else
      fold.add_unsearched(std::numeric_limits<double>::infinity(),
                          why_unfinished(clock, options, fold.incumbent.has_selection));
  }
  return std::move(fold).finish(options, clock);
}

}  // namespace

SearchResult search_split(const Instance& model, const SolverOptions& options,
                          const Deadline& clock, std::int64_t first_nodes) {
  SolverOptions first_options = options;
  first_options.time_limit_seconds = clock.remaining();
  NodeSearch first(model, first_options, stopping_after(first_nodes));
  SearchResult result = first.run();
  if (result.open_nodes.empty()) return result;
  Regions regions{.model = model,
                  .options = options,
                  .fixings = result.open_nodes,
                  .pseudocosts = first.pseudocosts(),
                  .clock = clock};
  if (has_solution(result.solution.status))
    regions.options.initial_solution = result.solution.columns;
  const std::vector<RegionRun> runs = run_regions(regions, options.threads);
  return combine(std::move(result), runs, options, clock);
}

}  // namespace osvp
