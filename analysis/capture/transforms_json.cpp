#include "analysis/capture/transforms_json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "analysis/verification/solution_file.hpp"
#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"

namespace osvp {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// Images larger than this are surely a typo, and the renderer allocates w * h pixels.
constexpr int kMaxImageSide = 16384;
constexpr double kRigidTolerance = 1e-6;

const Eigen::Matrix4d& opengl_flip() {
  static const Eigen::Matrix4d flip = Eigen::Vector4d(1, -1, -1, 1).asDiagonal();
  return flip;
}

// Reads the typed fields of one JSON object, failing with "SOURCE: WHERE: problem".
class Fields {
 public:
  Fields(const Json& object, std::string source, std::string where)
      : j_(object), source_(std::move(source)), where_(std::move(where)) {
    if (!j_.is_object()) fail("must be a JSON object");
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(source_, 0, (where_.empty() ? "" : where_ + ": ") + problem);
  }
  [[nodiscard]] bool has(const char* key) const { return j_.contains(key) && !j_[key].is_null(); }
  [[nodiscard]] const Json& at(const char* key) const {
    if (!has(key)) fail(std::string("missing \"") + key + "\"");
    return j_[key];
  }

  double number(const char* key) const { return number_value(at(key), key); }
  double number_or(const char* key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }
  double positive(const char* key) const {
    const double v = number(key);
    if (!(v > 0)) fail(std::string("\"") + key + "\" must be positive");
    return v;
  }
  std::int64_t integer(const char* key, std::int64_t lo, std::int64_t hi) const {
    const Json& v = at(key);
    if (!v.is_number_integer()) fail(std::string("\"") + key + "\" must be an integer");
    const auto value = v.get<std::int64_t>();
    if (value < lo || value > hi)
      fail(std::string("\"") + key + "\" must be in [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "], got " + std::to_string(value));
    return value;
  }
  std::string text(const char* key) const {
    const Json& v = at(key);
    if (!v.is_string()) fail(std::string("\"") + key + "\" must be a string");
    return v.get<std::string>();
  }
  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix(const char* key) const {
    const Json& v = at(key);
    const std::string shape = std::to_string(Rows) + " rows of " + std::to_string(Cols);
    if (!v.is_array() || v.size() != Rows)
      fail(std::string("\"") + key + "\" must be " + shape + " numbers");
    Eigen::Matrix<double, Rows, Cols> m;
    for (int r = 0; r < Rows; ++r) {
      const Json& row = v[static_cast<std::size_t>(r)];
      if (!row.is_array() || row.size() != Cols)
        fail(std::string("\"") + key + "\" must be " + shape + " numbers");
      for (int c = 0; c < Cols; ++c) m(r, c) = number_value(row[static_cast<std::size_t>(c)], key);
    }
    return m;
  }
  Eigen::Vector3d vector3(const char* key) const {
    const Json& v = at(key);
    if (!v.is_array() || v.size() != 3) fail(std::string("\"") + key + "\" must be 3 numbers");
    return {number_value(v[0], key), number_value(v[1], key), number_value(v[2], key)};
  }

 private:
  double number_value(const Json& v, const char* key) const {
    if (!v.is_number()) fail(std::string("\"") + key + "\" must be a number");
    const double value = v.get<double>();
    if (!std::isfinite(value)) fail(std::string("\"") + key + "\" must be finite");
    return value;
  }

