// View space (file reader, hemisphere Tammes solver) and the camera convention.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "instances/base/error.hpp"
#include "instances/views/camera.hpp"
#include "instances/views/view_space.hpp"
#include "instances/visibility/instance_builder.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::TempDir;
constexpr double kPi = std::numbers::pi;

std::string reader_error(const std::string& content) {
  TempDir dir;
  testing::write_text(dir.file("v.txt"), content);
  try {
    read_view_directions(dir.file("v.txt"));
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("v.txt"));
  }
  return "";
}

// Area bound: the caps of angular radius theta/2 around N points of the hemisphere are disjoint
// and lie in the cap of radius 90 + theta/2 degrees, so N (1 - cos(theta/2)) <= 1 + sin(theta/2).
double area_bound_degrees(int n) {
  double lo = 0, hi = kPi;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (n * (1 - std::cos(mid / 2)) <= 1 + std::sin(mid / 2) ? lo : hi) = mid;
  }
  return lo * 180 / kPi;
}

TEST(ViewSpace, ReadsViewSetsInTheAuthorsFormat) {
  // The authors' files hold one "x y z" per line with six decimals, so their vectors are of unit
  // length only to about 1e-6; the reader accepts that and normalizes.
  const auto exact = testing::tammes_directions(144);
  std::string text = "# 144 views, six decimals\n";
  char line[96];
  for (const auto& v : exact) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f\n", v.x(), v.y(), v.z());
    text += line;
  }
  testing::TempDir dir;
  testing::write_text(dir.file("144.txt"), text);
  const auto d = read_view_directions(dir.file("144.txt"));
  ASSERT_EQ(d.size(), 144u);
  for (std::size_t k = 0; k < d.size(); ++k) {
    EXPECT_NEAR(d[k].norm(), 1.0, 1e-12);
    EXPECT_LT((d[k] - exact[k]).norm(), 2e-6) << k;
  }
  EXPECT_NEAR(min_angular_separation_degrees(d), min_angular_separation_degrees(exact), 1e-3);
}

TEST(ViewSpace, ShippedTammesSetsAreBitIdenticalToAFreshSolve) {
  // The shipped table is only a cache of solve_tammes: every set is re-solved here, so a change
  // to the solver that is not followed by a regenerated table fails.
  const std::vector<int> counts = shipped_tammes_counts();
  for (const int n : {5, 20, 40, 60, 144})
    EXPECT_NE(std::find(counts.begin(), counts.end(), n), counts.end()) << n;
  for (const int n : counts) {
    const ShippedTammesSet* shipped = shipped_tammes_set(n);
    ASSERT_NE(shipped, nullptr) << n;
    const TammesResult fresh = solve_tammes(n);
    EXPECT_EQ(shipped->directions, fresh.directions) << n;
    EXPECT_EQ(shipped->min_separation_degrees, fresh.min_separation_degrees) << n;
    EXPECT_EQ(min_angular_separation_degrees(shipped->directions), fresh.min_separation_degrees);
    EXPECT_EQ(cached_tammes_directions(n, TammesOptions{}), fresh.directions) << n;
  }
  EXPECT_EQ(shipped_tammes_set(7), nullptr);
  // Other options are never answered from the table.
  TammesOptions other;
  other.starts = 1;
  EXPECT_EQ(cached_tammes_directions(20, other), solve_tammes(20, other).directions);
}

TEST(ViewSpace, ReaderErrorsNameFileAndLine) {
  EXPECT_EQ(reader_error("0 0 1\n1 0 x\n"),
            "v.txt:2: expected a finite number for a coordinate, found 'x'");
  EXPECT_EQ(reader_error("0 0 1\n0 0 2\n"),
            "v.txt:2: direction has length 2.000000, expected 1 (tolerance 0.000100)");
  EXPECT_EQ(reader_error("0 0 1\n# comment\n0 0.6 -0.8\n"),
            "v.txt:3: direction has z = -0.800000 < 0 (not on the upper hemisphere)");
  EXPECT_EQ(reader_error("0 0 1 0\n"), "v.txt:1: expected three coordinates on the line");
  EXPECT_EQ(reader_error("0 0\n1 0 0\n"), "v.txt:1: expected three coordinates on the line");
  EXPECT_EQ(reader_error("0 0 1\n0 0 nan\n"),
            "v.txt:2: expected a finite number for a coordinate, found 'nan'");
  EXPECT_EQ(reader_error("\n# nothing\n"), "v.txt: no view directions");
  EXPECT_EQ(reader_error("0 0 1\n1 0 0\n"), "");
}

