// The reconstruction evaluation: compositing, the contact sheet's layout and colours by hand,
// and the whole pipeline on a built-in shape (more views give a better field, the test views
// keep their distance, same seed same bits).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/capture/capture.hpp"
#include "analysis/evaluation/evaluation_outputs.hpp"
#include "analysis/evaluation/image_metrics.hpp"
#include "analysis/evaluation/reconstruction_evaluation.hpp"
#include "instances/base/error.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/views/view_space.hpp"

namespace osvp {
namespace {

TEST(ReconstructionEvaluation, CompositesOnTheBackground) {
  RgbaImage image;
  image.width = 2;
  image.height = 1;
  image.pixels = {255, 0, 51, 255, 9, 9, 9, 0};
  const RgbImage out = composite_on_background(image, {0.5f, 0.25f, 1.0f});
  ASSERT_EQ(out.rgb.size(), 6u);
  EXPECT_EQ(out.rgb[0], 1.0f);
  EXPECT_EQ(out.rgb[1], 0.0f);
  EXPECT_FLOAT_EQ(out.rgb[2], 0.2f);
  EXPECT_EQ(out.rgb[3], 0.5f);  // transparent: the background, whatever its colour bytes
  EXPECT_EQ(out.rgb[4], 0.25f);
  EXPECT_EQ(out.rgb[5], 1.0f);
}

TEST(ReconstructionEvaluation, EvenlySpreadIndices) {
  EXPECT_EQ(evenly_spread(100, 4), (std::vector<std::int32_t>{0, 33, 66, 99}));
  EXPECT_EQ(evenly_spread(5, 5), (std::vector<std::int32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(evenly_spread(3, 9), (std::vector<std::int32_t>{0, 1, 2}));
  EXPECT_EQ(evenly_spread(7, 1), (std::vector<std::int32_t>{0}));
  EXPECT_TRUE(evenly_spread(7, 0).empty());
}

TEST(ReconstructionEvaluation, HeatColours) {
  EXPECT_EQ(heat_colour(0), Eigen::Vector3f(0, 0, 0));
  EXPECT_EQ(heat_colour(kHeatMapFullScale), Eigen::Vector3f(1, 1, 1));
  EXPECT_EQ(heat_colour(1), Eigen::Vector3f(1, 1, 1));
  const Eigen::Vector3f half = heat_colour(kHeatMapFullScale / 2);  // between red and yellow
  EXPECT_FLOAT_EQ(half.x(), 1);
  EXPECT_FLOAT_EQ(half.y(), 0.5f);
  EXPECT_FLOAT_EQ(half.z(), 0);
}

TEST(ReconstructionEvaluation, ContactSheetLayout) {
  EvaluationResult r;
  r.camera.width = 3;
  r.camera.height = 2;
  RgbImage truth{3, 2, std::vector<float>(18, 0.2f)}, rendered = truth;
  rendered.at(1, 1)[0] = 0.95f;  // one pixel off by 0.75 in red: mean error 0.25 (white)
  r.kept.push_back({7, truth, rendered});
  r.kept.push_back({9, rendered, rendered});
  const RgbaImage sheet = contact_sheet(r);
  EXPECT_EQ(sheet.width, 3 * 3 + 4 * 4);
  EXPECT_EQ(sheet.height, 2 * 2 + 3 * 4);
  EXPECT_EQ(sheet.at(0, 0)[0], 255);                  // the white gap
  EXPECT_EQ(sheet.at(4, 4)[0], 51);                   // truth tile of row 0: 0.2 * 255
  EXPECT_EQ(sheet.at(4 + 3 + 4 + 1, 4 + 1)[0], 242);  // rendering: round(0.95 * 255)
  const std::uint8_t* error = sheet.at(3 * 4 + 2 * 3 + 1, 4 + 1);
  EXPECT_EQ(error[0], 255);
  EXPECT_EQ(error[2], 255);
  EXPECT_EQ(sheet.at(3 * 4 + 2 * 3, 4)[0], 0);                  // no error: black
  EXPECT_EQ(sheet.at(3 * 4 + 2 * 3 + 1, 4 + 2 + 4 + 1)[0], 0);  // row 1 has none
  EXPECT_THROW(contact_sheet(EvaluationResult{}), InputError);
}

// The built-in box: its faces take six shades of grey under the fixed light, and its silhouette
// and edges must be right from every side. Training views: a spiral of `views` on the hemisphere.
EvaluationScene box_scene(int views) {
  EvaluationScene scene;
  scene.truth = mesh_in_plan_frame(builtin_shape("box"), Eigen::Matrix3d::Identity());
  scene.view_radius = 3;
  scene.candidate_directions = hemisphere_spiral(views, 0.3);
  for (const auto& d : scene.candidate_directions) scene.training_poses.push_back(look_at(3 * d));
  return scene;
}

EvaluationSettings small_settings() {
  EvaluationSettings s;
  s.width = 40;
  s.height = 30;
  s.test_views.count = 8;
  s.field.iterations = 150;
  s.field.grid_sizes = {24};  // one small grid: the test runs in about a second
  s.field.grid_growth_at.clear();
  s.field.rays_per_batch = 1024;
  s.kept_images = 2;
  return s;
}

TEST(ReconstructionEvaluation, MoreViewsBetterFieldSameBits) {
  const EvaluationSettings s = small_settings();
  const EvaluationResult few = evaluate_reconstruction(box_scene(3), s);
  const EvaluationResult many = evaluate_reconstruction(box_scene(40), s);
  ASSERT_EQ(many.scores.size(), 8u);
  EXPECT_EQ(many.training_views, 40);
  EXPECT_EQ(many.camera.width, 40);
  EXPECT_GT(many.psnr_mean, few.psnr_mean + 3) << few.psnr_mean << " " << many.psnr_mean;
  EXPECT_GT(many.ssim_mean, few.ssim_mean);
  // The means are the means of the per-view scores, and PSNR is 10 log10(1 / MSE) per view.
  double psnr_sum = 0;
  for (const auto& v : many.scores) {
    psnr_sum += v.psnr;
    EXPECT_NEAR(v.psnr, 10 * std::log10(1 / v.mse), 1e-9);
  }
  EXPECT_NEAR(many.psnr_mean, psnr_sum / 8, 1e-12);
  EXPECT_GE(many.test_views.min_angle_to_avoided_degrees, 1.0);
  ASSERT_EQ(many.kept.size(), 2u);
  EXPECT_EQ(many.kept[1].view, 7);
  // Kept images are the ones scored.
  EXPECT_EQ(psnr(many.kept[1].truth, many.kept[1].rendered), many.scores[7].psnr);
  // Same scene, settings and seed: the same bits, with another thread count.
  EvaluationSettings one_thread = s;
  one_thread.field.threads = 1;
  one_thread.render.threads = 1;
  const EvaluationResult again = evaluate_reconstruction(box_scene(40), one_thread);
  for (std::size_t i = 0; i < again.scores.size(); ++i) {
    EXPECT_EQ(again.scores[i].psnr, many.scores[i].psnr);
    EXPECT_EQ(again.scores[i].ssim, many.scores[i].ssim);
  }
}

TEST(ReconstructionEvaluation, BadInputs) {
  EvaluationScene none = box_scene(3);
  none.training_poses.clear();
  EXPECT_THROW(evaluate_reconstruction(none, small_settings()), InputError);
  EvaluationSettings s = small_settings();
  s.width = 0;
  EXPECT_THROW(evaluate_reconstruction(box_scene(3), s), InputError);
}

}  // namespace
}  // namespace osvp
