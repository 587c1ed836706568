// Test views: area-uniform on the hemisphere, at the radius, looking at the centre, and the
// first phase of the search that keeps the stated distance from the avoided views.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/evaluation/test_views.hpp"
#include "instances/base/error.hpp"
#include "instances/views/view_space.hpp"

namespace osvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(TestViews, CountRadiusAndAreaUniformZ) {
  TestViewOptions o;
  o.count = 100;
  o.radius = 2.5;
  const TestViews views = make_test_views(o, {});
  ASSERT_EQ(views.size(), 100);
  EXPECT_EQ(views.phases_tried, 1);
  EXPECT_EQ(views.phase_degrees, 0);
  for (std::int32_t i = 0; i < views.size(); ++i) {
    EXPECT_NEAR(views.position(i).norm(), 2.5, 1e-12);
    // z = 1 - (i + 1/2) / N: equal-area bands (Archimedes), so the views are area-uniform.
    EXPECT_NEAR(views.directions[i].z(), 1 - (i + 0.5) / 100, 1e-12);
  }
  // An independent look at uniformity: the cap within 60 degrees of the zenith holds half the
  // hemisphere's area (1 - cos 60 = 1/2), so half the views; any 90-degree azimuth sector a
  // quarter of them, within a few views.
  int cap = 0, sector = 0;
  for (const auto& d : views.directions) {
    if (std::acos(d.z()) < kPi / 3) ++cap;
    if (d.x() > std::abs(d.y())) ++sector;
  }
  EXPECT_EQ(cap, 50);
  EXPECT_NEAR(sector, 25, 3);
}

TEST(TestViews, PosesLookAtTheCentre) {
  const TestViews views = make_test_views({}, {});
  for (std::int32_t i = 0; i < views.size(); i += 7) {
    const CameraPose pose = views.pose(i);
    EXPECT_NEAR((pose.position() - views.position(i)).norm(), 0, 1e-12);
    // The OpenCV camera looks along its +z column.
    EXPECT_NEAR((pose.rotation().col(2) + views.directions[i]).norm(), 0, 1e-9);
  }
}

TEST(TestViews, ShiftsToTheFirstPhaseThatKeepsItsDistance) {
  // Avoid the unshifted spiral itself: phase 0 coincides with every avoided view, so the search
  // must turn the set, and stop at the first phase that keeps 1 degree from all of them.
  const std::vector<Eigen::Vector3d> avoided = hemisphere_spiral(100, 0);
  TestViewOptions o;
  const TestViews views = make_test_views(o, avoided);
  ASSERT_GT(views.phases_tried, 1);
  EXPECT_DOUBLE_EQ(views.phase_degrees, (views.phases_tried - 1) * o.phase_step_degrees);
  EXPECT_GE(min_angle_between_degrees(views.directions, avoided), 1.0);
  EXPECT_EQ(views.min_angle_to_avoided_degrees,
            min_angle_between_degrees(views.directions, avoided));
  const double previous = (views.phase_degrees - o.phase_step_degrees) * kPi / 180;
  EXPECT_LT(min_angle_between_degrees(hemisphere_spiral(100, previous), avoided), 1.0);
  // The top view is 5.7 degrees from the zenith: turning it by phase p moves it by about
  // p sin(5.7 deg) degrees, so at least ~10 degrees of phase are needed to move 1 degree.
  EXPECT_GT(views.phase_degrees, 9.0);
}

TEST(TestViews, HandCheckedAngles) {
  EXPECT_NEAR(min_angle_between_degrees({{1, 0, 0}}, {{0, 0, 2}, {1, 1, 0}}), 45, 1e-12);
  EXPECT_EQ(min_angle_between_degrees({{1, 0, 0}}, {}), 180);
}

TEST(TestViews, BadOptionsAndAnImpossibleSeparation) {
  TestViewOptions o;
  o.count = 0;
  EXPECT_THROW(make_test_views(o, {}), InputError);
  o = {};
  o.radius = -1;
  EXPECT_THROW(make_test_views(o, {}), InputError);
  o = {};
  o.count = 30;
  o.min_separation_degrees = 30;  // 30 views cannot all be 30 degrees from 30 others
  EXPECT_THROW(make_test_views(o, hemisphere_spiral(30, 0.1)), InputError);
}

}  // namespace
}  // namespace osvp
