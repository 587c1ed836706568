// The beta search of the paper's distance constraints: the largest beta that stays feasible.
//
// A larger beta only adds conflicts (pair (v, w) conflicts iff beta >= its threshold b_vw), so
// feasibility is monotone in beta: a selection feasible at beta is feasible at every smaller
// beta, and a proof of infeasibility at beta holds at every larger one.
//
// Two candidate sets:
// - paper grid: {0, 1.0, 1.1, ..., 9.9} (92 values), as the reference code;
// - exact: 0 and the breakpoints of the formulation (the distinct betas at which the conflict
//   set changes), so the result is the true largest feasible conflict set, not a 0.1 grid
//   point: every beta in [beta, next_breakpoint) gives the same model.
//
// Two probe orders:
// - bisect (the paper's): a binary search, every probe solved by the back end.
// - carry (default): results carry across probes. A selection S found at any probe is feasible
//   at every candidate below min_{v,w in S} b_vw (its reach), so the search jumps to the largest
//   such candidate at once. Probes first run a cheap heuristic (local search with
//   heuristic_moves moves, checked like every solution) in a bisection between the largest
//   candidate known feasible and the smallest where the heuristic failed; only then is the one
//   candidate just above the largest known feasible one decided with a proof (by the decider of
//   BetaDecider, or the search's back end): a proof of infeasibility there ends the search,
//   a solution moves it up by its reach. So the exact effort goes to one infeasibility proof
//   (plus one per heuristic miss) and the final optimum, instead of to every probe. Those two
//   solves are independent (the final one starts from the selection already in hand), so they run
//   at once on two threads (speculative_final below).
// Both orders end with the optimum at the largest feasible candidate (started from the cheapest
// selection known to be feasible there) and both give the same beta and optimum: every claim of
// feasibility is a checked selection and every claim of infeasibility a proof of the back end
// (or of presolve).
// Every probe is recorded. A probe that ends without a solution and without a proof (time limit)
// is "unknown": the search then moves down as if it were infeasible, as the authors did with
// Gurobi time-outs, but says so (decided = false) instead of claiming the beta is the largest.
// With a heuristic back end (no infeasibility proofs) the search is labelled heuristic, and a
// probe without a move budget gets heuristic_backend_moves moves instead of running to the time
// limit (a heuristic proves nothing by running longer).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formulations/formulation.hpp"
#include "instances/base/enum_names.hpp"
#include "solvers/backend.hpp"

