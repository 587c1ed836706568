// The radiance field: analytic gradients against finite differences, reconstruction of a sphere
// with a procedural colour (analytic ground truth) from many views against few, determinism for
// a seed and any thread count, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "analysis/evaluation/image_metrics.hpp"
#include "analysis/evaluation/radiance_field.hpp"
#include "analysis/evaluation/radiance_field_kernels.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "instances/views/view_space.hpp"

namespace osvp {
namespace {

using radiance_detail::Grid;
using radiance_detail::kChannels;

// Radius 0.8 sphere at the origin, colour a smooth function of the surface point, composited on
// a white background; pixel rays as in analysis/capture/ray_caster.hpp.
constexpr double kSphere = 0.8;

Eigen::Vector3f sphere_colour(const Eigen::Vector3d& p) {
  return {static_cast<float>(0.5 + 0.4 * std::sin(4 * p.x() + 1)),
          static_cast<float>(0.5 + 0.4 * std::sin(4 * p.y() + 2)),
          static_cast<float>(0.5 + 0.4 * std::cos(4 * p.z()))};
}

RgbImage render_sphere(const CameraIntrinsics& camera, const CameraPose& pose) {
  RgbImage image{camera.width, camera.height, {}};
  const Eigen::Vector3d o = pose.position();
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const Eigen::Vector3d d =
          (pose.rotation() *
           Eigen::Vector3d((x + 0.5 - camera.cx) / camera.fx, (y + 0.5 - camera.cy) / camera.fy, 1))
              .normalized();
      const double b = o.dot(d), c = o.squaredNorm() - kSphere * kSphere, disc = b * b - c;
      Eigen::Vector3f colour(1, 1, 1);
      if (disc >= 0) colour = sphere_colour(o + (-b - std::sqrt(disc)) * d);
      image.rgb.insert(image.rgb.end(), {colour[0], colour[1], colour[2]});
    }
  }
  return image;
}

CameraIntrinsics small_camera() {
  // The protocol's camera scaled from 640x480 to 40x30.
  return {40, 30, 610.4045 / 16, 608.8845 / 16, 324.7635 / 16, 248.3435 / 16};
}

std::vector<PosedImage> sphere_views(int count, double phase) {
  std::vector<PosedImage> views;
  for (const auto& d : hemisphere_spiral(count, phase)) {
    PosedImage v;
    v.camera = small_camera();
    v.pose = look_at(3 * d);
    v.image = render_sphere(v.camera, v.pose);
    views.push_back(std::move(v));
  }
  return views;
}

RadianceFieldOptions small_options() {
  RadianceFieldOptions o;
  o.grid_sizes = {12, 24};
  o.grid_growth_at = {0.3};
  o.iterations = 300;
  o.rays_per_batch = 512;
  o.threads = 2;
  return o;
}

double mean_psnr(const RadianceField& field, const std::vector<PosedImage>& test) {
  double sum = 0;
  for (const auto& v : test) sum += psnr(v.image, field.render(v.camera, v.pose));
  return sum / static_cast<double>(test.size());
}

