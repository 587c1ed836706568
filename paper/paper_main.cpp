// osvp_paper: regenerates the analogues of the paper's tables and figure data from the public
// meshes (run through paper/regenerate.sh, which also draws the figures with gnuplot).
//
// Usage: osvp_paper --meshes DIR [--views authors|N] --out DIR [--only REGEX] [--alphas 1-7]
//                   [--parts table1,ablation,baselines,prior] [--evaluate radiance-field]
//                   [--test-views 100] [--width 200] [--height 150] [--iterations 0]
//   --views authors (default): the paper's 144 views and PRV patterns, read from the data root
//   ($OSVP_DATA/reference/hemisphere/, analysis/data_root.hpp); N: osvp's own Tammes set.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "analysis/versions.hpp"
#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "paper/paper_runs.hpp"
#include "paper/paper_tables.hpp"

int main(int argc, char** argv) {
  using namespace osvp;
  paper::PaperConfig config;
  config.out_dir = "paper/out";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--meshes")
      config.mesh_cache = v;
    else if (a == "--views")
      config.views = v;
    else if (a == "--out")
      config.out_dir = v;
    else if (a == "--only")
      config.only = v;
    else if (a == "--parts") {
      config.parts.clear();
      std::size_t start = 0;
      while (start <= v.size()) {
        const std::size_t comma = std::min(v.find(',', start), v.size());
        const std::string part = v.substr(start, comma - start);
        const auto& known = paper::paper_parts();
        if (std::find(known.begin(), known.end(), part) == known.end()) {
          std::cerr << "osvp_paper: --parts: '" << part
                    << "' is not one of table1, ablation, baselines, prior\n";
          return 2;
        }
        config.parts.push_back(part);
        start = comma + 1;
      }
    } else if (a == "--evaluate") {
      if (v != "radiance-field" && v != "none") {
        std::cerr << "osvp_paper: --evaluate wants radiance-field or none\n";
        return 2;
      }
      config.image_metrics = v == "radiance-field";
    } else if (a == "--test-views" || a == "--width" || a == "--height" || a == "--iterations") {
      int n = 0;
      char rest = 0;
      if (std::sscanf(v.c_str(), "%d%c", &n, &rest) != 1 || n < (a == "--iterations" ? 0 : 1)) {
        std::cerr << "osvp_paper: " << a << " wants a positive integer\n";
        return 2;
      }
      if (a == "--test-views") config.evaluation.test_views.count = n;
      if (a == "--width") config.evaluation.width = n;
      if (a == "--height") config.evaluation.height = n;
      if (a == "--iterations") config.evaluation.field.iterations = n;
    } else if (a == "--alphas") {
      int lo = 1, hi = 7;
      if (std::sscanf(v.c_str(), "%d-%d", &lo, &hi) != 2 || lo < 1 || hi < lo) {
        std::cerr << "osvp_paper: --alphas wants LO-HI\n";
        return 2;
      }
      config.alphas.clear();
      for (int k = lo; k <= hi; ++k) config.alphas.push_back(k);
    } else {
      std::cerr << "osvp_paper: unknown option " << a << "\n";
      return 2;
    }
  }
  if (config.views != "authors" &&
      config.views.find_first_not_of("0123456789") != std::string::npos) {
    std::cerr << "osvp_paper: --views wants authors or a number of views\n";
    return 2;
  }
  if (config.mesh_cache.empty()) {
    std::cerr << "osvp_paper: --meshes DIR is required (scripts/fetch-meshes.sh prints it)\n";
    return 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<paper::Run> runs = paper::run_experiments(config);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::create_directories(config.out_dir + "/data");
    std::filesystem::create_directories(config.out_dir + "/tables");
    write_file_atomically(config.out_dir + "/data/runs.csv", paper::runs_csv(runs));
    std::string all;
    for (const auto& table : paper::paper_tables(runs, config)) {
      const std::string md = paper::to_markdown(table);
      write_file_atomically(config.out_dir + "/tables/" + table.name + ".md", md);
      write_file_atomically(config.out_dir + "/tables/" + table.name + ".tex",
                            paper::to_latex(table));
      all += md + "\n";
    }
    for (const auto& [name, content] : paper::figure_data(runs, config))
      write_file_atomically(config.out_dir + "/data/" + name, content);
    double evaluate_seconds = 0;
    for (const auto& r : runs) evaluate_seconds += r.evaluate_seconds;
    all += "Experiments: " + std::to_string(runs.size()) + " plans in " +
           std::to_string(static_cast<int>(seconds)) + " s";
    if (config.image_metrics)
      all += " (image metrics " + std::to_string(static_cast<int>(evaluate_seconds)) +
             " s of it: " + std::to_string(config.evaluation.test_views.count) + " test views, " +
             std::to_string(config.evaluation.width) + "x" +
             std::to_string(config.evaluation.height) + ", iterations " +
             (config.evaluation.field.iterations == 0
                  ? std::string("default")
                  : std::to_string(config.evaluation.field.iterations)) +
             ")";
    all += ". Parts: ";
    for (const auto& p : config.parts) all += p + (&p == &config.parts.back() ? "" : ",");
    all += ". Versions: " + versions_json().dump() + "\n";
    write_file_atomically(config.out_dir + "/tables/all.md", all);
    std::cout << all;
  } catch (const InputError& e) {
    std::cerr << "osvp_paper: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
