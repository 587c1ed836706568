# Stage 3: back ends that solve a formulated model, behind one interface (backend.hpp).
add_library(osvp_solvers STATIC
  backend.cpp
  branch_and_bound.cpp
  cbc_backend.cpp
  cdcl_backend.cpp
  column_core.cpp
  core_pricing.cpp
  cover_moves.cpp
  cover_state.cpp
  exact/clique_cover.cpp
  exact/domain_propagator.cpp
  exact/node_lp.cpp
  exact/node_search.cpp
  exact/node_search_branching.cpp
  exact/node_search_heuristics.cpp
  exact/orbital_branching.cpp
  exact/pseudocosts.cpp
  exact/region_fold.cpp
  exact/row_independence_proof.cpp
  exact/search_outcome.cpp
  exact/search_statistics.cpp
  exact/split_regions.cpp
  feasibility_decision.cpp
  greedy.cpp
  independence_bound.cpp
  lp/covering_lp.cpp
  lp/dual_simplex.cpp
  lp/sparse_lp.cpp
  lagrangian.cpp
  local_search.cpp
  solution.cpp
  lp/lp_ipopt.cpp
  lp/lp_rounding.cpp
  postsolve.cpp
  swap_search.cpp
  symmetry.cpp
  solve_in_child.cpp
)
target_link_libraries(osvp_solvers PUBLIC osvp_formulations PRIVATE PkgConfig::CBC PkgConfig::IPOPT
                      ${CADICAL_LIBRARY})
target_include_directories(osvp_solvers SYSTEM PRIVATE ${CADICAL_INCLUDE_DIR})
