// osvp_paper: regenerates the analogues of the paper's tables and figure data from the public
// meshes (run through paper/regenerate.sh, which also draws the figures with gnuplot).
//
// Usage: osvp_paper --meshes DIR [--views authors|N] --out DIR [--only REGEX] [--alphas 1-7]
//                   [--parts table1,ablation,baselines,prior] [--evaluate radiance-field]
//                   [--random-seeds 3] [--test-views 100] [--width 200] [--height 150]
//                   [--iterations 0]   (--help lists them)
//   --views authors (default): the paper's 144 views and PRV patterns, read from the data root
//   ($OSVP_DATA/reference/hemisphere/, analysis/environment/data_root.hpp); N: osvp's own Tammes
//   set.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/environment/versions.hpp"
#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "paper/paper_runs.hpp"
#include "paper/paper_tables.hpp"

namespace {

using osvp::paper::PaperConfig;

// The alphas of a range "LO-HI" (1 <= LO <= HI), or an empty list for anything else.
std::vector<int> parse_alpha_range(const std::string& text) {
  int lo = 0, hi = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d-%d%c", &lo, &hi, &rest) != 2 || lo < 1 || hi < lo) return {};
  std::vector<int> alphas;
  for (int k = lo; k <= hi; ++k) alphas.push_back(k);
  return alphas;
}

// The options of the command line into `config`; an exit code when the program must stop (help
// printed, or a bad option reported by CLI11), else nothing.
std::optional<int> parse_command_line(int argc, char** argv, PaperConfig& config) {
  std::string alphas = "1-7", evaluate = "none";
  CLI::App app("The paper's tables and figure data from the public meshes (paper/README.md)",
               "osvp_paper");
  app.add_option("--meshes", config.mesh_cache,
                 "the mesh cache of scripts/fetch-meshes.sh (it prints the directory)")
      ->required();
  app.add_option("--views", config.views,
                 "authors: the paper's 144 views and patterns from the data root; N: osvp's own "
                 "Tammes set of N views")
      ->check([](const std::string& v) {
        return v == "authors" || (!v.empty() && v.find_first_not_of("0123456789") == v.npos)
                   ? std::string()
                   : std::string("--views wants authors or a number of views");
      })
      ->capture_default_str();
  app.add_option("--out", config.out_dir, "output directory")->capture_default_str();
  app.add_option("--only", config.only, "only meshes whose name matches (std::regex_search)");
  app.add_option("--alphas", alphas, "the alphas LO-HI")
      ->check([](const std::string& v) {
        return parse_alpha_range(v).empty() ? std::string("--alphas wants LO-HI, 1 <= LO <= HI")
                                            : std::string();
      })
      ->capture_default_str();
  app.add_option("--parts", config.parts,
                 "comma-separated, each one of table1, ablation, "
                 "baselines, prior")
      ->delimiter(',')
      ->check(CLI::IsMember(osvp::paper::paper_parts()))
      ->capture_default_str();
  app.add_option("--random-seeds", config.random_seeds, "random baselines per alpha")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--evaluate", evaluate, "image metrics of every plan")
      ->check(CLI::IsMember({"none", "radiance-field"}))
      ->capture_default_str();
  app.add_option("--test-views", config.evaluation.test_views.count, "novel test views")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--width", config.evaluation.width, "evaluation image width")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--height", config.evaluation.height, "evaluation image height")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--iterations", config.evaluation.field.iterations,
                 "training iterations (0: the field's default)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  config.image_metrics = evaluate == "radiance-field";
  config.alphas = parse_alpha_range(alphas);
  return std::nullopt;
}

// The last lines of tables/all.md: what ran, how long, with which settings and versions.
std::string run_summary(const std::vector<osvp::paper::Run>& runs, const PaperConfig& config,
                        double seconds) {
  double evaluate_seconds = 0;
  for (const auto& r : runs) evaluate_seconds += r.evaluate_seconds;
  std::string all = "Experiments: " + std::to_string(runs.size()) + " plans in " +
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
  all += ". Versions: " + osvp::versions_json().dump() + "\n";
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace osvp;
  paper::PaperConfig config;
  config.out_dir = "paper/out";
  if (const std::optional<int> code = parse_command_line(argc, argv, config)) return *code;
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
    all += run_summary(runs, config, seconds);
    write_file_atomically(config.out_dir + "/tables/all.md", all);
    std::cout << all;
  } catch (const InputError& e) {
    std::cerr << "osvp_paper: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
