// A CPU radiance field: a dense voxel grid of density and colour trained from posed images, after
// DVGO (Sun et al., CVPR 2022) and Plenoxels (Fridovich-Keil et al., CVPR 2022). It is the
// reconstruction osvp judges a plan by: trained ONLY on the planned views' images and poses, then
// rendered at novel test views and compared with the ground truth (image_metrics.hpp).
//
// Model. Inside the cube [-bound, bound]^3 (object units; the object is normalized to radius 1)
// a grid of R^3 vertices stores a raw density s and a colour feature. Both are interpolated
// trilinearly at a sample point x. Density sigma(x) = softplus(s(x) + shift); colour
// c(x) = sigmoid(f(x)), 3 features, view-independent: the ground truth is lit by a light fixed in
// the world, so a surface point has one colour in every view (no spherical harmonics).
// Volume rendering along a ray r(t) = o + t d with samples t_k, spacing delta_k:
//   alpha_k = 1 - exp(-sigma_k delta_k),  T_k = prod_{j<k} (1 - alpha_j),
//   C(r) = sum_k T_k alpha_k c_k + T_N * background,
// with the background a known constant colour. Loss: mean squared error over pixels plus a
// total-variation regularizer on the grids; optimized with Adam on analytic gradients, the grid
// grown coarse to fine, and an occupancy grid (updated from the density) lets rays skip empty
// space.
//
// Costs: memory 16 floats per vertex of the final grid (value, gradient, two Adam moments; 262 MB
// at the default 160^3); time per iteration O(rays_per_batch x samples per ray), where empty space
// costs one byte test per skipped 8^3 block or cell. Training details in radiance_field.cpp;
// defaults and their measured speed and convergence in benchmarks/radiance_field_benchmark.cpp.
//
// Determinism: the same views, options and seed give the same bits for any thread count (rays
// are drawn from the seeded generator; per-ray gradients are accumulated in a fixed order).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "instances/views/camera.hpp"

namespace osvp {

// Row-major linear RGB in [0, 1], 3 floats per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;
  [[nodiscard]] float* at(int x, int y) {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  }
  [[nodiscard]] const float* at(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  }
  bool operator==(const RgbImage&) const = default;
};

// One training image: what the robot's camera took at a planned pose, composited on the
// background colour (the known constant of RadianceFieldOptions).
struct PosedImage {
  CameraIntrinsics camera;
  CameraPose pose;  // OpenCV convention, object units
  RgbImage image;
};

struct RadianceFieldOptions {
  double bound = 1.05;  // half side of the modelled cube, object units
  Eigen::Vector3f background = Eigen::Vector3f(1, 1, 1);
  static constexpr int kDefaultIterations = 2000;
  int iterations = 0;  // 0: kDefaultIterations
  std::uint64_t seed = 1;
  int threads = 0;  // 0 = all cores; results do not depend on it
  // Vertices per side of each stage (coarse to fine, each grid upsampled trilinearly from the
  // previous one) and the share of the iterations after which each later stage starts.
  std::vector<int> grid_sizes = {32, 64, 160};
  std::vector<double> grid_growth_at = {0.25, 0.5};
  int rays_per_batch = 4096;
  double step_ratio = 0.5;  // sample spacing in grid spacings of the current stage
  // Adam learning rates of the raw density and colour values, decayed exponentially to
  // final_learning_rate_factor times themselves at the last iteration.
  double density_learning_rate = 1.0;
  double colour_learning_rate = 0.3;
  double final_learning_rate_factor = 0.1;
  double density_tv = 1e-9;  // total-variation weights (see radiance_field.cpp)
  double colour_tv = 1e-9;
  double alpha_init = 1e-4;       // initial opacity of one step of the coarsest grid
  double occupancy_alpha = 1e-3;  // cells whose largest step opacity is below this are skipped
  int occupancy_interval = 16;    // iterations between occupancy updates
  double occupancy_warmup = 0.1;  // share of the iterations before the first update
  double termination = 1e-3;      // early ray termination: transmittance threshold
};

struct RadianceFieldReport {
  std::int32_t iterations = 0;
  std::int32_t final_grid = 0;  // vertices per side at the end
  double final_loss = 0;        // photometric MSE of the last iterations
  double train_seconds = 0;
  double occupied_share = 0;   // share of the final grid's cells not skipped
  double samples_per_ray = 0;  // composited samples per training ray, last iterations
};

class RadianceField {
 public:
  // Trains on `views` (at least one). `progress(iteration, loss)` is called now and then (a
  // terminal progress line; may throw to stop, e.g. Interrupted). Throws InputError for bad
  // options or empty input.
  static RadianceField train(const std::vector<PosedImage>& views,
                             const RadianceFieldOptions& options,
                             const std::function<void(int, double)>& progress = {});

  // The field rendered through every pixel centre of the camera (the ray convention of
  // analysis/capture/ray_caster.hpp: pixel_ray_direction).
  [[nodiscard]] RgbImage render(const CameraIntrinsics& camera, const CameraPose& pose) const;

  [[nodiscard]] const RadianceFieldReport& report() const;

  RadianceField(RadianceField&&) noexcept;
  RadianceField& operator=(RadianceField&&) noexcept;
  ~RadianceField();

 private:
  struct State;
  explicit RadianceField(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace osvp
