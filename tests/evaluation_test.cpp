// Evaluation on ground truth: geometric coverage proxies against geometric truths (the sphere
// seen from the hemisphere, one view, two views, duplicates), monotonicity, agreement with the
// planner's instance, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "analysis/evaluation/coverage_proxies.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/views/view_space.hpp"
#include "instances/visibility/instance_builder.hpp"
#include "instances/visibility/visibility_fast.hpp"
#include "instances/visibility/visibility_instance.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Eigen::Vector3d> candidate_positions() {
  const auto directions = testing::tammes_directions(144);
  std::vector<Eigen::Vector3d> positions;
  for (const auto& d : directions) positions.push_back(3 * d);
  return positions;
}

TriangleMesh normalized(const std::string& shape) {
  return normalize_mesh(builtin_shape(shape)).mesh;
}

// Exposed voxels of the unit sphere whose direction u lies within `angle` of the direction of
// one of the positions.
std::int32_t exposed_within(const SurfaceVoxels& voxels, const std::vector<char>& exposed,
                            const std::vector<Eigen::Vector3d>& positions, double angle) {
  std::int32_t n = 0;
  for (std::size_t i = 0; i < voxels.centres.size(); ++i) {
    if (!exposed[i]) continue;
    const Eigen::Vector3d u = voxels.centres[i].normalized();
    double nearest = kPi;
    for (const auto& c : positions) nearest = std::min(nearest, std::acos(u.dot(c.normalized())));
    n += nearest <= angle ? 1 : 0;
  }
  return n;
}

// A point u of the unit sphere is visible from c (|c| = 3) iff u . c / 3 >= 1/3, i.e. within
// acos(1/3) = 70.5 degrees of c's direction. The expected share is the share of exposed voxels
// whose direction is that close to a view. Near the rim of a visible cap the rays graze and the
// voxel shell's steps hide each other, hence the tolerance; the bracket uses the angles
// 70.5 - 20 and 70.5 + 10 (the lowest of the 144 candidates see the bottom half at grazing
// incidence over a wide band).
struct SphereExpectation {
  double share = 0;
  std::int32_t surely = 0, possibly = 0;
};
SphereExpectation expected_on_sphere(const SurfaceVoxels& voxels,
                                     const std::vector<Eigen::Vector3d>& positions) {
  const std::vector<char> exposed = exposed_voxels(voxels);
  const double cap = std::acos(1.0 / 3), degree = kPi / 180;
  const auto total = static_cast<double>(std::count(exposed.begin(), exposed.end(), 1));
  return {exposed_within(voxels, exposed, positions, cap) / total,
          exposed_within(voxels, exposed, positions, cap - 20 * degree),
          exposed_within(voxels, exposed, positions, cap + 10 * degree)};
}

TEST(CoverageProxies, ExposedVoxelsAreWhatViewsFromAllAroundSee) {
  // The denominator of the shares: on the sphere and the mug, the exposed voxels are exactly
  // the voxels seen by 100 views on each hemisphere (radius 3; 2000 give the same), and about
  // 58% of the sphere's shell (its inner layer is hidden behind the outer one from everywhere).
  std::vector<Eigen::Vector3d> around;
  for (const auto& d : hemisphere_spiral(100)) {
    around.push_back(3 * d);
    around.push_back(3 * Eigen::Vector3d(d.x(), d.y(), -d.z()));
  }
  std::vector<CameraPose> poses;
  for (const auto& p : around) poses.push_back(look_at(p));
  for (const char* shape : {"sphere", "default"}) {
    const SurfaceVoxels voxels = voxelize_surface(normalized(shape), grid_resolution(50));
    const std::vector<char> exposed = exposed_voxels(voxels);
    const VoxelCoverage c =
        voxel_coverage(voxels, around, compute_visibility_fast(voxels, poses, VisibilityOptions{}));
    std::int32_t mismatches = 0;
    for (std::size_t i = 0; i < exposed.size(); ++i)
      mismatches += (exposed[i] != 0) != (c.views[i] > 0) ? 1 : 0;
    EXPECT_EQ(mismatches, 0) << shape;
    if (std::string(shape) == "sphere") {
      const double share = static_cast<double>(std::count(exposed.begin(), exposed.end(), 1)) /
                           static_cast<double>(exposed.size());
      EXPECT_NEAR(share, 0.58, 0.02);
    }
  }
}

