#include "analysis/evaluation/plan_scene.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/capture/capture.hpp"
#include "analysis/capture/transforms_json.hpp"
#include "analysis/verification/solution_file.hpp"
#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"
#include "instances/visibility/instance_builder.hpp"

namespace osvp {
namespace fs = std::filesystem;

namespace {

struct PlanParameters {
  std::string views;
  double view_radius = 0;
};

PlanParameters read_plan_parameters(const std::string& file) {
  const nlohmann::json j = parse_json_text(read_text_file(file), file);
  const auto bad = [&](const std::string& problem) { return InputError(file, 0, problem); };
  if (!j.is_object() || !j.contains("parameters") || !j["parameters"].is_object())
    throw bad("not an osvp plan.json (no \"parameters\" object)");
  const auto& p = j["parameters"];
  PlanParameters out;
  if (!p.contains("views") || !p["views"].is_string())
    throw bad("parameters.views must be a string (a count N or a file)");
  out.views = p["views"].get<std::string>();
  if (!p.contains("view_radius") || !p["view_radius"].is_number())
    throw bad("parameters.view_radius must be a number");
  out.view_radius = p["view_radius"].get<double>();
  if (!(std::isfinite(out.view_radius) && out.view_radius > 0))
    throw bad("parameters.view_radius must be positive");
  return out;
}

// A view file named in plan.json: as written (relative to the working directory, as `osvp plan`
// read it), else relative to the plan's directory.
std::string view_spec_path(const std::string& spec, const fs::path& plan_dir,
                           const std::string& plan_json) {
  if (!spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos) return spec;
  if (fs::exists(spec)) return spec;
  const fs::path beside = plan_dir / spec;
  if (fs::exists(beside)) return beside.string();
  throw InputError(plan_json, 0,
                   "parameters.views: the candidate view file '" + spec +
                       "' is not found (the test views must avoid the candidates)");
}

}  // namespace

PlanScene load_plan_scene(const std::string& mesh, const std::string& plan) {
  PlanScene out;
  out.plan_file = transforms_file_of(plan);
  const TransformsJson transforms = read_transforms_json(out.plan_file);
  if (transforms.frames.empty()) throw InputError(out.plan_file, 0, "the plan has no frame");
  fs::path plan_dir = fs::path(out.plan_file).parent_path();
  if (plan_dir.empty()) plan_dir = ".";
  EvaluationScene& scene = out.scene;
  scene.camera = transforms.camera;
  double radius_sum = 0;
  for (const TransformsFrame& frame : transforms.frames) {
    scene.training_poses.push_back(pose_from_opengl(frame.transform_matrix));
    radius_sum += scene.training_poses.back().position().norm();
  }
  scene.view_radius = radius_sum / static_cast<double>(transforms.frames.size());
  const fs::path plan_json = plan_dir / "plan.json";
  if (fs::exists(plan_json)) {
    out.plan_json = plan_json.string();
    const PlanParameters p = read_plan_parameters(out.plan_json);
    const ViewSpace views =
        make_view_space(view_spec_path(p.views, plan_dir, out.plan_json), p.view_radius);
    scene.candidate_directions = views.directions;
    scene.view_radius = p.view_radius;
    out.candidate_views = views.source;
  }
  const Eigen::Matrix3d rotation =
      transforms.osvp ? transforms.osvp->mesh_rotation : Eigen::Matrix3d::Identity();
  scene.truth = mesh_in_plan_frame(load_mesh_source(mesh), rotation);
  out.mesh_triangles = scene.truth.triangles.size();
  out.appearance = appearance_of(scene.truth);
  return out;
}

EvaluationScene scene_of_plan(const PlanResult& plan, const TriangleMesh& raw_truth) {
  EvaluationScene scene;
  scene.truth = mesh_in_plan_frame(raw_truth, plan.options.mesh_rotation);
  scene.camera = CameraIntrinsics{};
  for (const PlannedView& view : plan.views) scene.training_poses.push_back(view.pose);
  scene.candidate_directions = plan.built.views.directions;
  scene.view_radius = plan.options.view_radius;
  return scene;
}

std::string appearance_of(const TriangleMesh& mesh) {
  return mesh.vertex_colors.empty() ? "uniform grey (the mesh has no vertex colours)"
                                    : "vertex colours";
}

}  // namespace osvp
