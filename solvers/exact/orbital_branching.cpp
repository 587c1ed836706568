#include "solvers/exact/orbital_branching.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "instances/selection_check.hpp"
#include "solvers/cover_state.hpp"
#include "solvers/exact/node_search.hpp"
#include "solvers/exact/region_fold.hpp"
#include "solvers/exact/search_outcome.hpp"
#include "solvers/greedy.hpp"
#include "solvers/symmetry.hpp"

namespace osvp {
namespace {

// A bound on the chain's length, so that its symmetry searches end even when each level
// removes little of the group (the chain stops earlier once no orbit of two or more free
// columns is left).
constexpr std::int32_t kMaxOrbitalLevels = 32;
// The chain may take kSymmetrySeconds or kSymmetryTimeShare of the limit, whichever is less:
// a model without symmetry pays at most that for finding none.
constexpr double kSymmetrySeconds = 3.0;
constexpr double kSymmetryTimeShare = 0.1;
// Larger models are not searched for symmetry: on rail507 (63009 columns, many of them twins)
// the first path alone, one refinement per twin, used the whole 3 s without a generator.
constexpr std::int32_t kMaxSymmetryColumns = 10000;
// The whole model's LP bound (the bound of regions not run) may take this share of the time,
// so that a large model still gets to its regions.
constexpr double kWholeLpTimeShare = 0.2;

// The chain's state while it grows: the columns fixed to zero so far.
struct ChainState {
  explicit ChainState(std::int32_t n)
      : colours(static_cast<std::size_t>(n), 0), zero(static_cast<std::size_t>(n), 0) {}
  ColumnVector<std::int32_t> colours;  // 1: fixed to zero (the symmetry search's colouring)
  ColumnVector<char> zero;
  std::vector<Fixing> zeros;
  std::vector<OrbitalRegion> ones_regions;
};

// The union-find root of j's orbit: its smallest member, the orbit's representative.
ColumnIndex orbit_of(const SymmetryGroup& group, ColumnIndex j) {
  return ColumnIndex(group.orbit[static_cast<std::size_t>(j.value())]);
}

// Columns a row forces to one once the `zero` columns are out (its other columns equal its
// demand).
ColumnVector<char> forced_ones(const Instance& model, const ColumnVector<char>& zero) {
  ColumnVector<char> one(static_cast<std::size_t>(model.num_columns()), 0);
  for (RowIndex i : index_range<RowIndex>(model.num_rows())) {
    std::int32_t left = 0;
    for (ColumnIndex j : model.matrix.columns_of(i)) left += zero[j] ? 0 : 1;
    if (left == model.demand[i])
      for (ColumnIndex j : model.matrix.columns_of(i))
        if (!zero[j]) one[j] = 1;
  }
  return one;
}

// The representative of the largest orbit of free columns (two or more), none when every
// orbit is a single column.
std::optional<ColumnIndex> largest_orbit(const Instance& model, const SymmetryGroup& group,
                                         const ColumnVector<char>& zero) {
  const ColumnVector<char> one = forced_ones(model, zero);
  ColumnVector<std::int32_t> size(static_cast<std::size_t>(model.num_columns()), 0);
  for (ColumnIndex j : index_range<ColumnIndex>(model.num_columns()))
    if (!zero[j] && !one[j] && !model.is_fixed(j)) ++size[orbit_of(group, j)];
  const auto largest = std::max_element(size.begin(), size.end());
  if (*largest < 2) return std::nullopt;
  return ColumnIndex(static_cast<std::int32_t>(largest - size.begin()));
}

// One level: the region "whole orbit at one" is kept, the chain goes on with x_j = 0.
void branch_on_orbit(const SymmetryGroup& group, ColumnIndex representative, ChainState& state) {
  OrbitalRegion all_one{state.zeros};
  for (ColumnIndex j : index_range<ColumnIndex>(state.zero.size()))
    if (orbit_of(group, j) == representative && !state.zero[j]) all_one.fixings.push_back({j, 1});
  state.ones_regions.push_back(std::move(all_one));
  state.zeros.push_back({representative, 0});
  state.zero[representative] = 1;
  state.colours[representative] = 1;
}

}  // namespace

OrbitalChain orbital_chain(const Instance& model, const Deadline& clock) {
  const Deadline timer;
  OrbitalChain chain;
  const std::int32_t n = model.num_columns();
  if (n > kMaxSymmetryColumns) return chain;
  ChainState state(n);
  const Deadline budget(
      std::max(0.0, std::min(kSymmetrySeconds, kSymmetryTimeShare * clock.remaining())),
      clock.interrupt_flag());
  std::int32_t& levels = chain.statistics.orbital_levels;
  for (std::int32_t level = 0; level < kMaxOrbitalLevels && !budget.expired(); ++level) {
    SymmetryOptions options;
    options.time_limit_seconds = budget.remaining();
    options.interrupt = clock.interrupt_flag();
    const SymmetryGroup group = find_column_symmetries(model, state.colours.raw(), options);
    if (level == 0)
      chain.statistics.symmetry_generators = static_cast<std::int64_t>(group.generators.size());
    if (group.generators.empty()) break;
    const std::optional<ColumnIndex> representative = largest_orbit(model, group, state.zero);
    if (!representative) break;
    branch_on_orbit(group, *representative, state);
    ++levels;
  }
  if (levels > 0) {
    chain.regions.push_back(OrbitalRegion{state.zeros});
    for (auto r = state.ones_regions.rbegin(); r != state.ones_regions.rend(); ++r)
      chain.regions.push_back(std::move(*r));
  }
  chain.statistics.symmetry_seconds = timer.elapsed();
  return chain;
}

namespace {

// An incumbent before any region, so that a time limit still returns one: the caller's start
// solution when it is feasible, else greedy.
void start_incumbent(const Instance& model, const SolverOptions& options, const Deadline& clock,
                     SearchOutcome& incumbent) {
  if (options.initial_solution) {
    if (const std::optional<double> cost = cost_if_feasible(model, *options.initial_solution)) {
      incumbent.columns = *options.initial_solution;
      std::sort(incumbent.columns.begin(), incumbent.columns.end());
      incumbent.objective = *cost;
      incumbent.has_selection = true;
      return;
    }
  }
  CoverState state(model);
  const GreedyResult g = complete_greedily(state, &clock);
  if (g.feasible) {
    incumbent.columns = g.columns;
    incumbent.objective = g.cost;
    incumbent.has_selection = true;
  }
}

// Solves one region from the incumbent and folds its result into `fold`.
void solve_region(const Instance& model, const SolverOptions& options, const OrbitalRegion& region,
                  const Deadline& clock, RegionFold& fold) {
  SolverOptions sub = options;
  sub.time_limit_seconds = clock.remaining();
  if (fold.incumbent.has_selection) sub.initial_solution = fold.incumbent.columns;
  const double offset = clock.elapsed();
  fold.add(NodeSearch(model, sub, region.fixings).run(), offset);
}

}  // namespace

RegionsResult solve_orbital_regions(const Instance& model, const SolverOptions& options,
                                    const OrbitalChain& chain, const Deadline& clock) {
  SolverOptions whole = options;
  whole.time_limit_seconds = kWholeLpTimeShare * clock.remaining();
  const double everywhere = root_lp_bound(model, whole);
  RegionFold fold;
  start_incumbent(model, options, clock, fold.incumbent);
  for (const OrbitalRegion& region : chain.regions) {
    if (clock.expired() || (options.stop_at_first_solution && fold.incumbent.has_selection)) {
      fold.add_unsearched(everywhere, why_unfinished(clock, options, true));
      break;
    }
    solve_region(model, options, region, clock, fold);
  }
  SearchResult whole_result = std::move(fold).finish(options, clock);
  RegionsResult result;
  result.solution = std::move(whole_result.solution);
  result.statistics = whole_result.statistics;
  result.statistics.root_bound = everywhere;
  result.statistics.max_depth += chain.statistics.orbital_levels;
  return result;
}

}  // namespace osvp
