// analysis/capture/capture and `osvp capture` end to end: a complete dataset, rescaled
// intrinsics, bad inputs, and the mesh frame of the prior.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "analysis/capture/capture.hpp"
#include "analysis/capture/png_image.hpp"
#include "analysis/capture/transforms_json.hpp"
#include "instances/base/error.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/mesh/normalization.hpp"
#include "tests/capture_test_support.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

namespace fs = std::filesystem;
using testing::hand_written_plan_with;
using testing::kHandWrittenPlan;
using testing::opaque_pixels;
using testing::pixel_is_clear;
using testing::run_osvp;
using testing::TempDir;

std::set<std::string> files_under(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.insert(fs::relative(e.path(), dir).string() + (e.is_directory() ? "/" : ""));
  return out;
}

TEST(CaptureCommand, RendersEveryFrameIntoACompleteDataset) {
  TempDir dir;
  fs::create_directory(dir.file("plan"));
  const std::string plan = dir.file("plan/transforms.json");
  testing::write_text(plan, kHandWrittenPlan);
  const auto r = run_osvp("capture builtin:sphere '" + plan + "' -o '" + dir.file("data") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 x 640x480"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("appearance procedural (seed 1, frequency 4)"), std::string::npos) << r.out;
  EXPECT_EQ(
      files_under(dir.file("data")),
      (std::set<std::string>{".osvp-output", "images/", "images/view_000.png",
                             "images/view_001.png", "images/view_002.png", "transforms.json"}));
  EXPECT_EQ(testing::read_text(dir.file("data/transforms.json")), kHandWrittenPlan);
  // plan/, plan/transforms.json, data/, its marker, data/images/, 3 images, data/transforms.json:
  // no leftovers.
  EXPECT_EQ(files_under(dir.path()).size(), 9u);
  for (int k = 0; k < 3; ++k) {
    const RgbaImage image = read_png(dir.file("data/images/view_00" + std::to_string(k) + ".png"));
    EXPECT_EQ(image.width, 640);
    EXPECT_EQ(image.height, 480);
    EXPECT_EQ(image.at(324, 248)[3], 255);
    EXPECT_TRUE(pixel_is_clear(image, 0, 0));
    // The sphere's disc from distance 3, as in the ray caster's own test.
    EXPECT_NEAR(opaque_pixels(image) / (M_PI * 610.4045 * 608.8845 / 8), 1.0, 0.01);
  }

  // Default output: the plan's directory, which keeps its transforms.json untouched. It must be
  // an osvp output (as `osvp plan` leaves it): a hand-made folder is not osvp's to write into.
  const auto refused = run_osvp("capture builtin:sphere '" + dir.file("plan") + "'");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("not an osvp output"), std::string::npos) << refused.err;
  testing::write_text(dir.file("plan/.osvp-output"), "osvp-output 1\ntransforms.json\n");
  const auto d = run_osvp("capture builtin:sphere '" + dir.file("plan") + "'");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(
      files_under(dir.file("plan")),
      (std::set<std::string>{".osvp-output", "images/", "images/view_000.png",
                             "images/view_001.png", "images/view_002.png", "transforms.json"}));
  EXPECT_EQ(testing::read_text(plan), kHandWrittenPlan);
  EXPECT_TRUE(read_png(dir.file("plan/images/view_001.png")) ==
              read_png(dir.file("data/images/view_001.png")));
}

TEST(CaptureCommand, ResizedImagesGetRescaledIntrinsics) {
  TempDir dir;
  testing::write_text(dir.file("transforms.json"), kHandWrittenPlan);
  const auto r = run_osvp("capture builtin:default '" + dir.file("transforms.json") + "' -o '" +
                          dir.file("small") + "' --width 320 --height 240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TransformsJson t = read_transforms_json(dir.file("small"));
  EXPECT_EQ(t.camera.width, 320);
  EXPECT_DOUBLE_EQ(t.camera.fx, 610.4045 / 2);
  EXPECT_DOUBLE_EQ(t.camera.cy, 248.3435 / 2);
  ASSERT_TRUE(t.osvp);
  EXPECT_EQ(t.osvp->mesh, "builtin:sphere");  // other keys are kept
  EXPECT_EQ(read_png(dir.file("small/images/view_002.png")).width, 320);
  // The size of the plan's own directory cannot change under its transforms.json.
  const auto same =
      run_osvp("capture builtin:default '" + dir.path() + "' --width 320 --height 240");
  EXPECT_NE(same.exit_code, 0);
  EXPECT_NE(same.err.find("other than the plan's directory"), std::string::npos) << same.err;
  EXPECT_FALSE(fs::exists(dir.file("images")));
}

TEST(CaptureCommand, BadInputsGiveOneLineErrorsAndWriteNothing) {
  TempDir dir;
  testing::write_text(dir.file("bad.json"), hand_written_plan_with("\"k2\": 0", "\"k2\": 1"));
  testing::write_text(dir.file("good.json"), kHandWrittenPlan);
  const struct {
    std::string args, expected;
  } cases[] = {
      {"builtin:sphere '" + dir.file("bad.json") + "' -o '" + dir.file("out") + "'",
       "bad.json: \"k2\" must be 0"},
      {"builtin:sphere '" + dir.file("missing.json") + "' -o '" + dir.file("out") + "'",
       "missing.json"},
      {"builtin:nothing '" + dir.file("good.json") + "' -o '" + dir.file("out") + "'", "nothing"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") + "' --width 10",
       "--width and --height"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") + "' --light sun",
       "--light"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("good.json") + "'",
       "must be a directory"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") +
           "' --appearance wood",
       "--appearance 'wood'"},
      {"builtin:sphere '" + dir.file("good.json") + "' -o '" + dir.file("out") +
           "' --appearance vertex-colors",
       "no vertex colours"},
  };
  for (const auto& c : cases) {
    const auto r = run_osvp("capture " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("out")));
  }
  EXPECT_EQ(files_under(dir.path()), (std::set<std::string>{"bad.json", "good.json"}));
}

TEST(CaptureDataset, MeshIsRotatedThenNormalizedLikeThePrior) {
  // The box is longest along x; rotated by 90 degrees about z it is longest along y. The rotated
  // box seen from +x shows its long side, the unrotated one its short side.
  const TriangleMesh box = builtin_shape("box");
  const Eigen::Matrix3d quarter =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const TriangleMesh placed = mesh_in_plan_frame(box, quarter);
  double max_y = 0, max_norm = 0;
  for (const auto& v : placed.vertices) {
    max_y = std::max(max_y, v.y());
    max_norm = std::max(max_norm, v.norm());
  }
  const double radius = std::sqrt(0.8 * 0.8 + 0.6 * 0.6 + 0.4 * 0.4);
  EXPECT_NEAR(max_norm, 1.0, 1e-12);
  EXPECT_NEAR(max_y, 0.8 / radius, 1e-12);
}

}  // namespace
}  // namespace osvp
