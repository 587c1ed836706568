// The plan's camera file, transforms.json, in the nerfstudio / Instant-NGP convention: the one
// place where this schema is written (by `osvp plan`) and read (by `osvp capture`).
//
//   { "camera_model": "OPENCV", "w": 640, "h": 480, "fl_x": .., "fl_y": .., "cx": .., "cy": ..,
//     "k1": 0, "k2": 0, "p1": 0, "p2": 0, "camera_angle_x": .., "camera_angle_y": ..,
//     "aabb_scale": 2,
//     "osvp": { "units": "object", "metres_per_unit": 0.1, "mesh": "...",
//               "normalization": {"centre": [x, y, z], "scale": s},
//               "mesh_rotation": [[3 x 3, row-major]] },
//     "frames": [ { "file_path": "images/view_000.png", "transform_matrix": [[4 x 4]],
//                   "osvp_view": 17, "osvp_order": 0 }, ... ] }
//
// transform_matrix is the camera-to-world matrix in the OpenGL / Blender convention that both
// tools expect (the camera looks along its -Z, +Y is up in the image, +X right). osvp's cameras
// (instances/views/camera.hpp) use the OpenCV convention (looks along +Z, +Y down, +X right), so
//   c2w_opengl = c2w_opencv * diag(1, -1, -1, 1),
// which is its own inverse. Intrinsics are those of the OpenCV pinhole model with the pixel (i, j)
// covering [i, i+1) x [j, j+1) (its centre at i + 0.5), as nerfstudio and Instant-NGP cast rays.
// camera_angle_x = 2 atan(w / (2 fl_x)) (and _y) are written for tools that read only the angle;
// on reading they are ignored (fl_x, fl_y are authoritative). Distortion is written as zero and
// must be zero on reading: osvp's cameras and renderer are undistorted pinholes.
//
// The "osvp" block records the frame the poses are in: object units (metres_per_unit converts),
// the prior mesh, the normalization the planner applied (mesh units: raw = centre + scale * object)
// and mesh_rotation, a rotation the planner applied to the raw mesh before normalizing (identity
// if absent). osvp_view is the candidate index of the frame's view, osvp_order its position on the
// planned path; both optional (-1 when absent).
//
// Reading is strict (a complete dataset must not be silently wrong): every problem is a one-line
// InputError "FILE: problem", naming the frame and the key. file_path must be a relative path
// without "..", ending in .png, and unique; transform_matrix a finite rigid transform (rotation
// orthonormal with determinant +1 within 1e-6, last row 0 0 0 1). Unknown keys are ignored.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "instances/views/camera.hpp"

namespace osvp {

struct TransformsFrame {
  std::string file_path;                                           // e.g. images/view_000.png
  Eigen::Matrix4d transform_matrix = Eigen::Matrix4d::Identity();  // OpenGL camera-to-world
  std::int32_t view = -1;                                          // osvp_view, -1 if absent
  std::int32_t order = -1;                                         // osvp_order, -1 if absent
};

struct TransformsOsvp {
  std::string units = "object";
  double metres_per_unit = 0.1;
  std::string mesh;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double scale = 1;
  Eigen::Matrix3d mesh_rotation = Eigen::Matrix3d::Identity();
};

struct TransformsJson {
  CameraIntrinsics camera;
  int aabb_scale = 2;
  std::optional<TransformsOsvp> osvp;  // absent in files written by other tools
  std::vector<TransformsFrame> frames;
};

// The file name inside a plan directory.
inline constexpr const char* kTransformsFileName = "transforms.json";

Eigen::Matrix4d opengl_camera_to_world(const CameraPose& pose);
CameraPose pose_from_opengl(const Eigen::Matrix4d& c2w_opengl);
// The frame of a view in the conventional layout: file images/view_NNN.png (NNN = order, 3 digits
// at least), the pose converted to OpenGL.
TransformsFrame make_frame(const CameraPose& pose, std::int32_t view, std::int32_t order);

nlohmann::ordered_json transforms_to_json(const TransformsJson& transforms);
// `source` names the file in error messages.
TransformsJson transforms_from_json(const nlohmann::json& json, const std::string& source);

// Writes atomically (temporary file, then rename).
void write_transforms_json(const std::string& path, const TransformsJson& transforms);
// `path` is the file or a directory containing transforms.json.
TransformsJson read_transforms_json(const std::string& path);
// The file a PLAN argument names: `path` itself, or path/transforms.json for a directory.
std::string transforms_file_of(const std::string& path);

// The intrinsics for images of another size: fx, cx scale by width' / width, fy, cy by
// height' / height (pixel-centre convention above). Throws InputError for sizes < 1.
CameraIntrinsics rescale_intrinsics(const CameraIntrinsics& camera, int width, int height);

}  // namespace osvp
