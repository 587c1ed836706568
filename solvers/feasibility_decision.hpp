// Is there a feasible selection? Decided with a proof either way by alternating two complete
// methods on growing budgets.
//
// Round r = 0, 1, ...: CDCL (solvers/cdcl_backend.hpp, CdclDecision: resumed where it stopped,
// with the clauses it learnt) for kDecisionConflicts x 4^r more conflicts, then the exact node
// search (solvers/exact/node_search.hpp, stopped at its first solution; restarted each round)
// for kDecisionNodes x 4^r nodes. The first answer ends it: a selection (checked by the caller
// like every solution) or a proof of infeasibility.
// Why: neither method is the faster on every model. Clause learning proves most of the beta
// search's infeasibilities faster, but not all of them, and it is slow to find the feasible
// selections that the heuristic check missed, where branch-and-bound's LP guides it. Alternating
// costs at most about twice the faster method's time plus the other's share, whichever it is
// (measurements: docs/cli.md, "Exact proofs").
// Determinism: budgets count conflicts and nodes, never seconds, so the answer and the
// selection are the same bits on every run; the time limit and the interrupt only stop it
// ("unknown", never "infeasible").
// Costs: the CNF once (solvers/cdcl_backend.hpp), then the rounds; the restarts of the node
// search add at most a third to its share (4^r budgets).
#pragma once

#include <cstdint>

#include "solvers/backend.hpp"

namespace osvp {

inline constexpr std::int64_t kDecisionConflicts = 2000;
inline constexpr std::int64_t kDecisionNodes = 16;

// A Backend so that the beta search probes it like any other; not in the registry (`osvp solve
// --solver cdcl` and `exact` are its two halves). Solution::options records which method
// decided ("decided_by": cdcl or branch-and-bound) and statistics the rounds.
class FeasibilityDecider final : public Backend {
 public:
  [[nodiscard]] std::string name() const override { return "decide"; }
  [[nodiscard]] bool is_exact() const override { return true; }
  [[nodiscard]] bool concurrent_solves() const override { return true; }
  Solution solve(const Instance& model, const SolverOptions& options) override;
};

}  // namespace osvp
