cmake_minimum_required(VERSION 3.25)
project(osvp VERSION 0.1.0 LANGUAGES CXX)

# The pipeline, one library per stage; each links only the stages before it:
#   instances (mesh -> visibility -> instance, file formats) -> formulations (alpha, filter,
#   start view, beta, presolve) -> solvers (back ends) -> analysis (checker, beta search, path,
#   outputs, studies) -> app (the `osvp` command).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OSVP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OSVP_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(OSVP_BUILD_TESTS "Build the test suite" ON)
option(OSVP_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(OSVP_BUILD_PYTHON "Build the Python module (import osvp; pybind11)" ON)

# The Python module links the static stage libraries into a shared object.
if(OSVP_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)  # GCC 12 false positives in std::string concatenation
endif()
if(OSVP_FUZZ)
  # Coverage instrumentation for libFuzzer in every library, plus ASan and UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OSVP_SANITIZE)
  # OSVP_SANITIZED lets timing tests allow for the sanitizers' slowdown of the code around the
  # back ends (formulation, presolve, checker); the limits themselves are tested unchanged.
  add_compile_definitions(OSVP_SANITIZED=1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(assimp REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(embree 3 REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATHS /usr/include/suitesparse REQUIRED)
# CaDiCaL (libcadical-dev ships a static library and its C++ header only).
find_library(CADICAL_LIBRARY cadical REQUIRED)
find_path(CADICAL_INCLUDE_DIR cadical.hpp REQUIRED)

# Version and commit recorded in every output: the commit header is regenerated at every build
# (cmake/git_commit.cmake), so it names the commit the binaries were built from.
set(OSVP_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set(OSVP_GIT_COMMIT_HEADER ${OSVP_GENERATED_DIR}/osvp_git_commit.hpp)
set(OSVP_GIT_COMMIT_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${OSVP_GIT_COMMIT_HEADER} -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake)
execute_process(COMMAND ${OSVP_GIT_COMMIT_COMMAND})
add_custom_target(osvp_git_commit COMMAND ${OSVP_GIT_COMMIT_COMMAND}
                  BYPRODUCTS ${OSVP_GIT_COMMIT_HEADER} VERBATIM)

# Every target includes headers by their path from the repository root ("solvers/greedy.hpp").
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(instances)
add_subdirectory(formulations)
add_subdirectory(solvers)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(paper)

if(OSVP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(OSVP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(OSVP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(OSVP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
