# The test suite: GoogleTest, one executable, every test registered with ctest.
add_executable(osvp_tests
  test_support.cpp
  child_process_test.cpp
  conflict_graph_test.cpp
  enum_names_test.cpp
  checker_test.cpp
  data_root_test.cpp
  cli_test.cpp
  cover_state_test.cpp
  beta_search_test.cpp
  exact_test.cpp
  independence_bound_test.cpp
  symmetry_test.cpp
  external_solvers_test.cpp
  formats_test.cpp
  greedy_test.cpp
  instance_test.cpp
  distance_constraints_test.cpp
  formulation_test.cpp
  formulation_cli_test.cpp
  presolve_test.cpp
  lp_ipopt_test.cpp
  path_test.cpp
  plan_test.cpp
  robot_frame_test.cpp
  statistics_test.cpp
  mesh_test.cpp
  views_test.cpp
  visibility_test.cpp
  voxels_test.cpp
  lagrangian_test.cpp
  local_search_test.cpp
  capture_test.cpp
  degradation_test.cpp
  evaluation_test.cpp
  image_metrics_test.cpp
  radiance_field_test.cpp
  test_views_test.cpp
  reconstruction_evaluation_test.cpp
  evaluate_cli_test.cpp
  study_test.cpp
  bad_input_catalogue_test.cpp
  time_limit_test.cpp
  cbc_limits_test.cpp
)
target_link_libraries(osvp_tests PRIVATE osvp_analysis GTest::gtest GTest::gtest_main PkgConfig::STB)
target_compile_definitions(osvp_tests PRIVATE
  OSVP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  OSVP_BINARY="$<TARGET_FILE:osvp>")
add_dependencies(osvp_tests osvp)
include(GoogleTest)
gtest_discover_tests(osvp_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
