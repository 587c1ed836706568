// Simulated capture: render the planned views of a (true) mesh as the images of a NeRF dataset.
//
// Input: a mesh and a plan's transforms.json (transforms_json.hpp). Output: DIR/<file_path> for
// every frame (an RGBA PNG of the plan's intrinsics, ray_caster.hpp), so that DIR holds
// transforms.json plus its images: a complete dataset for Instant-NGP or nerfstudio.
//
// The mesh is placed in the plan's frame the way the planner places its prior: the plan's
// osvp.mesh_rotation R (identity if absent) is applied to the raw vertices (v -> R v), then the
// result is normalized by its OWN centre and scale (normalize_mesh: mean vertex at the origin,
// farthest vertex at radius 1). The normalization recorded in the plan is the prior's and is not
// used: the true object is what the robot centres its views on.
//
// Appearance: the true mesh is rendered with its own colours where it has them (vertex colours,
// else its textures), else with the seeded procedural solid texture, on a constant background
// (appearance.hpp, ray_caster.hpp). The report says which appearance the mesh got and, when a
// file's textures could not be used, why (TriangleMesh::texture_note).
//
// Where the files go: DIR defaults to the plan's directory. If DIR is another directory, the
// plan's transforms.json is copied there byte for byte, so DIR alone is the dataset. With an image
// size override (width, height), the intrinsics change, so DIR must differ from the plan's
// directory and receives a transforms.json with w, h, fl_x, fl_y, cx, cy and the camera angles
// rescaled (rescale_intrinsics; all other keys kept).
// No partial outputs and nothing destroyed: DIR is an OutputDirectory (output_directory.hpp): it
// must be new, empty or an osvp output (the plan's own directory is one), its lock is taken
// before the mesh is loaded, and the images replace only files osvp wrote there.
#pragma once

#include <functional>
#include <string>

#include "analysis/capture/ray_caster.hpp"
#include "analysis/capture/transforms_json.hpp"
#include "instances/mesh/triangle_mesh.hpp"

namespace osvp {

struct CaptureOptions {
  std::string mesh;     // mesh file or builtin:NAME (load_mesh_source)
  std::string plan;     // transforms.json or a directory holding one
  std::string out_dir;  // empty: the plan's directory
  int width = 0;        // 0 = the plan's size; both or neither must be given
  int height = 0;
  RenderOptions render;
};

struct CaptureReport {
  std::string plan_file;
  std::string out_dir;
  std::int32_t frames = 0;
  std::int64_t triangles = 0;
  CameraIntrinsics camera;                          // of the written images
  Appearance appearance = Appearance::kProcedural;  // what the mesh was rendered with
  std::string appearance_note;                      // why its textures were not used, or empty
  ProceduralTextureOptions procedural;              // used if appearance == kProcedural
  double load_seconds = 0;  // mesh loading, placement and the ray caster's hierarchy
  double render_seconds = 0;
  double write_seconds = 0;  // PNG encoding and files
};

// The raw mesh in the plan's frame (see above).
TriangleMesh mesh_in_plan_frame(const TriangleMesh& raw, const Eigen::Matrix3d& mesh_rotation);

// `before_each_frame` is called before every frame is rendered (e.g. to throw Interrupted).
// Throws InputError for a bad mesh, plan or output directory; then nothing is written.
CaptureReport capture_dataset(const CaptureOptions& options,
                              const std::function<void()>& before_each_frame = {});

}  // namespace osvp
