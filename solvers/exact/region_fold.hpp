// The result of a search over regions (orbital branching, split regions), folded one region at
// a time in region order, so that both report status, bound and message the same way.
//
// Rules: the incumbent is the cheapest region optimum, the earlier on ties (a region replaces
// it only when strictly cheaper); the whole is closed only when every region closed (optimal or
// infeasible) and none was left unsearched; the bound is the least bound of the regions not
// proved infeasible and of the parts left unsearched; the message is the first reason a region
// or the fold stopped. Statistics are summed with add_region (search_statistics.hpp).
// Costs: O(1) per region plus the copy of an improving selection.
#pragma once

#include <limits>
#include <string>

#include "instances/base/deadline.hpp"
#include "solvers/exact/node_search.hpp"
#include "solvers/exact/search_outcome.hpp"

namespace osvp {

struct RegionFold {
  SearchOutcome incumbent;  // has_selection, columns, objective
  bool closed = true;
  double bound = std::numeric_limits<double>::infinity();
  std::string message;
  SearchStatistics statistics;

  // One region's search, started at `offset` seconds on the caller's clock.
  void add(const SearchResult& region, double offset);
  // A part not searched (the clock, or a stop at the first solution), with a bound valid for it.
  void add_unsearched(double bound_of_part, const std::string& why);
  // The Solution of the whole (back end "exact") with the statistics; time_to_proof and seconds
  // on `clock`.
  SearchResult finish(const SolverOptions& options, const Deadline& clock) &&;
};

}  // namespace osvp
