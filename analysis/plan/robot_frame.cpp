#include "analysis/plan/robot_frame.hpp"

#include <cmath>
#include <sstream>

#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"

namespace osvp {
namespace {

// A float that YAML 1.1 (PyYAML) and YAML 1.2 both read as a float: a '.' in the mantissa and a
// signed exponent ("1e-05" would be a string in YAML 1.1).
std::string yaml_number(double v) {
  std::string s = format_double(v);
  const auto e = s.find_first_of("eE");
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += ".0";
  if (!exponent.empty() && exponent[0] != '-' && exponent[0] != '+') exponent = "+" + exponent;
  return exponent.empty() ? mantissa : mantissa + "e" + exponent;
}

std::string yaml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string xyz(const Eigen::Vector3d& p) {
  return "{x: " + yaml_number(p.x()) + ", y: " + yaml_number(p.y()) + ", z: " + yaml_number(p.z()) +
         "}";
}

std::string xyzw(const Eigen::Quaterniond& q) {
  return "{x: " + yaml_number(q.x()) + ", y: " + yaml_number(q.y()) + ", z: " + yaml_number(q.z()) +
         ", w: " + yaml_number(q.w()) + "}";
}

}  // namespace

Eigen::Isometry3d ObjectPose::object_to_base() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = orientation.toRotationMatrix();
  t.translation() = position_m;
  return t;
}

ObjectPose object_pose_from_values(const std::vector<double>& values) {
  if (values.size() != 3 && values.size() != 7)
    throw InputError::for_field("object_pose", "takes X Y Z or X Y Z QW QX QY QZ, got " +
                                                   std::to_string(values.size()) + " values");
  for (double v : values)
    if (!std::isfinite(v)) throw InputError::for_field("object_pose", "values must be finite");
  ObjectPose pose;
  pose.position_m = Eigen::Vector3d(values[0], values[1], values[2]);
  if (values.size() == 7) {
    const Eigen::Quaterniond q(values[3], values[4], values[5], values[6]);
    // A quaternion this short is zero up to rounding: its direction means nothing.
    if (!(q.norm() > 1e-9))
      throw InputError::for_field("object_pose", "quaternion QW QX QY QZ must not be zero");
    pose.orientation = q.normalized();
  }
  return pose;
}

Eigen::Isometry3d camera_to_base(const ObjectPose& pose, const Eigen::Isometry3d& camera_to_object,
                                 double metres_per_unit) {
  Eigen::Isometry3d metric = camera_to_object;
  metric.translation() *= metres_per_unit;
  return pose.object_to_base() * metric;
}

Eigen::Vector3d point_to_base(const ObjectPose& pose, const Eigen::Vector3d& point,
                              double metres_per_unit) {
  return pose.object_to_base() * (point * metres_per_unit);
}

std::string poses_yaml(const ObjectPose& pose, const std::string& object_name,
                       const std::vector<BaseFramePose>& views,
                       const std::vector<Eigen::Vector3d>& waypoints_base) {
  std::ostringstream y;
  y << "# osvp camera poses in the robot base frame, views in visiting order.\n"
    << "# Camera frame: OpenCV optical frame (x right, y down, z towards the object).\n"
    << "format: osvp-poses\nversion: 1\n"
    << "object: " << yaml_string(object_name) << "\n"
    << "frame_id: " << yaml_string(pose.frame_id) << "\n"
    << "units: {position: m, orientation: unit quaternion x y z w}\n"
    << "object_pose:\n  position: " << xyz(pose.position_m)
    << "\n  orientation: " << xyzw(pose.orientation) << "\n"
    << "views:\n";
  for (const BaseFramePose& v : views) {
    const Eigen::Quaterniond q(v.camera_to_base.linear());
    y << "  - order: " << v.order << "\n    candidate: " << v.candidate
      << "\n    position: " << xyz(v.camera_to_base.translation())
      << "\n    orientation: " << xyzw(q.normalized()) << "\n";
  }
  y << "waypoints:" << (waypoints_base.empty() ? " []\n" : "\n");
  for (const Eigen::Vector3d& w : waypoints_base) y << "  - " << xyz(w) << "\n";
  return y.str();
}

}  // namespace osvp
