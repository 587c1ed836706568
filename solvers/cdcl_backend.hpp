// The CDCL back end ("cdcl"): the model as a CNF formula, decided by CaDiCaL.
//
// Model (solvers/backend.hpp): A x >= d, x_a + x_b <= 1 for conflicts, fixed columns at 1,
// x binary. The formula, one Boolean x_j per column:
//   x_j                                   for every fixed column j
//   -x_a v -x_b                           for every conflict (a, b)
//   x_{j1} v ... v x_{jk}                 for every row of demand 1 over columns j1..jk
//   r_{k,d}, with r_{t,e} -> r_{t-1,e} v x_{jt} and r_{t,e} -> r_{t-1,e} v r_{t-1,e-1}
//                                         for every row of demand d > 1 (a sequential counter:
//                                         r_{t,e} only if at least e of its first t columns)
// A satisfying assignment is a feasible selection; "unsatisfiable" is a proof that none exists.
// With equal costs the back end also minimizes: a second counter u_{t,e} over all columns
// (u_{t,e} if at least e of the first t columns are chosen), and solves again under the
// assumption -u_{n,k} (fewer than k columns) for k = the size of the best selection, until that
// is unsatisfiable: then the best is optimal. Unequal costs are not minimized (the result is
// "feasible").
//
// Why: the beta search's hard probes ask only whether a candidate beta is feasible, and most are
// infeasible. Clause learning proves those from the conflicts between the rows' counters, where
// LP-based branch-and-bound must first close a large LP gap (on the view-planning models the LP
// bound is 15-20 percent below the optimum). The minimization is for small models: a global
// cardinality bound is what clause learning handles worst, and the LP bound of branch-and-bound
// is the better tool for optimality proofs.
//
// Costs: the formula has n + sum over rows of demand d > 1 of (row length x d) variables and
// about twice as many clauses; the minimization counter adds n x k. A model whose counters would
// exceed kMaxCounterLiterals is refused by the minimization (status "feasible", with a message),
// never by the decision.
// Limits: the time limit and the interrupt are checked by CaDiCaL's terminator, so a solve stops
// within milliseconds; a stop without an answer is "unknown", never "infeasible".
#pragma once

#include <memory>
#include <vector>

#include "instances/base/deadline.hpp"
#include "solvers/backend.hpp"

namespace osvp {

class CdclBackend final : public Backend {
 public:
  [[nodiscard]] std::string name() const override { return "cdcl"; }
  [[nodiscard]] bool is_exact() const override { return true; }
  // Every solve builds its own solver: nothing is kept in the object.
  [[nodiscard]] bool concurrent_solves() const override { return true; }
  Solution solve(const Instance& model, const SolverOptions& options) override;
};

// One model's formula solved in steps, each resuming with the clauses learnt so far: the CDCL
// half of the alternating feasibility decision (solvers/feasibility_decision.hpp). Budgets count
// conflicts, so the answers are the same bits on every run; the clock only stops a step early.
class CdclDecision {
 public:
  enum class Answer { kFeasible, kInfeasible, kUndecided };
  CdclDecision(const Instance& model, const Deadline& clock);
  ~CdclDecision();
  CdclDecision(const CdclDecision&) = delete;
  CdclDecision& operator=(const CdclDecision&) = delete;
  // At most `conflicts` more conflicts (< 0: no limit); kUndecided at that limit or the clock.
  Answer solve(std::int64_t conflicts);
  // After kFeasible: the assignment's selection without redundant columns, sorted.
  [[nodiscard]] std::vector<ColumnIndex> selection() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The minimization's counter is built only below this many counter variables (n x k).
inline constexpr std::int64_t kMaxCounterLiterals = 20'000'000;

inline constexpr const char* kCdclProvedInfeasible =
    "CDCL (CaDiCaL) proved that no selection satisfies the model";

}  // namespace osvp
