# libFuzzer targets (configure with the `fuzz` preset: clang-14, OSVP_FUZZ=ON).
# The libraries are instrumented for coverage (fuzzer-no-link) and checked by ASan + UBSan.
# One target per reader of fuzz_readers.cpp; scripts/fuzz.sh runs every fuzz_* built here.
set(OSVP_FUZZ_TARGETS native orlib_rows orlib_rail steiner matrix_market view_file solution_json
    transforms_json study)
foreach(target ${OSVP_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_readers.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE OSVP_FUZZ_TARGET="${target}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE osvp_analysis)
endforeach()
