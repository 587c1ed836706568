// The scene of a plan on disk, for `osvp evaluate`: the true mesh in the plan's frame, the
// planned poses and intrinsics (transforms.json) and the candidate views the test views avoid.
//
// PLAN is a plan directory or its transforms.json. The mesh is placed as capture.hpp places it
// (mesh_in_plan_frame with the plan's osvp.mesh_rotation). When plan.json (written beside
// transforms.json by `osvp plan`) is there, its parameters give the candidate views
// ("views": a count N, the Tammes set osvp plans with, or a file of unit vectors, as a path
// relative to the working directory or else to the plan's directory) and "view_radius". Without
// plan.json (a transforms.json of another tool) only the planned views are avoided and the view
// radius is the mean distance of the planned cameras from the object's centre.
#pragma once

#include <string>

#include "analysis/evaluation/reconstruction_evaluation.hpp"
#include "analysis/plan/planner.hpp"

namespace osvp {

struct PlanScene {
  EvaluationScene scene;
  std::string plan_file;        // the transforms.json read
  std::string plan_json;        // plan.json beside it, "" if absent
  std::string candidate_views;  // "tammes:N", the file, or "" (none known)
  std::size_t mesh_triangles = 0;
  // How the renderer colours the truth (ray_caster.hpp): its vertex colours, or uniform grey.
  std::string appearance;
};

// Throws InputError naming the file for a bad mesh, plan or candidate-view file.
PlanScene load_plan_scene(const std::string& mesh, const std::string& plan);

// The same scene from a plan in memory (studies, benchmarks): `raw_truth` placed with the plan's
// mesh rotation, the planned poses, the candidate views and radius of the plan, the default
// intrinsics that `osvp plan` writes to transforms.json. It equals load_plan_scene of the plan's
// written outputs bit for bit (the JSON keeps every double, the OpenGL flip is exact).
EvaluationScene scene_of_plan(const PlanResult& plan, const TriangleMesh& raw_truth);

// How the renderer colours `mesh` (ray_caster.hpp): its vertex colours, or uniform grey.
std::string appearance_of(const TriangleMesh& mesh);

}  // namespace osvp
