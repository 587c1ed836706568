#include "solvers/exact/region_fold.hpp"

#include <algorithm>

namespace osvp {

void RegionFold::add(const SearchResult& region, double offset) {
  const Solution& r = region.solution;
  const bool region_closed =
      r.status == SolveStatus::kOptimal || r.status == SolveStatus::kInfeasible;
  closed = closed && region_closed;
  if (!region_closed && message.empty()) message = r.message;
  if (r.status != SolveStatus::kInfeasible) bound = std::min(bound, r.lower_bound);
  const bool improved =
      has_solution(r.status) && (!incumbent.has_selection || r.objective < incumbent.objective);
  add_region(statistics, region.statistics, offset, incumbent.has_selection, improved);
  if (improved) {
    incumbent.columns = r.columns;
    incumbent.objective = r.objective;
    incumbent.has_selection = true;
  }
}

void RegionFold::add_unsearched(double bound_of_part, const std::string& why) {
  closed = false;
  bound = std::min(bound, bound_of_part);
  if (message.empty()) message = why;
}

SearchResult RegionFold::finish(const SolverOptions& options, const Deadline& clock) && {
  SearchOutcome outcome = std::move(incumbent);
  outcome.closed = closed;
  // Closed with a selection: every region's optimum is at least the incumbent's cost.
  outcome.bound = closed && outcome.has_selection ? outcome.objective : bound;
  outcome.unfinished = outcome.has_selection ? message : why_unfinished(clock, options, false);
  outcome.infeasible = kProvedInfeasible;
  SearchResult out;
  out.solution = solution_from(std::move(outcome));
  out.solution.backend = "exact";
  out.solution.seed = options.seed;
  out.statistics = statistics;
  out.statistics.time_to_proof = closed ? clock.elapsed() : -1.0;
  out.solution.seconds = clock.elapsed();
  return out;
}

}  // namespace osvp