TEST(ViewSpace, MinimumSeparationOfHandCheckedSets) {
  EXPECT_NEAR(min_angular_separation_degrees(
                  {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}),
              90.0, 1e-12);
  EXPECT_NEAR(min_angular_separation_degrees(
                  {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0).normalized()}),
              45.0, 1e-12);
  EXPECT_EQ(min_angular_separation_degrees({Eigen::Vector3d::UnitZ()}), 180.0);
}

TEST(Tammes, FindsTheKnownOptimaOfFourAndFivePoints) {
  // On a closed hemisphere no four points are pairwise more than 90 degrees apart, and 90 is
  // reached (equator square; plus the pole for five).
  for (int n : {4, 5}) {
    const TammesResult r = solve_tammes(n);
    EXPECT_NEAR(r.min_separation_degrees, 90.0, 0.05) << n;
    EXPECT_LE(r.min_separation_degrees, 90.0 + 1e-9) << n;
  }
  EXPECT_NEAR(solve_tammes(2).min_separation_degrees, 180.0, 0.05);
  EXPECT_NEAR(solve_tammes(3).min_separation_degrees, 120.0, 0.05);
}

TEST(Tammes, BeatsItsSpiralStartAndRespectsTheAreaBound) {
  for (int n : {10, 24, 60}) {
    const TammesResult r = solve_tammes(n);
    ASSERT_EQ(r.directions.size(), static_cast<std::size_t>(n));
    for (const auto& d : r.directions) {
      EXPECT_NEAR(d.norm(), 1.0, 1e-12);
      EXPECT_GE(d.z(), 0.0);
    }
    EXPECT_NEAR(r.min_separation_degrees, min_angular_separation_degrees(r.directions), 1e-12);
    const double spiral = min_angular_separation_degrees(hemisphere_spiral(n));
    EXPECT_GT(r.min_separation_degrees, spiral * 1.1) << n << ": spiral " << spiral;
    EXPECT_LT(r.min_separation_degrees, area_bound_degrees(n)) << n;
  }
}

TEST(Tammes, BeatsTheAuthorsSetFor144AndIsDeterministic) {
  const TammesResult a = solve_tammes(144);
  EXPECT_GE(a.min_separation_degrees, 12.63);  // the authors' set: 12.626
  std::cout << "Tammes N = 144: min separation " << a.min_separation_degrees << " deg\n";
  // Same N, same bits (on a smaller N, to keep the suite quick).
  EXPECT_EQ(solve_tammes(40).directions, solve_tammes(40).directions);
  EXPECT_THROW(solve_tammes(0), InputError);
  EXPECT_THROW(solve_tammes(kMaxTammesViews + 1), InputError);
}

