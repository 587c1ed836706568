// The one interface every back end implements, and the registry that picks one by name.
//
// Options live in one struct (as in HiGHS) so that the command line, studies and the beta search
// pass them through unchanged; a back end ignores what does not apply to it and reports the
// options it used in Solution::options.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "instances/instance.hpp"
#include "solvers/solution.hpp"

namespace osvp {

struct SolverOptions {
  double time_limit_seconds = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 1;
  int verbosity = 0;  // 0 quiet, 1 summary on stderr, 2 progress
  int threads = 1;
  // Local search: stop after this many moves (< 0: no budget).
  std::int64_t move_budget = -1;
  // Exact back ends: return as soon as a feasible selection is known (status "feasible" unless
  // it is also proved optimal). Feasibility probes of the beta search use it.
  bool stop_at_first_solution = false;
  // Exact back ends: a known feasible selection to start from (e.g. from the local search).
  std::optional<std::vector<ColumnIndex>> initial_solution = std::nullopt;
  // Set asynchronously (Ctrl-C): every back end returns its best result promptly.
  const std::atomic<bool>* interrupt = nullptr;
};

class Backend {
 public:
  virtual ~Backend() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  // True when the back end can prove optimality and infeasibility (exact, cbc).
  [[nodiscard]] virtual bool is_exact() const = 0;
  // True when solve() keeps no state in the object, so that two solves may run at once on one
  // back end (the beta search overlaps two probes on two cores). False unless a back end says so.
  [[nodiscard]] virtual bool concurrent_solves() const { return false; }
  virtual Solution solve(const Instance& model, const SolverOptions& options) = 0;
};

struct BackendInfo {
  std::string name;
  std::string description;
  bool exact;
};

std::vector<BackendInfo> available_backends();
// Throws InputError naming the known back ends if `name` is not one of them.
std::unique_ptr<Backend> make_backend(const std::string& name);

}  // namespace osvp
