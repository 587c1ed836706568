#include "solvers/branch_and_bound.hpp"

#include "instances/base/deadline.hpp"
#include "solvers/exact/node_search.hpp"
#include "solvers/exact/orbital_branching.hpp"
#include "solvers/exact/row_independence_proof.hpp"
#include "solvers/exact/split_regions.hpp"

namespace osvp {

Solution BranchAndBoundBackend::solve(const Instance& model, const SolverOptions& options) {
  const Deadline clock(options.time_limit_seconds, options.interrupt);
  if (std::optional<Solution> proof = infeasible_by_row_independence(model, options, clock))
    return *proof;
  const OrbitalChain chain = orbital_chain(model, clock);
  if (chain.regions.empty()) {
    SolverOptions rest = options;
    rest.time_limit_seconds = clock.remaining();
    // Two or more threads: a first search, then its open nodes at once (split_regions.hpp).
    const bool split = options.threads >= 2 && !options.stop_at_first_solution;
    SearchResult result = split ? search_split(model, rest, clock) : NodeSearch(model, rest).run();
    write_statistics(result.statistics, rest.time_limit_seconds, LazyRowsKey::kReport,
                     result.solution);
    // Without regions the search ran with no orbital branching: 0 levels and 0 generators used,
    // whatever the group found (a group whose orbits hold no two free columns branches on none).
    write_statistics(SymmetryStatistics{0, 0, chain.statistics.symmetry_seconds}, result.solution);
    result.solution.seconds = clock.elapsed();
    return result.solution;
  }
  RegionsResult result = solve_orbital_regions(model, options, chain, clock);
  write_statistics(result.statistics, options.time_limit_seconds, LazyRowsKey::kOmit,
                   result.solution);
  write_statistics(chain.statistics, result.solution);
  return result.solution;
}

}  // namespace osvp
