# Benchmark programs: each prints a Markdown table (speed and quality targets live here, not in tests).
function(osvp_benchmark name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE osvp_analysis CLI11::CLI11)
  target_compile_definitions(${name} PRIVATE OSVP_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
                                                    OSVP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

osvp_benchmark(osvp_bench_greedy greedy_benchmark.cpp)
osvp_benchmark(osvp_bench_exact exact_benchmark.cpp)
osvp_benchmark(osvp_bench_lp lp_benchmark.cpp)
osvp_benchmark(osvp_bench_path path_benchmark.cpp)
osvp_benchmark(osvp_bench_visibility visibility_benchmark.cpp)
osvp_benchmark(osvp_bench_exact_views view_planning_exact_benchmark.cpp)
osvp_benchmark(osvp_bench_plan plan_benchmark.cpp)
osvp_benchmark(osvp_bench_local_search local_search_benchmark.cpp)
osvp_benchmark(osvp_bench_local_search_views local_search_views_benchmark.cpp)
osvp_benchmark(osvp_bench_capture capture_benchmark.cpp)
