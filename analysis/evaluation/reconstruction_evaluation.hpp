// How good a reconstruction a plan gives: the image metrics of a radiance field trained on the
// planned views of the TRUE mesh, measured at novel test views (the paper's PSNR and SSIM, with
// a CPU radiance field in place of Instant-NGP).
//
// Pipeline (evaluate_reconstruction), all in the plan's frame (object units):
//   1. ground truth: the true mesh (placed as capture.hpp's mesh_in_plan_frame) rendered at the
//      planned poses (training) and at the test views (test_views.hpp), with the plan's
//      intrinsics rescaled to the evaluation size (rescale_intrinsics), each RGBA render
//      composited on the known background: pixel = rgb / 255 where alpha > 0, else background;
//   2. train: RadianceField::train on the training images ONLY (never the mesh, never a test
//      view), with the same options for every plan;
//   3. render the field at the test views;
//   4. metrics per test view against its ground truth: MSE, PSNR = 10 log10(1 / MSE) and SSIM
//      (image_metrics.hpp, on the [0, 1] values), and their means over the test views.
// Each phase is timed (wall clock).
//
// Determinism: the renders do not depend on the thread count (ray_caster.hpp) and the field is
// deterministic for a seed (radiance_field.hpp), so the same scene and settings give the same
// metrics bit for bit; only the times differ.
//
// Cost: (views + test views) renders of width x height rays, one training, test-view renders of
// the field, and O(width x height) metrics per test view; the training dominates.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/capture/ray_caster.hpp"
#include "analysis/evaluation/radiance_field.hpp"
#include "analysis/evaluation/test_views.hpp"
#include "instances/mesh/triangle_mesh.hpp"
#include "instances/views/camera.hpp"

namespace osvp {

// What is evaluated: plain data, from a plan directory (the command) or from a plan in memory
// (studies).
struct EvaluationScene {
  TriangleMesh truth;       // already in the plan's frame (mesh_in_plan_frame)
  CameraIntrinsics camera;  // the plan's intrinsics (rescaled to EvaluationSettings' size)
  std::vector<CameraPose> training_poses;             // the planned views, OpenCV convention
  std::vector<Eigen::Vector3d> candidate_directions;  // avoided by the test views
  double view_radius = 3;                             // object units
};

struct EvaluationSettings {
  int width = 200;  // evaluation image size (training and test)
  int height = 150;
  TestViewOptions test_views;  // its radius is replaced by the scene's view radius
  RadianceFieldOptions field;
  RenderOptions render;
  // Test views whose images are kept in the result (for a contact sheet), evenly spread over the
  // spiral (first and last included when >= 2).
  int kept_images = 0;
};

struct TestViewScore {
  std::int32_t view = 0;  // index into the test views
  double mse = 0, psnr = 0, ssim = 0;
};

struct EvaluationTimes {
  double render_training = 0;  // ground truth at the planned views
  double render_test = 0;      // ground truth at the test views
  double train = 0;
  double render_field = 0;  // the field at the test views
  double metrics = 0;
  double total = 0;
};

struct KeptImages {
  std::int32_t view = 0;
  RgbImage truth, rendered;
};

struct EvaluationResult {
  CameraIntrinsics camera;  // of the evaluation images
  TestViews test_views;
  std::int32_t training_views = 0;
  std::vector<TestViewScore> scores;  // one per test view, in test-view order
  double mse_mean = 0, psnr_mean = 0, ssim_mean = 0;
  RadianceFieldReport field;
  EvaluationTimes seconds;
  std::vector<KeptImages> kept;
};

// Phase names of the progress callback: "render", "train", "render field", "metrics".
struct EvaluationProgress {
  std::string phase;
  std::int64_t done = 0, total = 0;
  double loss = 0;  // train: the latest photometric loss
};

// The RGBA render composited on `background` (alpha 0: background; otherwise the colour / 255).
RgbImage composite_on_background(const RgbaImage& image, const Eigen::Vector3f& background);

// The indices of `kept` test views out of `count`, evenly spread (first and last when >= 2).
std::vector<std::int32_t> evenly_spread(std::int32_t count, std::int32_t kept);

// `progress` is called before every image and during training; it may throw (Interrupted) to
// stop. Throws InputError for no training pose, a bad size or bad test-view options.
EvaluationResult evaluate_reconstruction(
    const EvaluationScene& scene, const EvaluationSettings& settings,
    const std::function<void(const EvaluationProgress&)>& progress = {});

}  // namespace osvp
