// Helpers shared by the tests: where the test data are, running the osvp binary,
// brute-force optima of small instances and seeded random instances.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "instances/instance.hpp"

namespace osvp::testing {

// Path of a file or folder under tests/data (in the repository). Throws std::runtime_error naming
// the file if it does not exist, so a test that needs it fails at once instead of reading nothing.
std::string data_path(const std::string& relative);
// osvp's own hemisphere view set of n directions (the shipped Tammes set where there is one).
std::vector<Eigen::Vector3d> tammes_directions(int n);
// The same written to a file in the authors' format (one "x y z" per line) under `dir`.
std::string write_tammes_file(int n, const std::string& dir);
std::string source_path(const std::string& relative);
std::string osvp_binary();

// A fresh empty directory for one test, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs a shell command line, capturing stdout and stderr.
CommandResult run_command(const std::string& command_line);
// Runs the osvp binary with the given arguments (already shell-quoted where needed).
CommandResult run_osvp(const std::string& arguments);

void write_text(const std::string& path, const std::string& content);
std::string read_text(const std::string& path);

// Optimum by enumeration (n <= 24), nullopt when infeasible.
std::optional<double> brute_force_optimum(const Instance& instance);

struct RandomInstanceSpec {
  std::int32_t rows = 12;
  std::int32_t columns = 10;
  double density = 0.35;
  std::int32_t max_demand = 2;
  std::int32_t conflicts = 4;
  std::int32_t fixed = 1;
  bool unit_costs = false;
};
Instance random_instance(std::uint64_t seed, const RandomInstanceSpec& spec);

// Known optimum of a shared benchmark instance from known-optima.tsv (-1 if absent).
struct KnownOptimum {
  std::string name, file, kind;
  double best = 0;
  bool proven = false;
};
std::vector<KnownOptimum> known_optima();

}  // namespace osvp::testing
