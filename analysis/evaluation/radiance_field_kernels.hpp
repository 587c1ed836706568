// The per-ray kernels of the radiance field (radiance_field.hpp): trilinear lookup, volume
// rendering of one ray, and its analytic backward pass. Exposed for the gradient check in
// tests/radiance_field_test.cpp; the training loop in radiance_field.cpp is their only other user.
//
// Grid. R vertices per side over [-bound, bound]^3, spacing h = 2 bound / (R - 1); vertex
// (x, y, z) holds 4 raw floats at ((z R + y) R + x) * 4: density s, colour features f_r, f_g, f_b.
// A point p has grid coordinates g = (p + bound) / h, cell i = clamp(floor(g), 0, R - 2) per axis
// and fractions u = g - i; its raw values are the trilinear blend of the cell's 8 vertices.
//
// One ray (origin o, unit direction d) is sampled only inside the box: t_k = t0 + (k + jitter) step
// for t_k < t1, where [t0, t1] is the ray/box intersection. At a sample, sigma = softplus(s +
// shift), alpha = 1 - exp(-sigma step), c = sigmoid(f). Samples in a cell the occupancy grid marks
// empty are skipped (their alpha is below the occupancy threshold by construction, see
// Occupancy). Compositing stops once the transmittance falls below `termination` (early ray
// termination); the colour is C = sum_k T_k alpha_k c_k + T_end background.
//
// Backward pass of L = |C - target|^2: with g = 2 (C - target) and R_k the colour seen behind
// sample k (R_last = background, R_{k-1} = alpha_k c_k + (1 - alpha_k) R_k), exact for the
// truncated sum:
//   dL/dalpha_k = T_k g . (c_k - R_k),   dL/ds_k = dL/dalpha_k step (1 - alpha_k) sigmoid(s_k +
//   shift), dL/df_k = T_k alpha_k g * c_k (1 - c_k)   (per channel),
// then spread to the 8 vertices with the trilinear weights. The reverse sweep avoids dividing by
// 1 - alpha, so it stays exact for opaque samples.
//
// Costs: O(samples in the box) per ray; each non-skipped sample reads 8 vertices (128 bytes).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace osvp::radiance_detail {

inline constexpr int kChannels = 4;  // raw density, 3 raw colour features

struct Grid {
  int resolution = 0;  // vertices per side, >= 2
  float bound = 1;
  std::vector<float> values;  // kChannels per vertex
  [[nodiscard]] float spacing() const { return 2 * bound / static_cast<float>(resolution - 1); }
  [[nodiscard]] std::size_t vertices() const {
    const auto r = static_cast<std::size_t>(resolution);
    return r * r * r;
  }
};

// Cells of the grid ((R - 1)^3, index (z (R-1) + y) (R-1) + x) that may hold density. A cell is
// empty when the largest raw density s of its 8 vertices is below a threshold: trilinear blending
// cannot exceed the largest vertex and softplus is increasing, so every sample in an empty cell
// has sigma below softplus(threshold + shift). Empty `occupied` means every cell is occupied.
// Blocks of kBlock^3 cells (index (z nb + y) nb + x, nb = ceil((R-1) / kBlock)) are empty when all
// their cells are; a ray jumps over an empty block to the first sample past its exit face, so
// skipping visits the same samples as the cell test alone (up to rounding at block faces).
inline constexpr int kBlock = 8;
struct Occupancy {
  std::vector<std::uint8_t> occupied;
  std::vector<std::uint8_t> blocks;  // empty when `occupied` is
};
// The block flags of `occupancy.occupied` for a grid of `resolution` vertices per side.
void fill_blocks(Occupancy& occupancy, int resolution);

struct RaySettings {
  float step = 0.01f;  // sample spacing, object units
  float shift = 0;     // density offset inside softplus
  Eigen::Vector3f background = Eigen::Vector3f(1, 1, 1);
  float termination = 1e-3f;  // stop when the transmittance falls below this (0: never)
};

struct Ray {
  Eigen::Vector3f origin;
  Eigen::Vector3f direction;  // unit
  float jitter = 0.5f;        // in [0, 1): offset of the first sample, in steps
};

// dLoss/draw of one sample, for the 8 vertices of the cell whose lowest vertex is `base`.
struct SampleGradient {
  std::int32_t base = 0;   // vertex index of the cell's lowest corner
  std::int32_t z = 0;      // its z index (the scatter partitions the grid by z)
  float u[3] = {0, 0, 0};  // trilinear fractions
  float gradient[kChannels] = {0, 0, 0, 0};
};

// The trilinear blend of the raw values at p (clamped into the grid).
void sample_raw(const Grid& grid, const Eigen::Vector3f& p, float out[kChannels]);

// [t0, t1] of the ray inside [-bound, bound]^3 with t1 > max(t0, 0); false if it misses.
bool box_interval(const Ray& ray, float bound, float& t0, float& t1);

// The colour of the ray.
Eigen::Vector3f render_ray(const Grid& grid, const Occupancy& occupancy,
                           const RaySettings& settings, const Ray& ray);

// |C - target|^2 of the ray; appends, scaled by `weight`, the gradient of weight * |C - target|^2
// with respect to each sample's raw values to `out` (one entry per composited sample).
// `scratch` is reused between calls.
struct SampleState {
  std::int32_t base = 0, z = 0;
  float u[3] = {0, 0, 0};
  // Single precision halves the scratch traffic; the sums over samples are taken in double.
  float alpha = 0, transmittance = 0, colour[3] = {0, 0, 0}, density_slope = 0;
};
double ray_loss_and_gradient(const Grid& grid, const Occupancy& occupancy,
                             const RaySettings& settings, const Ray& ray,
                             const Eigen::Vector3f& target, double weight,
                             std::vector<SampleState>& scratch, std::vector<SampleGradient>& out);

// Adds the sample gradients to the per-vertex gradient (kChannels per vertex), only at vertices
// whose z lies in [z_begin, z_end), and sets the `touched` flag of every vertex it adds to.
void scatter_gradients(const std::vector<SampleGradient>& samples, int resolution, int z_begin,
                       int z_end, std::vector<float>& gradient, std::vector<std::uint8_t>& touched);

}  // namespace osvp::radiance_detail