TEST(CoverageProxies, TheHemisphereViewsSeeTheSphereButItsBottomCap) {
  // From the continuous upper hemisphere all but the bottom cap of angular radius 19.5 degrees
  // would be visible (by area 97.1% of the sphere; by exposed voxels, whose density varies with
  // the normal, 95.9% for the 144 directions). The first-hit rule loses more in the grazing band
  // above that cap (incidence 55 to 70.5 degrees, where the shell's steps hide each other), so the
  // measured share lies in the bracket and below the exact value; everything at least 20 degrees
  // inside some view's cap, which includes the whole upper hemisphere, is seen.
  const TriangleMesh sphere = normalized("sphere");
  const auto positions = candidate_positions();
  const CoverageProxies p = evaluate_views_on_mesh(sphere, positions, 1, EvaluationOptions{});
  const SurfaceVoxels voxels = voxelize_surface(sphere, grid_resolution(50));
  ASSERT_EQ(p.true_voxels, voxels.size());
  const SphereExpectation e = expected_on_sphere(voxels, positions);
  std::cout << "sphere from 144 views: share of exposed voxels seen by >= 1 = " << p.share_seen_by_1
            << ", exact cap rule " << e.share << "\n";
  EXPECT_GE(p.seen_by_1, e.surely);
  EXPECT_LE(p.seen_by_1, e.possibly);
  EXPECT_LE(p.share_seen_by_1, e.share);
  EXPECT_GT(p.share_seen_by_1, 0.88);
  EXPECT_LT(p.share_seen_by_1, 0.95);  // the bottom is never seen
  const std::vector<char> exposed = exposed_voxels(voxels);
  std::vector<CameraPose> poses;
  for (const auto& c : positions) poses.push_back(look_at(c));
  const VoxelCoverage c = voxel_coverage(
      voxels, positions, compute_visibility_fast(voxels, poses, VisibilityOptions{}));
  for (std::size_t i = 0; i < voxels.centres.size(); ++i) {
    if (exposed[i] && voxels.centres[i].z() >= 0) {
      ASSERT_GT(c.views[i], 0) << i;
    }
  }
  EXPECT_EQ(p.seen_by_alpha, p.seen_by_1);
  EXPECT_EQ(p.views, 144);
  // The seen part is seen from wide baselines by these views.
  EXPECT_GT(p.share_seen_by_2, 0.85);
  EXPECT_GT(p.mean_widest_baseline_degrees, 60);
  // The nearest two candidates are the set's minimum angular separation apart, on radius 3.
  std::vector<Eigen::Vector3d> directions;
  for (const auto& c : positions) directions.push_back(c.normalized());
  const double separation = min_angular_separation_degrees(directions);
  EXPECT_GT(separation, 12.63);  // osvp's 144-view set is better spread than the authors' 12.63
  EXPECT_NEAR(p.min_nearest_view_distance, 2 * 3 * std::sin(separation / 2 * kPi / 180), 1e-9);
}

TEST(CoverageProxies, OneViewSeesItsCapOnceAndHasNoSpread) {
  const TriangleMesh sphere = normalized("sphere");
  const std::vector<Eigen::Vector3d> view{Eigen::Vector3d(0.5, 1, 2.8)};
  const CoverageProxies p = evaluate_views_on_mesh(sphere, view, 2, EvaluationOptions{});
  const SphereExpectation e =
      expected_on_sphere(voxelize_surface(sphere, grid_resolution(50)), view);
  std::cout << "sphere from 1 view: share seen = " << p.share_seen_by_1 << ", exact cap rule "
            << e.share << "\n";
  EXPECT_GE(p.seen_by_1, e.surely);
  EXPECT_LE(p.seen_by_1, e.possibly);
  EXPECT_LE(p.share_seen_by_1, e.share);
  EXPECT_EQ(p.seen_by_2, 0);
  EXPECT_EQ(p.seen_by_alpha, 0);
  EXPECT_EQ(p.share_baseline_above_threshold, 0);
  EXPECT_TRUE(std::isnan(p.mean_widest_baseline_degrees));
  EXPECT_TRUE(std::isnan(p.min_nearest_view_distance));
  const nlohmann::ordered_json j = coverage_proxies_to_json(p);
  EXPECT_TRUE(j["mean_widest_baseline_degrees"].is_null());
  EXPECT_TRUE(j["min_nearest_view_distance_m"].is_null());
  EXPECT_NE(j["proxies"].get<std::string>().find("geometric"), std::string::npos);
  EXPECT_EQ(j["seen_by_1"], p.seen_by_1);
  EXPECT_EQ(j["exposed_voxels"], p.exposed_voxels);
}