namespace osvp {

enum class BetaSearchMode { kPaperGrid, kExactBreakpoints };
inline constexpr EnumNames<BetaSearchMode, 2> kBetaSearchModeNames{
    {{BetaSearchMode::kPaperGrid, "grid"}, {BetaSearchMode::kExactBreakpoints, "exact"}}};
std::string beta_search_mode_name(BetaSearchMode mode);

// Table order is the order the command line lists the choices in (the default first).
enum class BetaProbeOrder { kBisect, kCarry };
inline constexpr EnumNames<BetaProbeOrder, 2> kBetaProbeOrderNames{
    {{BetaProbeOrder::kCarry, "carry"}, {BetaProbeOrder::kBisect, "bisect"}}};
std::string beta_probe_order_name(BetaProbeOrder order);
std::optional<BetaProbeOrder> beta_probe_order_from_name(const std::string& name);

// Who decided a probe.
enum class BetaProbeMethod {
  kBackend,    // the back end of the search
  kHeuristic,  // the carry order's heuristic feasibility check (local search)
  kDecider,    // the carry order's decider (BetaDecider::kAlternate or kCdcl)
};
inline constexpr EnumNames<BetaProbeMethod, 3> kBetaProbeMethodNames{
    {{BetaProbeMethod::kBackend, "backend"},
     {BetaProbeMethod::kHeuristic, "heuristic"},
     {BetaProbeMethod::kDecider, "decider"}}};

// Carry order with an exact back end: who decides the candidate just above the largest known
// feasible one (a feasibility question, usually answered "infeasible"). The final optimum is
// always the back end's. Table order is the command line's (the default first).
enum class BetaDecider {
  kAlternate,  // CDCL and branch-and-bound alternating on growing budgets
               // (solvers/feasibility_decision.hpp): the faster of the two on each probe
  kCdcl,       // the CDCL back end alone (solvers/cdcl_backend.hpp)
  kBackend,    // the back end of the search
};
inline constexpr EnumNames<BetaDecider, 3> kBetaDeciderNames{
    {{BetaDecider::kAlternate, "alternate"},
     {BetaDecider::kCdcl, "cdcl"},
     {BetaDecider::kBackend, "backend"}}};

struct BetaProbe {
  double beta = 0;
  std::int64_t conflicts = 0;
  SolveStatus status = SolveStatus::kUnknown;
  double objective = 0;  // +inf without a solution
  double lower_bound = 0;
  std::int32_t views = 0;
  double seconds = 0;
  BetaProbeMethod method = BetaProbeMethod::kBackend;
  std::int32_t reach = -1;  // candidate index the probe's selection reaches (-1: none)
};

struct BetaSearchOptions {
  BetaSearchMode mode = BetaSearchMode::kPaperGrid;
  // Paper: every probe is solved to optimality. Faster and giving the same beta and optimum:
  // probes only decide feasibility (first solution, or a proof of infeasibility) and the final
  // beta alone is solved to optimality.
  bool optimal_probes = true;
  bool presolve = true;
  double total_time_limit_seconds = std::numeric_limits<double>::infinity();
  // The order of probes (see above); optimal_probes, or heuristic_moves = 0 with an exact back
  // end, implies the paper's bisection.
  BetaProbeOrder order = BetaProbeOrder::kCarry;
  // Carry order: local-search moves of the heuristic check before a back-end probe. Measured on
  // 14 public meshes x alpha 1-7: 1000 moves find every feasible probe that 3000 find (the same
  // back-end probes on all 98 plans) at a third of the cost of a failing check.
  std::int64_t heuristic_moves = 1000;
  // A heuristic back end's moves per probe when the solver options set no move budget.
  std::int64_t heuristic_backend_moves = 10000;
  // Carry order with a back end that allows concurrent solves, on a machine with two or more
  // hardware threads: while the back end decides the candidate just above the largest known
  // feasible one, the final optimum at that feasible one runs on a second thread (it is the
  // result whenever the decision is "infeasible", the usual case). The result is the same as
  // without it; a speculation the decision makes useless is cancelled.
  bool speculative_final = true;
  // Carry order with an exact back end: who decides feasibility just above the largest known
  // feasible candidate (see BetaDecider). Both are proofs, so the beta is the same; the carried
  // selection may differ, and with it which of several optima the final solve returns.
  BetaDecider decider = BetaDecider::kAlternate;
  // Threads of the final optimum (at least; the solver options may ask for more). The exact back
  // end splits its proof into regions searched at once (solvers/exact/split_regions.hpp), with
  // the same bits for any count above 1: 2 on every machine, so that a plan is the same
  // everywhere (one core runs both threads in turn).
  std::int32_t final_threads = 2;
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
  BetaProbeOrder order = BetaProbeOrder::kBisect;  // the order that ran
  BetaDecider decider = BetaDecider::kBackend;  // who decided (the option: carry, exact back end)
  std::string note;
  double seconds = 0;

  // Probes by the back end, by the decider and by the heuristic check; proofs: probes proved
  // infeasible (by the back end, the decider or presolve) and proved optimal.
  [[nodiscard]] std::int32_t backend_probes() const;
  [[nodiscard]] std::int32_t decider_probes() const;
  [[nodiscard]] std::int32_t heuristic_probes() const;
  [[nodiscard]] std::int32_t infeasibility_proofs() const;
  [[nodiscard]] std::int32_t optimality_proofs() const;
};

// The largest index t with candidates[t] below every pairwise conflict threshold of `selection`
// (candidates ascending, candidates[0] = 0): the selection, feasible at some candidate, is
// feasible at every candidate up to t. Exposed for tests.
std::int32_t selection_reach(const std::vector<double>& candidates,
                             const std::vector<Eigen::Vector3d>& view_positions,
                             const std::vector<ColumnIndex>& selection);

// The candidates of a mode, ascending.
std::vector<double> beta_candidates(BetaSearchMode mode,
                                    const std::vector<Eigen::Vector3d>& view_positions);

// Searches the largest feasible beta for `raw` formulated with `base` (its beta is ignored).
BetaSearchResult search_beta(const Instance& raw, const FormulationOptions& base, Backend& backend,
                             const SolverOptions& solver_options, const BetaSearchOptions& options);

// Probes and outcome as JSON (the solution itself is written by solution_to_json).
nlohmann::ordered_json beta_search_to_json(const BetaSearchResult& result, BetaSearchMode mode);

}  // namespace osvp
