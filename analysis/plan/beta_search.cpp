#include "analysis/plan/beta_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <memory>
#include <thread>

#include "analysis/json_values.hpp"
#include "analysis/verification/checked_solve.hpp"
#include "formulations/distance_constraints.hpp"
#include "instances/base/deadline.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"
#include "solvers/cdcl_backend.hpp"
#include "solvers/feasibility_decision.hpp"
#include "solvers/greedy.hpp"
#include "solvers/local_search.hpp"

namespace osvp {

std::string beta_search_mode_name(BetaSearchMode mode) {
  return std::string(name_of(kBetaSearchModeNames, mode));
}

std::string beta_probe_order_name(BetaProbeOrder order) {
  return std::string(name_of(kBetaProbeOrderNames, order));
}

std::optional<BetaProbeOrder> beta_probe_order_from_name(const std::string& name) {
  return value_of(kBetaProbeOrderNames, name);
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

// The final optimum at candidate `index`, solved on a second thread from `start` while the back
// end decides the candidate above (BetaSearchOptions::speculative_final). The thread sees only
// its own cancel flag; take() passes the user's interrupt on while it waits, and the destructor
// cancels and waits, so no thread outlives the search.
class SpeculativeFinal {
 public:
  using Solve = std::function<ProbeOutcome(const std::atomic<bool>* cancel)>;
  SpeculativeFinal(std::int64_t index, std::vector<ColumnIndex> start, const Solve& solve)
      : index_(index), start_(std::move(start)) {
    outcome_ = std::async(std::launch::async, solve, &cancel_);
  }
  SpeculativeFinal(const SpeculativeFinal&) = delete;
  SpeculativeFinal& operator=(const SpeculativeFinal&) = delete;
  ~SpeculativeFinal() {
    cancel_ = true;
    if (outcome_.valid()) outcome_.wait();
  }

  // True when this is the final solve the search asks for: the same candidate and start.
  [[nodiscard]] bool matches(std::int64_t index, const std::vector<ColumnIndex>& start) const {
    return index == index_ && start == start_;
  }
  // Waits for the outcome (rethrows what the solve threw).
  ProbeOutcome take(const std::atomic<bool>* interrupt) {
    while (outcome_.wait_for(std::chrono::milliseconds(2)) != std::future_status::ready)
      if (interrupt != nullptr && interrupt->load()) cancel_ = true;
    return outcome_.get();
  }

 private:
  std::int64_t index_;
  std::vector<ColumnIndex> start_;
  std::atomic<bool> cancel_{false};
  std::future<ProbeOutcome> outcome_;
};

}  // namespace

namespace {

// The note on probes that ended without a solution or a proof.
void note_unknowns(const std::vector<std::string>& unknown_betas, bool found,
                   BetaSearchResult& result) {
  if (unknown_betas.empty()) return;
  std::string list;
  for (const auto& b : unknown_betas) list += (list.empty() ? "" : ", ") + b;
  result.note =
      "probes without a solution or proof (time limit, or a heuristic's move budget) at beta " +
      list +
      (found ? ": the beta found is feasible but may not be the largest"
             : ": no feasible beta found, none proved infeasible");
}

std::string expired_note(const Deadline& clock, bool found) {
  return std::string(clock.interrupted() ? "interrupted" : "total time limit reached") +
         (found ? ": the beta found is feasible but may not be the largest"
                : ": no feasible beta found, none proved infeasible");
}

// The paper's order: a binary search, every probe by the back end.
void search_bisect(const Instance& raw, const FormulationOptions& base, Backend& backend,
                   const SolverOptions& solver_options, const BetaSearchOptions& options,
                   const std::vector<double>& candidates, const Deadline& clock,
                   BetaSearchResult& result, std::optional<ProbeOutcome>& best, std::int64_t& hi) {
  // Invariant: candidates[lo] is feasible (or lo = -1), candidates[hi] is not (or hi = size).
  std::int64_t lo = -1;
  std::vector<std::string> unknown_betas;
  while (hi - lo > 1) {
    if (clock.expired()) {
      result.decided = false;
      result.note = expired_note(clock, best.has_value());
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
  note_unknowns(unknown_betas, best.has_value(), result);
}

bool can_speculate(const Backend& backend, const BetaSearchOptions& options) {
  return options.speculative_final && backend.concurrent_solves() &&
         std::thread::hardware_concurrency() >= 2;
}

// The candidate of the final solve, and whether it is needed: a carried selection known optimal
// at its own beta needs none.
std::int64_t final_index(const ProbeOutcome& best, std::int64_t hi) {
  return std::min<std::int64_t>(best.probe.reach, hi - 1);
}
bool final_needed(const ProbeOutcome& best, double final_beta) {
  return best.solution.status != SolveStatus::kOptimal || final_beta != best.probe.beta;
}

// The final solve: the optimum at `beta`, started from the carried selection.
ProbeOutcome run_final(const Instance& raw, const FormulationOptions& base, Backend& backend,
                       const SolverOptions& effort, const BetaSearchOptions& options,
                       const Deadline& clock, const std::vector<ColumnIndex>& start, double beta,
                       const std::atomic<bool>* interrupt) {
  SolverOptions o = effort;
  o.threads = std::max(o.threads, options.final_threads);
  o.initial_solution = start;
  o.interrupt = interrupt;
  return run_probe(raw, base, beta, backend, o, options, clock);
}

// Starts the final solve at candidates[lo] (lo: the largest candidate known feasible) on a second
// thread, when it is needed; the back end is about to decide lo + 1.
std::unique_ptr<SpeculativeFinal> speculate_final(const Instance& raw,
                                                  const FormulationOptions& base, Backend& backend,
                                                  const SolverOptions& effort,
                                                  const BetaSearchOptions& options,
                                                  const std::vector<double>& candidates,
                                                  const Deadline& clock, const ProbeOutcome& best,
                                                  std::int64_t lo) {
  const double beta = candidates[static_cast<std::size_t>(lo)];
  if (!final_needed(best, beta)) return nullptr;
  // The start is copied: the search may replace `best` while this thread runs.
  auto solve = [&raw, &base, &backend, &effort, &options, &clock, start = best.solution.columns,
                beta](const std::atomic<bool>* cancel) {
    return run_final(raw, base, backend, effort, options, clock, start, beta, cancel);
  };
  return std::make_unique<SpeculativeFinal>(lo, best.solution.columns, solve);
}

// Who probes a candidate of the carry order: the heuristic check while the bisection runs (greedy
// for candidate 0 of a model without conflicts of its own: a plain cover, which greedy decides
// at once, where the local search would spend its moves making the cover cheaper, which no probe
// needs), then the decider of BetaDecider or the search's back end, with a proof. A heuristic
// back end probes every candidate itself.
class CarryProbers {
 public:
  CarryProbers(Backend& backend, const BetaSearchOptions& options)
      : backend_(backend), options_(options), exact_(backend.is_exact()) {}
  [[nodiscard]] BetaProbeMethod method(bool heuristic_step) const {
    if (!exact_) return BetaProbeMethod::kBackend;
    if (heuristic_step) return BetaProbeMethod::kHeuristic;
    return options_.decider == BetaDecider::kBackend ? BetaProbeMethod::kBackend
                                                     : BetaProbeMethod::kDecider;
  }
  Backend& prober(BetaProbeMethod method, bool plain_cover) {
    switch (method) {
      case BetaProbeMethod::kHeuristic:
        return plain_cover ? static_cast<Backend&>(greedy_) : heuristic_;
      case BetaProbeMethod::kDecider:
        return options_.decider == BetaDecider::kCdcl ? static_cast<Backend&>(cdcl_) : alternate_;
      case BetaProbeMethod::kBackend:
        break;
    }
    return backend_;
  }

 private:
  Backend& backend_;
  const BetaSearchOptions& options_;
  bool exact_;
  LocalSearchBackend heuristic_;
  GreedyBackend greedy_;
  CdclBackend cdcl_;
  FeasibilityDecider alternate_;
};

// The carry order (header): heuristic bisection, reach jumps, a proof just above the largest
// known feasible candidate.
void search_carry(const Instance& raw, const FormulationOptions& base, Backend& backend,
                  const SolverOptions& solver_options, const BetaSearchOptions& options,
                  const std::vector<double>& candidates, const Deadline& clock,
                  BetaSearchResult& result, std::optional<ProbeOutcome>& best, std::int64_t& hi,
                  std::unique_ptr<SpeculativeFinal>& speculation) {
  CarryProbers probers(backend, options);
  const bool exact = backend.is_exact();
  // Invariants: candidates[lo] is feasible (best holds a selection feasible there, or lo = -1);
  // candidates[hi] is infeasible (or hi = size); the heuristic failed at soft_hi (or soft_hi =
  // hi). lo < soft_hi <= hi.
  std::int64_t lo = -1, soft_hi = hi;
  std::vector<std::string> unknown_betas;
  auto take = [&](ProbeOutcome&& outcome, std::int64_t t) {
    const std::int32_t reach =
        selection_reach(candidates, raw.view_positions, outcome.solution.columns);
    outcome.probe.reach = std::max<std::int32_t>(reach, static_cast<std::int32_t>(t));
    result.probes.push_back(outcome.probe);
    const std::int64_t new_lo = std::min<std::int64_t>(outcome.probe.reach, hi - 1);
    // A selection that reaches further, or as far and cheaper, is the one to carry.
    if (!best || new_lo > lo ||
        (new_lo == lo && outcome.solution.objective < best->solution.objective))
      best = std::move(outcome);
    lo = std::max(lo, new_lo);
  };
  while (lo + 1 < hi) {
    if (clock.expired()) {
      result.decided = false;
      result.note = expired_note(clock, best.has_value());
      break;
    }
    const bool heuristic_step = lo + 1 < soft_hi && (exact ? options.heuristic_moves > 0 : true);
    const std::int64_t t = !heuristic_step ? lo + 1 : lo < 0 ? 0 : lo + (soft_hi - lo) / 2;
    const double beta = candidates[static_cast<std::size_t>(t)];
    SolverOptions probe_options = solver_options;
    probe_options.stop_at_first_solution = true;
    if (best) probe_options.initial_solution = best->solution.columns;
    if (!heuristic_step && lo >= 0 && best && can_speculate(backend, options))
      speculation = speculate_final(raw, base, backend, solver_options, options, candidates, clock,
                                    *best, lo);
    // Candidate 0 adds no distance constraints (CarryProbers).
    const BetaProbeMethod method = probers.method(heuristic_step);
    Backend& by = probers.prober(method, t == 0 && raw.conflicts.empty());
    if (method == BetaProbeMethod::kHeuristic) probe_options.move_budget = options.heuristic_moves;
    ProbeOutcome outcome = run_probe(raw, base, beta, by, probe_options, options, clock);
    outcome.probe.method = method;
    const SolveStatus status = outcome.solution.status;
    if (has_solution(status)) {
      take(std::move(outcome), t);
      if (!heuristic_step) {
        soft_hi = hi;         // the heuristic missed here: let it try above again
        speculation.reset();  // and the final solve moves up with lo
      }
      continue;
    }
    result.probes.push_back(outcome.probe);
    if (status == SolveStatus::kInfeasible) {  // a proof (back end or presolve)
      hi = soft_hi = t;
    } else if (heuristic_step && exact) {
      soft_hi = t;  // no claim: the back end decides later
    } else {
      result.decided = false;
      unknown_betas.push_back(format_double(beta));
      hi = soft_hi = t;
    }
  }
  note_unknowns(unknown_betas, best.has_value(), result);
}

}  // namespace

std::int32_t selection_reach(const std::vector<double>& candidates,
                             const std::vector<Eigen::Vector3d>& view_positions,
                             const std::vector<ColumnIndex>& selection) {
  double smallest = std::numeric_limits<double>::infinity();
  const ColumnVector<double> nearest = nearest_candidate_distances(view_positions);
  for (std::size_t a = 0; a < selection.size(); ++a)
    for (std::size_t b = a + 1; b < selection.size(); ++b)
      smallest = std::min(smallest,
                          conflict_threshold(view_positions, nearest, selection[a], selection[b]));
  // candidates[0] = 0 means no distance constraints at all, feasible for any covering selection.
  const auto above = std::lower_bound(candidates.begin() + 1, candidates.end(), smallest);
  return static_cast<std::int32_t>(above - candidates.begin()) - 1;
}

std::int32_t BetaSearchResult::backend_probes() const {
  return static_cast<std::int32_t>(std::count_if(probes.begin(), probes.end(), [](const auto& p) {
    return p.method == BetaProbeMethod::kBackend;
  }));
}
std::int32_t BetaSearchResult::decider_probes() const {
  return static_cast<std::int32_t>(std::count_if(probes.begin(), probes.end(), [](const auto& p) {
    return p.method == BetaProbeMethod::kDecider;
  }));
}
std::int32_t BetaSearchResult::heuristic_probes() const {
  return static_cast<std::int32_t>(std::count_if(probes.begin(), probes.end(), [](const auto& p) {
    return p.method == BetaProbeMethod::kHeuristic;
  }));
}
std::int32_t BetaSearchResult::infeasibility_proofs() const {
  return static_cast<std::int32_t>(std::count_if(probes.begin(), probes.end(), [](const auto& p) {
    return p.status == SolveStatus::kInfeasible;
  }));
}
std::int32_t BetaSearchResult::optimality_proofs() const {
  return static_cast<std::int32_t>(std::count_if(probes.begin(), probes.end(), [](const auto& p) {
    return p.status == SolveStatus::kOptimal;
  }));
}

BetaSearchResult search_beta(const Instance& raw, const FormulationOptions& base, Backend& backend,
                             const SolverOptions& solver_options,
                             const BetaSearchOptions& options) {
  if (raw.view_positions.empty())
    throw InputError("instance " + raw.name +
                     " has no view positions: the beta search needs view geometry");
  const Deadline clock(options.total_time_limit_seconds, solver_options.interrupt);
  BetaSearchResult result;
  result.heuristic = !backend.is_exact();
  SolverOptions effort = solver_options;
  if (result.heuristic && effort.move_budget < 0)
    effort.move_budget = options.heuristic_backend_moves;
  const std::vector<double> candidates = beta_candidates(options.mode, raw.view_positions);
  std::int64_t hi = static_cast<std::int64_t>(candidates.size());
  std::optional<ProbeOutcome> best;
  std::unique_ptr<SpeculativeFinal> speculation;
  const bool carry = options.order == BetaProbeOrder::kCarry && !options.optimal_probes &&
                     (result.heuristic || options.heuristic_moves > 0);
  result.order = carry ? BetaProbeOrder::kCarry : BetaProbeOrder::kBisect;
  result.decider = carry && !result.heuristic ? options.decider : BetaDecider::kBackend;
  if (carry)
    search_carry(raw, base, backend, effort, options, candidates, clock, result, best, hi,
                 speculation);
  else
    search_bisect(raw, base, backend, effort, options, candidates, clock, result, best, hi);
  result.next_candidate = hi < static_cast<std::int64_t>(candidates.size())
                              ? candidates[static_cast<std::size_t>(hi)]
                              : std::numeric_limits<double>::infinity();
  if (result.heuristic)
    result.note += std::string(result.note.empty() ? "" : "; ") + "heuristic search: back end '" +
                   backend.name() + "' cannot prove infeasibility";
  if (best && !options.optimal_probes) {
    // The final solve: the optimum at the largest feasible beta, started from the carried
    // selection. In the carry order that selection may come from a smaller candidate (its reach
    // is the larger one), so the final model is formulated anew; a final solve that ends without
    // a solution leaves the result at the probe's own beta and model.
    const double final_beta =
        carry ? candidates[static_cast<std::size_t>(final_index(*best, hi))] : best->probe.beta;
    const bool needed = final_needed(*best, final_beta);
    if (speculation &&
        !(needed && speculation->matches(final_index(*best, hi), best->solution.columns)))
      speculation.reset();  // cancelled: not the final solve the search needs
    if (needed && !clock.expired()) {
      ProbeOutcome final =
          speculation ? speculation->take(solver_options.interrupt)
                      : run_final(raw, base, backend, effort, options, clock,
                                  best->solution.columns, final_beta, solver_options.interrupt);
      speculation.reset();
      result.probes.push_back(final.probe);
      if (final.solution.status == SolveStatus::kInfeasible)
        throw std::logic_error("internal: beta " + format_double(final_beta) +
                               " was shown feasible but the final solve proved it infeasible");
      if (has_solution(final.solution.status) &&
          (final.solution.objective <= best->solution.objective || final_beta != best->probe.beta))
        best = std::move(final);
    }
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
  nlohmann::ordered_json j;
  j["mode"] = beta_search_mode_name(mode);
  j["found"] = result.found;
  j["beta"] = result.found ? number_or_null(result.beta) : nullptr;
  j["next_candidate"] = number_or_null(result.next_candidate);
  j["decided"] = result.decided;
  j["heuristic"] = result.heuristic;
  j["note"] = result.note;
  j["seconds"] = result.seconds;
  j["order"] = beta_probe_order_name(result.order);
  j["decider"] = std::string(name_of(kBetaDeciderNames, result.decider));
  j["backend_probes"] = result.backend_probes();
  j["decider_probes"] = result.decider_probes();
  j["heuristic_probes"] = result.heuristic_probes();
  j["infeasibility_proofs"] = result.infeasibility_proofs();
  j["optimality_proofs"] = result.optimality_proofs();
  auto& probes = j["probes"] = nlohmann::ordered_json::array();
  for (const auto& p : result.probes) {
    probes.push_back({{"beta", p.beta},
                      {"conflicts", p.conflicts},
                      {"status", status_name(p.status)},
                      {"objective", number_or_null(p.objective)},
                      {"lower_bound", number_or_null(p.lower_bound)},
                      {"views", p.views},
                      {"seconds", p.seconds},
                      {"method", std::string(name_of(kBetaProbeMethodNames, p.method))}});
  }
  return j;
}

}  // namespace osvp