TEST(RadianceField, AnalyticGradientMatchesFiniteDifferences) {
  Grid grid;
  grid.resolution = 4;
  grid.bound = 1;
  Random random(7);
  for (std::size_t i = 0; i < grid.vertices() * kChannels; ++i) {
    const double u = random.uniform();
    grid.values.push_back(static_cast<float>(i % kChannels == 0 ? -1 + 4 * u : -2 + 4 * u));
  }
  radiance_detail::RaySettings settings;
  settings.step = 0.1f;
  settings.shift = 0.5f;
  settings.background = Eigen::Vector3f(0.9f, 0.2f, 0.6f);
  settings.termination = 0;  // the gradient of the untruncated sum
  const radiance_detail::Occupancy all;
  std::vector<radiance_detail::Ray> rays;
  std::vector<Eigen::Vector3f> targets;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3f origin(static_cast<float>(3 * random.uniform() - 1.5), -3,
                                 static_cast<float>(3 * random.uniform() - 1.5));
    const Eigen::Vector3f towards(static_cast<float>(random.uniform() - 0.5),
                                  static_cast<float>(random.uniform() - 0.5),
                                  static_cast<float>(random.uniform() - 0.5));
    rays.push_back({origin, (towards - origin).normalized(), static_cast<float>(random.uniform())});
    targets.emplace_back(static_cast<float>(random.uniform()), static_cast<float>(random.uniform()),
                         static_cast<float>(random.uniform()));
  }
  std::vector<radiance_detail::SampleState> scratch;
  const auto loss = [&](const Grid& g, std::vector<radiance_detail::SampleGradient>* samples) {
    std::vector<radiance_detail::SampleGradient> ignored;
    double sum = 0;
    for (std::size_t i = 0; i < rays.size(); ++i)
      sum += radiance_detail::ray_loss_and_gradient(g, all, settings, rays[i], targets[i], 1.0,
                                                    scratch, samples ? *samples : ignored);
    return sum;
  };
  std::vector<radiance_detail::SampleGradient> samples;
  loss(grid, &samples);
  ASSERT_GT(samples.size(), 50u);
  std::vector<float> gradient(grid.values.size(), 0);
  std::vector<std::uint8_t> touched(grid.vertices(), 0);
  radiance_detail::scatter_gradients(samples, grid.resolution, 0, grid.resolution, gradient,
                                     touched);
  int checked = 0;
  double largest = 0;
  for (std::size_t i = 0; i < grid.values.size(); ++i) {
    Grid plus = grid, minus = grid;
    plus.values[i] += 1e-2f;
    minus.values[i] -= 1e-2f;
    const double h = static_cast<double>(plus.values[i]) - static_cast<double>(minus.values[i]);
    const double numeric = (loss(plus, nullptr) - loss(minus, nullptr)) / h;
    largest = std::max(largest, std::abs(numeric));
    EXPECT_NEAR(gradient[i], numeric, 1e-4 + 1e-3 * std::abs(numeric)) << "value " << i;
    checked += numeric != 0 ? 1 : 0;
  }
  EXPECT_GT(checked, 100);  // most of the 256 values influence some ray
  EXPECT_GT(largest, 1e-2);
}

TEST(RadianceField, BlockSkippingRendersWhatTheCellTestRenders) {
  // A 40^3 grid whose density is high only in a ball of radius 0.3 off the centre: most 8^3
  // blocks are empty. Jumping over them must not change any ray's colour.
  Grid grid;
  grid.resolution = 40;
  grid.bound = 1;
  const float h = grid.spacing();
  for (int z = 0; z < 40; ++z)
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const Eigen::Vector3f p(-1 + h * x, -1 + h * y, -1 + h * z);
        const bool inside = (p - Eigen::Vector3f(0.2f, -0.1f, 0.3f)).norm() < 0.3f;
        grid.values.insert(grid.values.end(), {inside ? 3.0f : -20.0f, p.x(), p.y(), p.z()});
      }
  radiance_detail::Occupancy cells;
  const int n = 39;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        float largest = -1e9f;
        for (int c = 0; c < 8; ++c)
          largest = std::max(
              largest,
              grid.values[static_cast<std::size_t>(
                  (((z + (c >> 2)) * 40 + y + ((c >> 1) & 1)) * 40 + x + (c & 1)) * kChannels)]);
        cells.occupied.push_back(largest > -10 ? 1 : 0);
      }
  radiance_detail::Occupancy blocks = cells;
  radiance_detail::fill_blocks(blocks, 40);
  cells.blocks.assign(blocks.blocks.size(), 1);  // no block is skipped
  int skipped_blocks = 0;
  for (auto b : blocks.blocks) skipped_blocks += b == 0 ? 1 : 0;
  EXPECT_GT(skipped_blocks, 80);  // of 125
  radiance_detail::RaySettings settings;
  settings.step = 0.5f * h;
  settings.shift = 0;
  Random random(3);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3f origin(static_cast<float>(6 * random.uniform() - 3),
                                 static_cast<float>(6 * random.uniform() - 3), 3);
    const Eigen::Vector3f towards(static_cast<float>(0.8 * random.uniform()),
                                  static_cast<float>(0.8 * random.uniform() - 0.5),
                                  static_cast<float>(random.uniform() - 0.5));
    const radiance_detail::Ray ray{origin, (towards - origin).normalized(),
                                   static_cast<float>(random.uniform())};
    const auto a = radiance_detail::render_ray(grid, cells, settings, ray);
    const auto b = radiance_detail::render_ray(grid, blocks, settings, ray);
    EXPECT_LT((a - b).norm(), 1e-6f) << "ray " << i;
    hits += (a - settings.background).norm() > 0.1f ? 1 : 0;
  }
  EXPECT_GT(hits, 50);
}

