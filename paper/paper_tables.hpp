// The paper's tables and figure data from the runs: Table I (alpha 1-7), the distance-constraint
// ablation, the baselines at matched view counts and the prior-quality comparison, each with
// mean +- sd over objects and paired t-tests where the paper has them, and the paper's reported
// numbers beside ours where they are comparable (views per alpha, movement cost, and with image
// metrics PSNR and SSIM). Only the tables of the parts that were run are made.
#pragma once

#include <string>
#include <vector>

#include "paper/paper_runs.hpp"

namespace osvp::paper {

struct Table {
  std::string name;  // file stem
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string to_markdown(const Table& table);
std::string to_latex(const Table& table);

std::vector<Table> paper_tables(const std::vector<Run>& runs, const PaperConfig& config);

// gnuplot data files (name -> content) for the figures.
std::vector<std::pair<std::string, std::string>> figure_data(const std::vector<Run>& runs,
                                                             const PaperConfig& config);

// The paper's Table I means, for comparison (views and movement cost in metres per alpha 1-7).
inline constexpr double kPaperViews[7] = {6.8, 12.8, 17.8, 22.5, 28.7, 34.1, 38.8};
inline constexpr double kPaperMovementM[7] = {1.754, 2.629, 2.998, 3.214, 3.725, 4.093, 4.190};
// Its PSNR (dB) and SSIM means (Instant-NGP, 100 novel views, 10 objects).
inline constexpr double kPaperPsnr[7] = {30.167, 31.436, 31.853, 31.995, 32.120, 32.243, 32.248};
inline constexpr double kPaperSsim[7] = {0.9365, 0.9530, 0.9599, 0.9633, 0.9663, 0.9684, 0.9694};

}  // namespace osvp::paper