  const Json& j_;
  std::string source_;
  std::string where_;
};

bool is_rotation(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
             kRigidTolerance &&
         std::abs(r.determinant() - 1) <= kRigidTolerance;
}

void check_file_path(const std::string& path, const Fields& f) {
  const fs::path p(path);
  if (path.empty() || !p.is_relative() || p.has_root_name())
    f.fail("\"file_path\" must be a relative path, got '" + path + "'");
  for (const auto& part : p)
    if (part == "..") f.fail("\"file_path\" must not contain '..', got '" + path + "'");
  if (p.extension() != ".png") f.fail("\"file_path\" must end in .png, got '" + path + "'");
}

void read_camera(const Fields& f, CameraIntrinsics& camera) {
  if (f.has("camera_model")) {
    const std::string model = f.text("camera_model");
    if (model != "OPENCV" && model != "PINHOLE")
      f.fail("\"camera_model\" must be OPENCV or PINHOLE (an undistorted pinhole), got \"" + model +
             "\"");
  }
  camera.width = static_cast<int>(f.integer("w", 1, kMaxImageSide));
  camera.height = static_cast<int>(f.integer("h", 1, kMaxImageSide));
  camera.fx = f.positive("fl_x");
  camera.fy = f.positive("fl_y");
  camera.cx = f.number("cx");
  camera.cy = f.number("cy");
  for (const char* k : {"k1", "k2", "k3", "k4", "p1", "p2"})
    if (f.number_or(k, 0) != 0)
      f.fail(std::string("\"") + k + "\" must be 0: distortion is not supported");
}

TransformsOsvp read_osvp_block(const Json& j, const std::string& source) {
  const Fields f(j, source, "\"osvp\"");
  TransformsOsvp o;
  if (f.has("units")) o.units = f.text("units");
  if (o.units != "object") f.fail("\"units\" must be \"object\", got \"" + o.units + "\"");
  if (f.has("metres_per_unit")) o.metres_per_unit = f.positive("metres_per_unit");
  if (f.has("mesh")) o.mesh = f.text("mesh");
  if (f.has("normalization")) {
    const Fields n(f.at("normalization"), source, "\"osvp\".\"normalization\"");
    o.centre = n.vector3("centre");
    o.scale = n.positive("scale");
  }
  if (f.has("mesh_rotation")) {
    o.mesh_rotation = f.matrix<3, 3>("mesh_rotation");
    if (!is_rotation(o.mesh_rotation))
      f.fail("\"mesh_rotation\" is not a rotation (orthonormal, determinant +1)");
  }
  return o;
}

TransformsFrame read_frame(const Json& j, const std::string& source, std::size_t index) {
  const Fields f(j, source, "frame " + std::to_string(index));
  TransformsFrame frame;
  frame.file_path = f.text("file_path");
  check_file_path(frame.file_path, f);
  frame.transform_matrix = f.matrix<4, 4>("transform_matrix");
  const Eigen::Matrix4d& m = frame.transform_matrix;
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
    f.fail("\"transform_matrix\" must have the last row 0 0 0 1");
  if (!is_rotation(m.topLeftCorner<3, 3>()))
    f.fail(
        "\"transform_matrix\" is not rigid (its rotation part is not orthonormal with "
        "determinant +1)");
  constexpr std::int64_t kMax = 1 << 30;
  if (f.has("osvp_view")) frame.view = static_cast<std::int32_t>(f.integer("osvp_view", 0, kMax));
  if (f.has("osvp_order"))
    frame.order = static_cast<std::int32_t>(f.integer("osvp_order", 0, kMax));
  return frame;
}

OrderedJson matrix_json(const Eigen::MatrixXd& m) {
  OrderedJson rows = OrderedJson::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    OrderedJson row = OrderedJson::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

Eigen::Matrix4d opengl_camera_to_world(const CameraPose& pose) {
  return pose.matrix() * opengl_flip();
}

CameraPose pose_from_opengl(const Eigen::Matrix4d& c2w_opengl) {
  CameraPose pose;
  pose.camera_to_world.matrix() = c2w_opengl * opengl_flip();
  return pose;
}

TransformsFrame make_frame(const CameraPose& pose, std::int32_t view, std::int32_t order) {
  char name[64];
  std::snprintf(name, sizeof name, "images/view_%03d.png", order);
  TransformsFrame frame;
  frame.file_path = name;
  frame.transform_matrix = opengl_camera_to_world(pose);
  frame.view = view;
  frame.order = order;
  return frame;
}

void set_transforms_intrinsics(nlohmann::ordered_json& j, const CameraIntrinsics& c) {
  j["camera_model"] = "OPENCV";
  j["w"] = c.width;
  j["h"] = c.height;
  j["fl_x"] = c.fx;
  j["fl_y"] = c.fy;
  j["cx"] = c.cx;
  j["cy"] = c.cy;
  j["k1"] = 0;
  j["k2"] = 0;
  j["p1"] = 0;
  j["p2"] = 0;
  j["camera_angle_x"] = 2 * std::atan(c.width / (2 * c.fx));
  j["camera_angle_y"] = 2 * std::atan(c.height / (2 * c.fy));
}

nlohmann::ordered_json transforms_to_json(const TransformsJson& t) {
  OrderedJson j;
  set_transforms_intrinsics(j, t.camera);
  j["aabb_scale"] = t.aabb_scale;
  if (t.osvp) {
    const TransformsOsvp& o = *t.osvp;
    OrderedJson& b = j["osvp"];
    b["units"] = o.units;
    b["metres_per_unit"] = o.metres_per_unit;
    b["mesh"] = o.mesh;
    b["normalization"]["centre"] = {o.centre.x(), o.centre.y(), o.centre.z()};
    b["normalization"]["scale"] = o.scale;
    b["mesh_rotation"] = matrix_json(o.mesh_rotation);
  }
  OrderedJson& frames = j["frames"] = OrderedJson::array();
  for (const TransformsFrame& f : t.frames) {
    OrderedJson frame;
    frame["file_path"] = f.file_path;
    frame["transform_matrix"] = matrix_json(f.transform_matrix);
    if (f.view >= 0) frame["osvp_view"] = f.view;
    if (f.order >= 0) frame["osvp_order"] = f.order;
    frames.push_back(frame);
  }
  return j;
}

TransformsJson transforms_from_json(const nlohmann::json& j, const std::string& source) {
  const Fields f(j, source, "");
  TransformsJson t;
  read_camera(f, t.camera);
  if (f.has("aabb_scale")) t.aabb_scale = static_cast<int>(f.integer("aabb_scale", 1, 128));
  if (f.has("osvp")) t.osvp = read_osvp_block(f.at("osvp"), source);
  const Json& frames = f.at("frames");
  if (!frames.is_array()) f.fail("\"frames\" must be an array");
  if (frames.empty()) f.fail("\"frames\" is empty");
  std::set<std::string> paths;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    t.frames.push_back(read_frame(frames[i], source, i));
    const std::string normal = fs::path(t.frames.back().file_path).lexically_normal().string();
    if (!paths.insert(normal).second)
      f.fail("frame " + std::to_string(i) + ": \"file_path\" '" + t.frames.back().file_path +
             "' repeats an earlier frame's");
  }
  return t;
}

void write_transforms_json(const std::string& path, const TransformsJson& transforms) {
  write_file_atomically(path, transforms_to_json(transforms).dump(2) + "\n");
}

std::string transforms_file_of(const std::string& path) {
  if (fs::is_directory(path)) return (fs::path(path) / kTransformsFileName).string();
  return path;
}

TransformsJson read_transforms_json(const std::string& path) {
  const std::string file = transforms_file_of(path);
  const std::string text = read_text_file(file);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file, 0, "file is empty");
  return transforms_from_json(parse_json_text(text, file), file);
}

CameraIntrinsics rescale_intrinsics(const CameraIntrinsics& camera, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw InputError("the image size must be in [1, " + std::to_string(kMaxImageSide) +
                     "] per side, got " + std::to_string(width) + "x" + std::to_string(height));
  const double sx = static_cast<double>(width) / camera.width;
  const double sy = static_cast<double>(height) / camera.height;
  CameraIntrinsics out;
  out.width = width;
  out.height = height;
  out.fx = camera.fx * sx;
  out.cx = camera.cx * sx;
  out.fy = camera.fy * sy;
  out.cy = camera.cy * sy;
  return out;
}

}  // namespace osvp
