// `osvp evaluate` end to end on a small plan: the outputs and what they record, the same bits
// from a second run with another thread count, a directory osvp did not write left alone, and
// Ctrl-C (exit 130, nothing written).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "analysis/capture/png_image.hpp"
#include "analysis/study/csv.hpp"
#include "tests/test_support.hpp"

extern char** environ;

namespace osvp {
namespace {

using testing::run_osvp;
using testing::TempDir;

constexpr const char* kSmall =
    " --test-views 5 --width 32 --height 24 --iterations 40 --field-grid 12";

// A small plan of the built-in box (coarse grid, 40 candidate views), made once.
const std::string& plan_dir() {
  static TempDir dir;
  static const std::string plan = [] {
    const std::string p = dir.file("plan");
    const auto r = run_osvp("plan builtin:box --grid 16 --views 40 --alpha 2 -o '" + p + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return p;
  }();
  return plan;
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(testing::read_text(path));
}

TEST(EvaluateCli, WritesTheResultAndRecordsEverything) {
  TempDir out;
  const std::string eval = out.file("eval");
  const auto r = run_osvp("evaluate builtin:box '" + plan_dir() + "'" + kSmall +
                          " --seed 7 --contact-views 3 -o '" + eval + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no progress line when stderr is not a terminal
  EXPECT_NE(r.out.find("quality    PSNR "), std::string::npos) << r.out;
  const nlohmann::json j = read_json(eval + "/evaluation.json");
  EXPECT_EQ(j["format"], "osvp-evaluation");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["settings"]["width"], 32);
  EXPECT_EQ(j["settings"]["height"], 24);
  EXPECT_EQ(j["settings"]["test_views"]["count"], 5);
  EXPECT_EQ(j["settings"]["test_views"]["radius"], 3.0);
  EXPECT_GE(j["settings"]["test_views"]["min_angle_to_avoided_deg"].get<double>(), 1.0);
  EXPECT_EQ(j["plan"]["candidate_views"], "tammes:40");
  const nlohmann::json transforms = read_json(plan_dir() + "/transforms.json");
  EXPECT_EQ(j["plan"]["training_views"], transforms["frames"].size());
  // The intrinsics are the plan's, rescaled to 32 x 24 (fx by 32 / 640).
  EXPECT_NEAR(j["settings"]["intrinsics"]["fx"].get<double>(),
              transforms["fl_x"].get<double>() * 32 / transforms["w"].get<double>(), 1e-9);
  ASSERT_EQ(j["test_views"].size(), 5u);
  double psnr = 0, ssim = 0;
  for (const auto& v : j["test_views"]) {
    psnr += v["psnr"].get<double>();
    ssim += v["ssim"].get<double>();
    EXPECT_NEAR(v["psnr"].get<double>(), 10 * std::log10(1 / v["mse"].get<double>()), 1e-9);
    EXPECT_NEAR(Eigen::Vector3d(v["position"][0], v["position"][1], v["position"][2]).norm(), 3,
                1e-12);
  }
  EXPECT_NEAR(j["mean"]["psnr"].get<double>(), psnr / 5, 1e-12);
  EXPECT_NEAR(j["mean"]["ssim"].get<double>(), ssim / 5, 1e-12);
  for (const char* phase : {"render_training", "render_test", "train", "render_field", "metrics"})
    EXPECT_GE(j["times_s"][phase].get<double>(), 0) << phase;
  EXPECT_TRUE(j["mesh"]["appearance"].is_string());
  EXPECT_TRUE(j["versions"].contains("osvp"));
  const RgbaImage sheet = read_png(eval + "/contact_sheet.png");
  EXPECT_EQ(sheet.width, 3 * 32 + 4 * 4);
  EXPECT_EQ(sheet.height, 3 * 24 + 4 * 4);

  // Again into the same directory (an earlier evaluation is replaced), on one thread: the same
  // metrics bit for bit.
  const auto again = run_osvp("evaluate builtin:box '" + plan_dir() + "'" + kSmall +
                              " --seed 7 --contact-views 3 --threads 1 -o '" + eval + "'");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const nlohmann::json k = read_json(eval + "/evaluation.json");
  EXPECT_EQ(k["test_views"], j["test_views"]);
  EXPECT_EQ(k["mean"], j["mean"]);
}

// A study with image metrics plans the same plan as `osvp plan` with the same flags, and its
// row holds the PSNR and SSIM that `osvp evaluate` gives for that plan and seed, bit for bit;
// `osvp table` reports them.
TEST(EvaluateCli, StudyRowHasThePsnrOfEvaluate) {
  TempDir out;
  const std::string eval = out.file("eval"), csv = out.file("study.csv");
  ASSERT_EQ(
      run_osvp("evaluate builtin:box '" + plan_dir() + "'" + kSmall + " --seed 1 -o '" + eval + "'")
          .exit_code,
      0);
  const auto study = run_osvp(
      "study --objects builtin:box --grid 16 --views 40 --alphas 2 --seeds 1 --evaluate "
      "radiance-field --evaluate-test-views 5 --evaluate-width 32 --evaluate-height 24 "
      "--evaluate-iterations 40 --evaluate-grid 12 -o '" +
      csv + "'");
  ASSERT_EQ(study.exit_code, 0) << study.err;
  const CsvTable table = read_csv_file(csv);
  ASSERT_EQ(table.rows.size(), 1u);
  const auto& row = table.rows[0];
  const nlohmann::json j = read_json(eval + "/evaluation.json");
  EXPECT_EQ(std::stod(row[table.column("psnr_mean")]), j["mean"]["psnr"].get<double>());
  EXPECT_EQ(std::stod(row[table.column("ssim_mean")]), j["mean"]["ssim"].get<double>());
  EXPECT_EQ(row[table.column("views")], std::to_string(j["plan"]["training_views"].get<int>()));
  EXPECT_EQ(row[table.column("image_metrics")], "radiance-field");
  EXPECT_EQ(row[table.column("evaluate_test_views")], "5");
  EXPECT_EQ(row[table.column("evaluate_iterations")], "40");
  EXPECT_GE(std::stod(row[table.column("time_evaluate_s")]), 0);
  const auto shown = run_osvp("table '" + csv + "' --format csv");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("mean_psnr_db,mean_ssim"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find(row[table.column("psnr_mean")]), std::string::npos) << shown.out;
}

TEST(EvaluateCli, LeavesADirectoryItDidNotWriteAlone) {
  TempDir out;
  testing::write_text(out.file("notes.txt"), "mine\n");
  const auto r =
      run_osvp("evaluate builtin:box '" + plan_dir() + "'" + kSmall + " -o '" + out.path() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "osvp: error: " + out.path() +
                       ": holds 'notes.txt', which osvp evaluate did not write: give an empty or "
                       "new -o DIR\n");
  EXPECT_EQ(testing::read_text(out.file("notes.txt")), "mine\n");
  EXPECT_FALSE(std::filesystem::exists(out.file("evaluation.json")));
}

TEST(EvaluateCli, CtrlCExits130AndWritesNothing) {
  TempDir out;
  const std::string eval = out.file("eval"), log = out.file("log.txt");
  std::vector<std::string> args = {testing::osvp_binary(), "evaluate", "builtin:box", plan_dir(),
                                   "--iterations",         "100000",   "-o",          eval};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // into the renders or training
  kill(pid, SIGINT);
  int status = 0;
  for (int waited = 0; waitpid(pid, &status, WNOHANG) == 0; ++waited) {
    if (waited > 1000) {  // 10 s
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      FAIL() << "osvp evaluate did not stop within 10 s of SIGINT";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << testing::read_text(log);
  EXPECT_EQ(testing::read_text(log), "osvp: interrupted; no output written\n");
  for (const auto& e : std::filesystem::directory_iterator(out.path()))
    EXPECT_EQ(e.path().filename().string(), "log.txt") << e.path();
}

}  // namespace
}  // namespace osvp