TEST(RadianceField, BoxIntervalOfAxisRays) {
  float t0 = 0, t1 = 0;
  ASSERT_TRUE(radiance_detail::box_interval({{0, 0, -3}, {0, 0, 1}, 0.5f}, 1, t0, t1));
  EXPECT_FLOAT_EQ(t0, 2);
  EXPECT_FLOAT_EQ(t1, 4);
  EXPECT_FALSE(radiance_detail::box_interval({{0, 2, -3}, {0, 0, 1}, 0.5f}, 1, t0, t1));
  EXPECT_FALSE(radiance_detail::box_interval({{0, 0, 3}, {0, 0, 1}, 0.5f}, 1, t0, t1));
  ASSERT_TRUE(radiance_detail::box_interval({{0, 0, 0}, {0, 0, 1}, 0.5f}, 1, t0, t1));
  EXPECT_FLOAT_EQ(t0, 0);  // from inside: the camera is the start
  EXPECT_FLOAT_EQ(t1, 1);
}

TEST(RadianceField, ManyViewsReconstructTheSphereFewDoNot) {
  const auto test_views = sphere_views(8, 0.37);
  const auto options = small_options();
  const auto many = RadianceField::train(sphere_views(40, 0), options);
  const auto some = RadianceField::train(sphere_views(10, 0), options);
  const auto three = RadianceField::train(sphere_views(3, 0), options);
  const double psnr_many = mean_psnr(many, test_views);
  const double psnr_some = mean_psnr(some, test_views);
  const double psnr_three = mean_psnr(three, test_views);
  std::printf("held-out PSNR: 40 views %.2f dB, 10 views %.2f dB, 3 views %.2f dB\n", psnr_many,
              psnr_some, psnr_three);
  EXPECT_GT(psnr_many, 26.0);
  EXPECT_GT(psnr_many, psnr_some + 1.0);
  EXPECT_GT(psnr_some, psnr_three + 1.0);
  EXPECT_GT(psnr_many, psnr_three + 6.0);
  EXPECT_EQ(many.report().iterations, 300);
  EXPECT_EQ(many.report().final_grid, 24);
  EXPECT_LT(many.report().final_loss, 0.01);
}

TEST(RadianceField, SameSeedSameBitsForAnyThreadCount) {
  const auto views = sphere_views(12, 0);
  auto options = small_options();
  options.iterations = 120;
  options.threads = 1;
  const auto one = RadianceField::train(views, options);
  options.threads = 2;
  const auto two = RadianceField::train(views, options);
  options.threads = 3;
  const auto three = RadianceField::train(views, options);
  options.seed = 2;
  const auto other = RadianceField::train(views, options);
  const auto& v = views[5];
  const RgbImage image = one.render(v.camera, v.pose);
  EXPECT_EQ(image, two.render(v.camera, v.pose));
  EXPECT_EQ(image, three.render(v.camera, v.pose));
  EXPECT_EQ(one.report().final_loss, two.report().final_loss);
  EXPECT_NE(image, other.render(v.camera, v.pose));
}

TEST(RadianceField, RejectsBadInput) {
  EXPECT_THROW((void)RadianceField::train({}, small_options()), InputError);
  auto views = sphere_views(2, 0);
  views[1].image.width = 39;
  EXPECT_THROW((void)RadianceField::train(views, small_options()), InputError);
  auto options = small_options();
  options.grid_growth_at = {};
  EXPECT_THROW((void)RadianceField::train(sphere_views(2, 0), options), InputError);
  options = small_options();
  options.rays_per_batch = 0;
  EXPECT_THROW((void)RadianceField::train(sphere_views(2, 0), options), InputError);
}

}  // namespace
}  // namespace osvp
