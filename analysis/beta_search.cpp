#include "analysis/beta_search.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/checked_solve.hpp"
#include "formulations/distance_constraints.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"
#include "solvers/deadline.hpp"

namespace osvp {

std::string beta_search_mode_name(BetaSearchMode mode) {
  return mode == BetaSearchMode::kPaperGrid ? "grid" : "exact";
}

std::vector<double> beta_candidates(BetaSearchMode mode,
                                    const std::vector<Eigen::Vector3d>& view_positions) {
  std::vector<double> out{0.0};
  if (mode == BetaSearchMode::kPaperGrid) {
    for (int k = 10; k < 100; ++k) out.push_back(k / 10.0);
    return out;
  }
  for (double b : beta_breakpoints(view_positions))
    if (b > 0) out.push_back(b);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

struct ProbeOutcome {
  BetaProbe probe;
  FormulatedModel model;
  Solution solution;
};

ProbeOutcome run_probe(const Instance& raw, FormulationOptions options, double beta,
                       Backend& backend, SolverOptions solver_options,
                       const BetaSearchOptions& search, const Deadline& clock) {
  options.beta = beta;
  ProbeOutcome out;
  out.model = formulate(raw, options);
  solver_options.time_limit_seconds =
      std::min(solver_options.time_limit_seconds, std::max(0.0, clock.remaining()));
  const Deadline probe_clock;
  out.solution =
      solve_with_presolve_checked(backend, out.model.model, solver_options, search.presolve)
          .solution;
  out.probe.beta = beta;
  out.probe.conflicts = static_cast<std::int64_t>(out.model.model.conflicts.size());
  out.probe.status = out.solution.status;
  out.probe.objective = out.solution.objective;
  out.probe.lower_bound = out.solution.lower_bound;
  out.probe.views = static_cast<std::int32_t>(out.solution.columns.size());
  out.probe.seconds = probe_clock.elapsed();
  return out;
}

}  // namespace

BetaSearchResult search_beta(const Instance& raw, const FormulationOptions& base, Backend& backend,
                             const SolverOptions& solver_options,
                             const BetaSearchOptions& options) {
  if (raw.view_positions.empty())
    throw InputError("instance " + raw.name +
                     " has no view positions: the beta search needs view geometry");
  const Deadline clock(options.total_time_limit_seconds, solver_options.interrupt);
  BetaSearchResult result;
  result.heuristic = !backend.is_exact();
  const std::vector<double> candidates = beta_candidates(options.mode, raw.view_positions);
  // Invariant: candidates[lo] is feasible (or lo = -1), candidates[hi] is not (or hi = size).
  std::int64_t lo = -1, hi = static_cast<std::int64_t>(candidates.size());
  std::optional<ProbeOutcome> best;
  std::vector<std::string> unknown_betas;
  while (hi - lo > 1) {
    if (clock.expired()) {
      result.decided = false;
      result.note = std::string(clock.interrupted() ? "interrupted" : "total time limit reached") +
                    (best ? ": the beta found is feasible but may not be the largest"
                          : ": no feasible beta found, none proved infeasible");
      break;
    }
    // The first probe is beta = 0 (if it is infeasible, no beta is feasible).
    const std::int64_t mid =
        lo < 0 && hi == static_cast<std::int64_t>(candidates.size()) && result.probes.empty()
            ? 0
            : lo + (hi - lo) / 2;
    SolverOptions probe_options = solver_options;
    probe_options.stop_at_first_solution = !options.optimal_probes;
    ProbeOutcome outcome = run_probe(raw, base, candidates[static_cast<std::size_t>(mid)], backend,
                                     probe_options, options, clock);
    result.probes.push_back(outcome.probe);
    if (has_solution(outcome.solution.status)) {
      lo = mid;
      best = std::move(outcome);
    } else {
      if (outcome.solution.status == SolveStatus::kUnknown) {
        result.decided = false;
        unknown_betas.push_back(format_double(candidates[static_cast<std::size_t>(mid)]));
      }
      hi = mid;
    }
  }
  result.next_candidate = hi < static_cast<std::int64_t>(candidates.size())
                              ? candidates[static_cast<std::size_t>(hi)]
                              : std::numeric_limits<double>::infinity();
  if (!unknown_betas.empty()) {
    std::string list;
    for (const auto& b : unknown_betas) list += (list.empty() ? "" : ", ") + b;
    result.note = "probes without a solution or proof (time limit) at beta " + list +
                  (best ? ": the beta found is feasible but may not be the largest"
                        : ": no feasible beta found, none proved infeasible");
  }
  if (result.heuristic)
    result.note += std::string(result.note.empty() ? "" : "; ") + "heuristic search: back end '" +
                   backend.name() + "' cannot prove infeasibility";
  if (best && !options.optimal_probes && best->solution.status == SolveStatus::kFeasible &&
      !clock.expired()) {
    // The final solve: the optimum at the largest feasible beta, started from the probe's solution.
    SolverOptions final_options = solver_options;
    final_options.initial_solution = best->solution.columns;
    ProbeOutcome final =
        run_probe(raw, base, best->probe.beta, backend, final_options, options, clock);
    result.probes.push_back(final.probe);
    if (has_solution(final.solution.status) && final.solution.objective <= best->solution.objective)
      best = std::move(final);
  }
  if (best) {
    result.found = true;
    result.beta = best->probe.beta;
    result.model = std::move(best->model);
    result.solution = std::move(best->solution);
  }
  result.seconds = clock.elapsed();
  return result;
}

nlohmann::ordered_json beta_search_to_json(const BetaSearchResult& result, BetaSearchMode mode) {
  auto number = [](double v) -> nlohmann::ordered_json {
    if (std::isfinite(v)) return v;
    return nullptr;
  };
  nlohmann::ordered_json j;
  j["mode"] = beta_search_mode_name(mode);
  j["found"] = result.found;
  j["beta"] = result.found ? number(result.beta) : nullptr;
  j["next_candidate"] = number(result.next_candidate);
  j["decided"] = result.decided;
  j["heuristic"] = result.heuristic;
  j["note"] = result.note;
  j["seconds"] = result.seconds;
  auto& probes = j["probes"] = nlohmann::ordered_json::array();
  for (const auto& p : result.probes) {
    probes.push_back({{"beta", p.beta},
                      {"conflicts", p.conflicts},
                      {"status", status_name(p.status)},
                      {"objective", number(p.objective)},
                      {"lower_bound", number(p.lower_bound)},
                      {"views", p.views},
                      {"seconds", p.seconds}});
  }
  return j;
}

}  // namespace osvp
