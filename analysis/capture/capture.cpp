#include "analysis/capture/capture.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <system_error>

#include "analysis/capture/png_image.hpp"
#include "analysis/verification/solution_file.hpp"
#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "instances/base/output_directory.hpp"
#include "instances/base/text_reader.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/visibility/instance_builder.hpp"

namespace osvp {
namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The plan's JSON with the intrinsics of another image size; every other key is kept.
std::string rescaled_transforms_text(const std::string& text, const CameraIntrinsics& camera) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  set_transforms_intrinsics(j, camera);
  return j.dump(2) + "\n";
}

void make_parent_directories(const fs::path& file) {
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  if (ec) throw InputError(file.string(), 0, "cannot create directory: " + ec.message());
}

void check_sizes(const CaptureOptions& o) {
  if ((o.width == 0) != (o.height == 0))
    throw InputError("--width and --height must be given together");
  if (o.width < 0 || o.height < 0) throw InputError("--width and --height must be positive");
}

}  // namespace

TriangleMesh mesh_in_plan_frame(const TriangleMesh& raw, const Eigen::Matrix3d& mesh_rotation) {
  TriangleMesh rotated = raw;
  for (auto& v : rotated.vertices) v = mesh_rotation * v;
  return normalize_mesh(rotated).mesh;
}

CaptureReport capture_dataset(const CaptureOptions& options,
                              const std::function<void()>& before_each_frame) {
  check_sizes(options);
  CaptureReport report;
  report.plan_file = transforms_file_of(options.plan);
  const std::string plan_text = read_text_file(report.plan_file);
  if (plan_text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(report.plan_file, 0, "file is empty");
  const TransformsJson plan =
      transforms_from_json(parse_json_text(plan_text, report.plan_file), report.plan_file);

  fs::path plan_dir = fs::path(report.plan_file).parent_path();
  if (plan_dir.empty()) plan_dir = ".";
  report.out_dir = options.out_dir.empty() ? plan_dir.string() : options.out_dir;
  const bool out_exists = fs::exists(report.out_dir);
  if (out_exists && !fs::is_directory(report.out_dir))
    throw InputError(report.out_dir, 0,
                     "the output must be a directory; a file of that name exists");
  std::error_code ec;
  const bool same_dir = out_exists && fs::equivalent(report.out_dir, plan_dir, ec);
  const bool resize = options.width > 0;
  if (resize && same_dir)
    throw InputError(report.out_dir, 0,
                     "--width/--height change the intrinsics of transforms.json: give -o DIR other "
                     "than the plan's directory");
  report.camera =
      resize ? rescale_intrinsics(plan.camera, options.width, options.height) : plan.camera;
  std::optional<std::string> transforms_copy;
  if (!same_dir)
    transforms_copy = resize ? rescaled_transforms_text(plan_text, report.camera) : plan_text;

  OutputDirectory out(report.out_dir);

  const auto load_start = std::chrono::steady_clock::now();
  const Eigen::Matrix3d rotation =
      plan.osvp ? plan.osvp->mesh_rotation : Eigen::Matrix3d::Identity();
  const MeshRayCaster caster(mesh_in_plan_frame(load_mesh_source(options.mesh), rotation));
  report.triangles = static_cast<std::int64_t>(caster.mesh().triangles.size());
  report.appearance = resolve_appearance(caster.mesh(), options.render.appearance);
  if (report.appearance != Appearance::kTexture)
    report.appearance_note = caster.mesh().texture_note;
  report.procedural = options.render.procedural;
  report.load_seconds = seconds_since(load_start);

  const auto fill = [&](const std::string& dir) {
    for (const TransformsFrame& frame : plan.frames) {
      if (before_each_frame) before_each_frame();
      const auto render_start = std::chrono::steady_clock::now();
      const RgbaImage image = render_image(
          caster, report.camera, pose_from_opengl(frame.transform_matrix), options.render);
      report.render_seconds += seconds_since(render_start);
      const auto write_start = std::chrono::steady_clock::now();
      const fs::path file = fs::path(dir) / frame.file_path;
      make_parent_directories(file);
      write_png(file.string(), image);
      report.write_seconds += seconds_since(write_start);
      ++report.frames;
    }
    if (transforms_copy)
      write_file_atomically((fs::path(dir) / kTransformsFileName).string(), *transforms_copy);
  };
  out.write(fill);
  return report;
}

}  // namespace osvp
