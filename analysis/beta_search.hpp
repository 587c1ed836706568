// The beta search of the paper's distance constraints: the largest beta that stays feasible.
//
// A larger beta only adds conflicts (pair (v, w) conflicts iff beta >= its threshold), so
// feasibility is monotone in beta and a binary search over sorted candidates finds the largest
// feasible one, followed by the optimum at that beta.
//
// Two candidate sets:
// - paper grid: {0, 1.0, 1.1, ..., 9.9} (92 values), as the reference code;
// - exact: 0 and the breakpoints of the formulation (the distinct betas at which the conflict
//   set changes), so the result is the true largest feasible conflict set, not a 0.1 grid
//   point: every beta in [beta, next_breakpoint) gives the same model.
// Every probe is recorded. A probe that ends without a solution and without a proof (time limit)
// is "unknown": the search then moves down as if it were infeasible, as the authors did with
// Gurobi time-outs, but says so (decided = false) instead of claiming the beta is the largest.
// With a heuristic back end (no infeasibility proofs) the search is labelled heuristic.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formulations/formulation.hpp"
#include "solvers/backend.hpp"

namespace osvp {

enum class BetaSearchMode { kPaperGrid, kExactBreakpoints };
std::string beta_search_mode_name(BetaSearchMode mode);  // "grid", "exact"

struct BetaProbe {
  double beta = 0;
  std::int64_t conflicts = 0;
  SolveStatus status = SolveStatus::kUnknown;
  double objective = 0;  // +inf without a solution
  double lower_bound = 0;
  std::int32_t views = 0;
  double seconds = 0;
};

struct BetaSearchOptions {
  BetaSearchMode mode = BetaSearchMode::kPaperGrid;
  // Paper: every probe is solved to optimality. Faster and giving the same beta and optimum:
  // probes only decide feasibility (first solution, or a proof of infeasibility) and the final
  // beta alone is solved to optimality.
  bool optimal_probes = true;
  bool presolve = true;
  double total_time_limit_seconds = std::numeric_limits<double>::infinity();
};

struct BetaSearchResult {
  bool found = false;         // some candidate beta is feasible
  double beta = 0;            // the largest feasible candidate found
  double next_candidate = 0;  // the smallest candidate above it that was not feasible (inf: none)
  Solution solution;          // at `beta`, checked against the formulated model
  FormulatedModel model;      // the formulation at `beta`
  std::vector<BetaProbe> probes;
  bool decided = true;     // every probe that steered the search was proved (no unknowns)
  bool heuristic = false;  // the back end cannot prove infeasibility
  std::string note;
  double seconds = 0;
};

// The candidates of a mode, ascending.
std::vector<double> beta_candidates(BetaSearchMode mode,
                                    const std::vector<Eigen::Vector3d>& view_positions);

// Searches the largest feasible beta for `raw` formulated with `base` (its beta is ignored).
BetaSearchResult search_beta(const Instance& raw, const FormulationOptions& base, Backend& backend,
                             const SolverOptions& solver_options, const BetaSearchOptions& options);

// Probes and outcome as JSON (the solution itself is written by solution_to_json).
nlohmann::ordered_json beta_search_to_json(const BetaSearchResult& result, BetaSearchMode mode);

}  // namespace osvp
