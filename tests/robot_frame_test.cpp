// `osvp plan --object-pose`: base-frame poses equal the object-frame poses composed with the
// object pose, recomputed here from plan.json's object-frame fields with Eigen's quaternion
// algebra (q_base = q_object * q_camera, p_base = q_object * (s p) + t), not with the
// Isometry3d product the implementation uses.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "analysis/plan/robot_frame.hpp"
#include "analysis/verification/solution_file.hpp"
#include "instances/base/error.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::TempDir;

Eigen::Vector3d vec3(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

TEST(RobotFrame, ObjectPoseValuesAreCheckedAndNormalized) {
  const ObjectPose p = object_pose_from_values({0.5, -0.25, 0.125});
  EXPECT_EQ(p.position_m, Eigen::Vector3d(0.5, -0.25, 0.125));
  EXPECT_EQ(p.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  // (2, 0, 0, 2) normalizes to (1/sqrt2, 0, 0, 1/sqrt2): 90 degrees about z.
  const ObjectPose q = object_pose_from_values({0, 0, 0, 2, 0, 0, 2});
  EXPECT_NEAR(q.orientation.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.orientation.z(), std::sqrt(0.5), 1e-15);
  EXPECT_TRUE((q.orientation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_THROW(object_pose_from_values({0, 0, 0, 0, 0, 0, 0}), InputError);
  EXPECT_THROW(object_pose_from_values({0, 0, NAN}), InputError);
  EXPECT_THROW(object_pose_from_values({0, 0, 0, INFINITY, 0, 0, 1}), InputError);
  EXPECT_THROW(object_pose_from_values({0, 0, 0, 1}), InputError);
}

TEST(RobotFrame, BaseFramePosesAreTheObjectFramePosesComposedWithTheObjectPose) {
  TempDir dir;
  const std::string out = dir.file("plan");
  const auto r = testing::run_osvp(
      "plan --grid 20 --views 40 --alpha 2 --object-radius 0.08 "
      "--object-pose 0.6 -0.2 0.15 0.9 0.1 -0.2 0.3 --base-frame "
      "world --out '" +
      out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = parse_json_text(testing::read_text(out + "/plan.json"), "plan.json");
  ASSERT_TRUE(std::filesystem::exists(out + "/poses.yaml"));
  EXPECT_EQ(plan["robot_frame"]["frame_id"], "world");
  EXPECT_EQ(plan["robot_frame"]["quaternion_order"], "w x y z");
  const Eigen::Quaterniond qo = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3).normalized();
  const Eigen::Vector3d to(0.6, -0.2, 0.15);
  const double s = 0.08;
  const auto& views = plan["views"];
  ASSERT_GE(views.size(), 2u);
  for (const auto& v : views) {
    const auto& q = v["quaternion_wxyz"];
    const Eigen::Quaterniond qc(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                q[3].get<double>());
    const Eigen::Vector3d expected_p = qo * (s * vec3(v["position"])) + to;
    const Eigen::Quaterniond expected_q = qo * qc;
    const Eigen::Vector3d p = vec3(v["position_base_m"]);
    EXPECT_LT((p - expected_p).norm(), 1e-12) << v["order"];
    const auto& b = v["quaternion_base"];
    const Eigen::Quaterniond qb(b[0].get<double>(), b[1].get<double>(), b[2].get<double>(),
                                b[3].get<double>());
    EXPECT_NEAR(qb.norm(), 1.0, 1e-12);
    // q and -q are the same rotation.
    EXPECT_NEAR(std::abs(qb.dot(expected_q)), 1.0, 1e-12) << v["order"];
    const auto& m = v["camera_to_base"];
    const Eigen::Matrix3d expected_r = expected_q.toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(m[i][3].get<double>(), expected_p[i], 1e-12);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[i][k].get<double>(), expected_r(i, k), 1e-12);
    }
    EXPECT_EQ(m[3], nlohmann::json::parse("[0.0, 0.0, 0.0, 1.0]"));
  }
  // The object-frame fields are those of the same plan without a pose.
  const std::string plain = dir.file("plain");
  const auto r2 = testing::run_osvp(
      "plan --grid 20 --views 40 --alpha 2 --object-radius 0.08 "
      "--out '" +
      plain + "'");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_FALSE(std::filesystem::exists(plain + "/poses.yaml"));
  const auto plan2 = parse_json_text(testing::read_text(plain + "/plan.json"), "plan.json");
  ASSERT_EQ(plan2["views"].size(), views.size());
  for (std::size_t k = 0; k < views.size(); ++k) {
    EXPECT_EQ(plan2["views"][k]["camera_to_world"], views[k]["camera_to_world"]);
    EXPECT_FALSE(plan2["views"][k].contains("position_base_m"));
  }
  EXPECT_EQ(testing::read_text(plain + "/transforms.json"),
            testing::read_text(out + "/transforms.json"));
}

TEST(RobotFrame, BadObjectPoseIsOneLineAndWritesNothing) {
  TempDir dir;
  const std::string out = dir.file("plan");
  for (const std::string pose : {"0 0 0 0 0 0 0", "0 0", "0 0 0 1 0", "0 0 nan"}) {
    const auto r = testing::run_osvp("plan --grid 20 --views 40 --alpha 2 --object-pose " + pose +
                                     " --out '" + out + "'");
    EXPECT_NE(r.exit_code, 0) << pose;
    EXPECT_NE(r.err.find("--object-pose"), std::string::npos) << pose << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << pose;
  }
}

}  // namespace
}  // namespace osvp
