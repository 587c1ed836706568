#include "solvers/backend.hpp"

#include "instances/base/error.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/cbc_backend.hpp"
#include "solvers/cdcl_backend.hpp"
#include "solvers/greedy.hpp"
#include "solvers/local_search.hpp"
#include "solvers/lp/lp_ipopt.hpp"

namespace osvp {
namespace {

struct Entry {
  BackendInfo info;
  std::unique_ptr<Backend> (*make)();
};

template <class T>
std::unique_ptr<Backend> make_one() {
  return std::make_unique<T>();
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {{"greedy", "cost per unit of needed coverage, then redundancy removal", false},
       &make_one<GreedyBackend>},
      {{"exact", "own LP-based branch-and-bound (proves optimality and infeasibility)", true},
       &make_one<BranchAndBoundBackend>},
      {{"cbc", "COIN-OR CBC through its library (reference exact solver)", true},
       &make_one<CbcBackend>},
      {{"cdcl",
        "CaDiCaL on a CNF encoding (proves feasibility and infeasibility; minimizes equal costs)",
        true},
       &make_one<CdclBackend>},
      {{"lp-ipopt",
        "LP relaxation by Ipopt, certified dual bound, threshold and randomized rounding", false},
       &make_one<LpIpoptBackend>},
      {{"local-search",
        "weighting local search from greedy (RWLS-style; a swap search on small models with "
        "conflicts)",
        false},
       &make_one<LocalSearchBackend>},
  };
  return entries;
}

}  // namespace

std::vector<BackendInfo> available_backends() {
  std::vector<BackendInfo> out;
  for (const auto& e : registry()) out.push_back(e.info);
  return out;
}

std::unique_ptr<Backend> make_backend(const std::string& name) {
  std::string known;
  for (const auto& e : registry()) {
    if (e.info.name == name) return e.make();
    known += (known.empty() ? "" : ", ") + e.info.name;
  }
  throw InputError("unknown solver '" + name + "' (known: " + known + ")");
}

}  // namespace osvp