TEST(CoverageProxies, AddingViewsNeverLowersTheShares) {
  // Random positions around the mug (a self-occluding shape): prefixes of one sequence.
  const TriangleMesh mug = normalized("default");
  const SurfaceVoxels voxels = voxelize_surface(mug, grid_resolution(50));
  Random random(5);
  std::vector<Eigen::Vector3d> all;
  for (int k = 0; k < 40; ++k) {
    Eigen::Vector3d d(2 * random.uniform() - 1, 2 * random.uniform() - 1, random.uniform());
    all.push_back((2 + random.uniform()) * d.normalized());
  }
  CoverageProxies previous;
  for (std::size_t n : {1u, 2u, 3u, 5u, 8u, 13u, 21u, 40u}) {
    const std::vector<Eigen::Vector3d> views(all.begin(), all.begin() + n);
    const CoverageProxies p = evaluate_views_on_voxels(voxels, views, 3, EvaluationOptions{});
    EXPECT_EQ(p.views, static_cast<std::int32_t>(n));
    EXPECT_GE(p.seen_by_1, previous.seen_by_1) << n;
    EXPECT_GE(p.seen_by_2, previous.seen_by_2) << n;
    EXPECT_GE(p.seen_by_alpha, previous.seen_by_alpha) << n;
    EXPECT_GE(p.share_baseline_above_threshold, previous.share_baseline_above_threshold) << n;
    EXPECT_GE(p.mean_views_per_voxel, previous.mean_views_per_voxel) << n;
    EXPECT_GE(p.seen_by_1, p.seen_by_2);
    EXPECT_GE(p.seen_by_2, p.seen_by_alpha);
    previous = p;
  }
  EXPECT_GT(previous.share_seen_by_alpha, 0.5);
}

TEST(CoverageProxies, TwoViewsHaveDispersionHalfTheirBaseline) {
  // For two unit vectors the angle of each to their mean direction is half the angle between
  // them; the widest baseline is the angle between the directions from the voxel to the views.
  const TriangleMesh sphere = normalized("sphere");
  const SurfaceVoxels voxels = voxelize_surface(sphere, grid_resolution(50));
  const std::vector<Eigen::Vector3d> views{Eigen::Vector3d(0, 0.2, 3), Eigen::Vector3d(2, 0, 2.2)};
  std::vector<CameraPose> poses{look_at(views[0]), look_at(views[1])};
  const Visibility visibility = compute_visibility_fast(voxels, poses, VisibilityOptions{});
  const VoxelCoverage c = voxel_coverage(voxels, views, visibility);
  std::int32_t both = 0;
  for (std::size_t i = 0; i < c.views.size(); ++i) {
    if (c.views[i] < 2) {
      EXPECT_EQ(c.widest_baseline_degrees[i], 0);
      continue;
    }
    ++both;
    const Eigen::Vector3d a = (views[0] - voxels.centres[i]).normalized();
    const Eigen::Vector3d b = (views[1] - voxels.centres[i]).normalized();
    EXPECT_NEAR(c.widest_baseline_degrees[i], std::acos(a.dot(b)) * 180 / kPi, 1e-9);
    EXPECT_NEAR(c.dispersion_degrees[i], c.widest_baseline_degrees[i] / 2, 1e-9);
  }
  EXPECT_GT(both, 100);
  const CoverageProxies p = summarize_coverage(c, views, 2, EvaluationOptions{});
  EXPECT_EQ(p.seen_by_2, both);
  EXPECT_NEAR(p.min_nearest_view_distance, (views[0] - views[1]).norm(), 1e-12);
  EXPECT_NEAR(p.mean_dispersion_degrees, p.mean_widest_baseline_degrees / 2, 1e-9);
}

