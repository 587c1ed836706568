// Helpers for benchmark programs: locating ../shared, timing with medians, table printing.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace osvp::bench {

inline std::string shared_dir() {
  const char* env = std::getenv("OSVP_SHARED");
  return env != nullptr ? env : OSVP_SHARED_DIR;
}

struct KnownOptimum {
  std::string name, file, kind;
  double best = 0;
  bool proven = false;
};

inline std::vector<KnownOptimum> known_optima() {
  std::ifstream in(shared_dir() + "/benchmarks/known-optima.tsv");
  if (!in) {
    std::cerr << "cannot open " << shared_dir()
              << "/benchmarks/known-optima.tsv (set OSVP_SHARED)\n";
    std::exit(1);
  }
  std::vector<KnownOptimum> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    KnownOptimum k;
    std::string status;
    ss >> k.name >> k.file >> k.kind >> k.best >> status;
    k.proven = status == "OPT";
    if (!k.name.empty()) out.push_back(k);
  }
  return out;
}

// The mesh cache of scripts/fetch-meshes.sh.
inline std::string default_mesh_cache() {
  if (const char* env = std::getenv("OSVP_MESH_CACHE")) return env;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME")) return std::string(xdg) + "/osvp/meshes";
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr ? home : ".") + "/.cache/osvp/meshes";
}

struct MeshEntry {
  std::string name, file;
};

// The public meshes of meshes.tsv, as files in `cache`.
inline std::vector<MeshEntry> mesh_table(const std::string& cache) {
  std::ifstream in(shared_dir() + "/benchmarks/meshes.tsv");
  if (!in) {
    std::fprintf(stderr, "cannot open %s/benchmarks/meshes.tsv (set OSVP_SHARED)\n",
                 shared_dir().c_str());
    std::exit(1);
  }
  std::vector<MeshEntry> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string name, package, path;
    std::getline(ss, name, '\t');
    std::getline(ss, package, '\t');
    std::getline(ss, path, '\t');
    if (name.empty()) continue;
    out.push_back({name, cache + "/" + name + path.substr(path.rfind('.'))});
  }
  return out;
}

inline double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median wall time of `repeats` runs.
inline double median_seconds(int repeats, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) t.push_back(seconds_of(f));
  return median(t);
}

inline double geometric_mean(const std::vector<double>& v) {
  if (v.empty()) return 0;
  double s = 0;
  for (double x : v) s += std::log(x);
  return std::exp(s / static_cast<double>(v.size()));
}

}  // namespace osvp::bench
