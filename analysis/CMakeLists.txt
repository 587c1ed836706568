# Stage 4: verification, beta search, global path, plan outputs, evaluation and studies.
add_library(osvp_analysis STATIC
  beta_search.cpp
  statistics/descriptive.cpp
  plan/plan_outputs.cpp
  plan/planner.cpp
  plan/robot_frame.cpp
  capture/capture.cpp
  capture/png_image.cpp
  capture/ray_caster.cpp
  capture/transforms_json.cpp
  checked_solve.cpp
  checker.cpp
  evaluation/coverage_proxies.cpp
  path/edge_cost.cpp
  path/open_path.cpp
  path/path_branch_and_bound.cpp
  path/path_costs.cpp
  path/path_dynamic_programming.cpp
  path/path_heuristic.cpp
  path/path_one_tree.cpp
  path/path_reduced_cost.cpp
  solution_file.cpp
  versions.cpp
  study/csv.cpp
  study/study_merge.cpp
  study/study_runner.cpp
  study/study_schema.cpp
  study/study_spec.cpp
  study/table_format.cpp
  study/tables.cpp
)
target_compile_definitions(osvp_analysis PRIVATE
  OSVP_OCTOMAP_VERSION="${octomap_VERSION}"
  OSVP_ASSIMP_VERSION="${assimp_VERSION}"
  OSVP_NLOPT_VERSION="${NLopt_VERSION}")
target_link_libraries(osvp_analysis PUBLIC osvp_solvers nlohmann_json::nlohmann_json PRIVATE PkgConfig::IPOPT PkgConfig::CBC PNG::PNG Threads::Threads)