TEST(CoverageProxies, DuplicateViewsCountTwiceWithoutSpread) {
  const TriangleMesh sphere = normalized("sphere");
  const Eigen::Vector3d c(1, 1, 2.5);
  const CoverageProxies one = evaluate_views_on_mesh(sphere, {c}, 1, EvaluationOptions{});
  const CoverageProxies two = evaluate_views_on_mesh(sphere, {c, c}, 2, EvaluationOptions{});
  EXPECT_EQ(two.seen_by_2, one.seen_by_1);
  EXPECT_NEAR(two.mean_widest_baseline_degrees, 0, 1e-5);  // acos of a rounded 1
  EXPECT_EQ(two.share_baseline_above_threshold, 0);
  EXPECT_EQ(two.min_nearest_view_distance, 0);
}

TEST(CoverageProxies, CandidateViewsSeeWhatThePlannersInstanceSays) {
  // Evaluating all 144 candidates on the mesh the instance was built from gives, voxel by voxel,
  // the instance's row sizes.
  InstanceBuildOptions build;
  build.mesh = "builtin:default";
  build.views = "144";
  const BuiltInstance built = build_visibility_instance(build);
  const auto positions = built.views.positions();
  std::vector<CameraPose> poses;
  for (const auto& p : positions) poses.push_back(look_at(p));
  const VoxelCoverage c = voxel_coverage(
      built.voxels, positions, compute_visibility_fast(built.voxels, poses, VisibilityOptions{}));
  ASSERT_EQ(static_cast<std::int32_t>(c.views.size()), built.instance.num_rows());
  for (RowIndex i : index_range<RowIndex>(built.instance.num_rows()))
    ASSERT_EQ(c.views[static_cast<std::size_t>(i.value())], built.instance.matrix.row_size(i));
  const CoverageProxies p =
      evaluate_views_on_mesh(built.mesh.mesh, positions, 6, EvaluationOptions{});
  EXPECT_EQ(p.true_voxels, built.instance.num_rows());
  // Every voxel a candidate sees is exposed, so the mean over exposed voxels counts all pairs.
  const std::vector<char> exposed = exposed_voxels(built.voxels);
  for (RowIndex i : index_range<RowIndex>(built.instance.num_rows())) {
    if (built.instance.matrix.row_size(i) > 0) {
      ASSERT_TRUE(exposed[static_cast<std::size_t>(i.value())]);
    }
  }
  EXPECT_NEAR(p.mean_views_per_voxel,
              static_cast<double>(built.instance.matrix.num_nonzeros()) / p.exposed_voxels, 1e-12);
}

TEST(CoverageProxies, NearestViewDistancesByHand) {
  const std::vector<Eigen::Vector3d> v{{3, 0, 0}, {0, 3, 0}, {0, 0, 3}, {3, 0.5, 0}};
  const auto d = nearest_view_distances(v);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_NEAR(d[0], 0.5, 1e-15);
  EXPECT_NEAR(d[1], std::sqrt(9 + 6.25), 1e-15);
  EXPECT_NEAR(d[2], std::sqrt(18.0), 1e-15);
  EXPECT_NEAR(d[3], 0.5, 1e-15);
  EXPECT_TRUE(nearest_view_distances({v[0]}).empty());
}

TEST(CoverageProxies, RejectsBadInputs) {
  const TriangleMesh sphere = normalized("sphere");
  const EvaluationOptions o;
  EXPECT_THROW(evaluate_views_on_mesh(builtin_shape("box"), {{3, 0, 0}}, 1, o), InputError);
  EXPECT_THROW(evaluate_views_on_mesh(sphere, {{0.5, 0, 0}}, 1, o), InputError);
  EXPECT_THROW(evaluate_views_on_mesh(sphere, {{NAN, 0, 3}}, 1, o), InputError);
  EXPECT_THROW(evaluate_views_on_mesh(sphere, {{3, 0, 0}}, 0, o), InputError);
  EvaluationOptions bad_grid;
  bad_grid.grid = 1;
  EXPECT_THROW(evaluate_views_on_mesh(sphere, {{3, 0, 0}}, 1, bad_grid), InputError);
  const CoverageProxies none = evaluate_views_on_mesh(sphere, {}, 1, o);
  EXPECT_EQ(none.seen_by_1, 0);
  EXPECT_GT(none.true_voxels, 1000);
}

}  // namespace
}  // namespace osvp
