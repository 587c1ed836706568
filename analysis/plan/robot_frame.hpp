// The robot frame: the planned camera poses in the robot's base frame, for a motion planner.
//
// The object frame is the frame of plan.json's positions: origin at the prior's centre (its mean
// vertex), z up (after --up/--front/--rotate), in object units (x object_radius_m for metres).
// The user gives the object frame's pose in the robot base frame, T_base_object = (R_o, t_o), in
// metres. A view's camera-to-object pose (R_c, p_c), p_c in object units, becomes
//
//   camera_to_base = [ R_o R_c | R_o (s p_c) + t_o ],   s = object_radius_m,
//
// and every path waypoint w becomes R_o (s w) + t_o. Only rotation and translation: the scale s
// turns object units into metres before the rigid motion, so the rotation block stays
// orthonormal. The camera frame is the OpenCV optical frame (x right, y down, z forward).
//
// poses.yaml holds the views in visiting order (position in metres, orientation as a unit
// quaternion with named fields x, y, z, w as geometry_msgs/Pose has them) and the waypoints, with
// the frame id and units stated in the file. Cost: O(views + waypoints).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace osvp {

struct ObjectPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // object origin in the base frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // unit, object-to-base
  std::string frame_id = "base_link";                               // the base frame's name

  [[nodiscard]] Eigen::Isometry3d object_to_base() const;
};

// From the flag's values X Y Z [QW QX QY QZ]: 3 (identity rotation) or 7 values, all finite; the
// quaternion is normalized and must not be zero. Throws InputError naming --object-pose.
ObjectPose object_pose_from_values(const std::vector<double>& values);

// camera_to_base of a camera-to-object pose whose translation is in object units.
Eigen::Isometry3d camera_to_base(const ObjectPose& pose, const Eigen::Isometry3d& camera_to_object,
                                 double metres_per_unit);
// A point in object units, in the base frame (metres).
Eigen::Vector3d point_to_base(const ObjectPose& pose, const Eigen::Vector3d& point,
                              double metres_per_unit);

// One view of poses.yaml.
struct BaseFramePose {
  std::int32_t order = 0;
  std::int32_t candidate = -1;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
};

// The text of poses.yaml (block YAML, numbers in shortest round-trip form).
std::string poses_yaml(const ObjectPose& pose, const std::string& object_name,
                       const std::vector<BaseFramePose>& views,
                       const std::vector<Eigen::Vector3d>& waypoints_base);

}  // namespace osvp