TEST(Camera, LooksAtTheCentreWithTheProtocolsUpVectorRule) {
  const CameraIntrinsics camera;
  for (const auto& d : testing::tammes_directions(144)) {
    const CameraPose pose = look_at(3 * d);
    const Eigen::Matrix3d r = pose.rotation();
    EXPECT_TRUE((r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(r.col(2).isApprox(-d, 1e-12));                        // z towards the centre
    EXPECT_NEAR(r.col(0).dot(Eigen::Vector3d::UnitY()), 0.0, 1e-12);  // x = (-z) x up is horizontal
    EXPECT_TRUE(r.col(1).isApprox(r.col(0).cross(-r.col(2)), 1e-12));  // y = x x (-z)
    EXPECT_GT(r.col(1).dot(Eigen::Vector3d::UnitY()), 0.0);  // y: +Y projected (image down)
    const auto pixel = project(camera, pose, Eigen::Vector3d::Zero());
    ASSERT_TRUE(pixel.has_value());
    EXPECT_NEAR(pixel->x(), camera.cx, 1e-9);
    EXPECT_NEAR(pixel->y(), camera.cy, 1e-9);
    // Quaternion and 4x4 agree with the rotation.
    EXPECT_TRUE(pose.orientation().toRotationMatrix().isApprox(r, 1e-12));
    const Eigen::Matrix4d m = pose.matrix();
    EXPECT_TRUE((m.block<3, 3>(0, 0).isApprox(r)));
    EXPECT_TRUE((m.block<3, 1>(0, 3).isApprox(3 * d)));
    EXPECT_EQ(m.row(3), Eigen::RowVector4d(0, 0, 0, 1));
  }
}

TEST(Camera, HandComputedPosesAndImageDirections) {
  const CameraIntrinsics camera;
  // From +Z: z = (0,0,-1), x = (0,0,1) x (0,1,0) = (-1,0,0), y = x x (0,0,1) = (0,1,0).
  const CameraPose top = look_at({0, 0, 3});
  EXPECT_TRUE(top.rotation().col(0).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(top.rotation().col(1).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(top.rotation().col(2).isApprox(Eigen::Vector3d(0, 0, -1)));
  // From +X: x = (1,0,0) x (0,1,0) = (0,0,1), y = (0,1,0). World +Y is image-down (v > cy),
  // world +Z is image-right (u > cx).
  const CameraPose side = look_at({3, 0, 0});
  EXPECT_TRUE(side.rotation().col(0).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(side.rotation().col(1).isApprox(Eigen::Vector3d(0, 1, 0)));
  const auto up = project(camera, side, {0, 0.1, 0});
  const auto right = project(camera, side, {0, 0, 0.1});
  ASSERT_TRUE(up && right);
  EXPECT_NEAR(up->y(), camera.cy + camera.fy * 0.1 / 3, 1e-9);
  EXPECT_NEAR(up->x(), camera.cx, 1e-9);
  EXPECT_NEAR(right->x(), camera.cx + camera.fx * 0.1 / 3, 1e-9);
  // Behind the camera: no pixel.
  EXPECT_FALSE(project(camera, side, {4, 0, 0}).has_value());
  // On the equator at +Y the rule is undefined; world +Z takes over and the pose stays valid.
  const CameraPose degenerate = look_at({0, 3, 0});
  EXPECT_TRUE(degenerate.rotation().allFinite());
  EXPECT_NEAR(degenerate.rotation().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(degenerate.rotation().col(2).isApprox(Eigen::Vector3d(0, -1, 0)));
}

TEST(Camera, DeprojectInvertsProjectAndTheImageHasItsBounds) {
  const CameraIntrinsics camera;
  const CameraPose pose = look_at(Eigen::Vector3d(1, 2, 2).normalized() * 3);
  const Eigen::Vector3d p(0.3, -0.2, 0.5);
  const auto pixel = project(camera, pose, p);
  ASSERT_TRUE(pixel);
  const double depth = (pose.rotation().transpose() * (p - pose.position())).z();
  EXPECT_TRUE(deproject(camera, pose, *pixel, depth).isApprox(p, 1e-12));
  EXPECT_TRUE(in_image(camera, {0, 0}));
  EXPECT_TRUE(in_image(camera, {639.999, 479.999}));
  EXPECT_FALSE(in_image(camera, {640, 10}));
  EXPECT_FALSE(in_image(camera, {10, -0.001}));
  // The whole object (radius 1 at distance 3) is inside the image.
  const Eigen::Vector3d side_dir = pose.rotation().col(0);
  const double tangent = 1 / std::sqrt(8.0);  // tan(asin(1/3))
  EXPECT_TRUE(in_image(camera, *project(camera, pose,
                                        pose.position() + 3 * (-pose.position().normalized() +
                                                               tangent * side_dir))));
}

}  // namespace
}  // namespace osvp
