// The whole visibility stage in one call: mesh -> normalized mesh -> surface voxels -> view space
// and poses -> visibility -> raw instance, with the time of each stage (for `osvp instance`).
#pragma once

#include <memory>

#include <string>
#include <vector>

#include "instances/base/enum_names.hpp"
#include "instances/instance.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/views/view_space.hpp"
#include "instances/visibility/visibility_instance.hpp"
#include "instances/visibility/visibility_rays.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace osvp {

enum class VisibilityMethod { kFast, kReference };

inline constexpr EnumNames<VisibilityMethod, 2> kVisibilityMethodNames{
    {{VisibilityMethod::kFast, "fast"}, {VisibilityMethod::kReference, "reference"}}};

struct InstanceBuildOptions {
  std::string mesh;  // a mesh file, or builtin:NAME
  // A mesh in memory (e.g. a degraded prior) used instead of loading `mesh`, which then only
  // labels it in the provenance; `name` overrides the instance name derived from `mesh`.
  std::shared_ptr<const TriangleMesh> mesh_data;
  std::string name;
  std::string views = "144";  // a count N (solve the Tammes problem) or a file of directions
  int grid = 50;              // cells across [-1, 1]: resolution 2 / grid
  double view_radius = 3;     // object units
  double object_radius_m = 0.1;
  // Applied to the mesh before normalization: places a generated mesh in the robot's frame.
  Eigen::Matrix3d mesh_rotation = Eigen::Matrix3d::Identity();
  VisibilityMethod method = VisibilityMethod::kFast;
  VisibilityOptions visibility;
  TammesOptions tammes;
};

struct StageTime {
  std::string stage;
  double seconds = 0;
};

struct BuiltInstance {
  Instance instance;
  NormalizedMesh mesh;
  SurfaceVoxels voxels;
  ViewSpace views;
  std::vector<StageTime> times;
};

// "builtin:NAME" or a mesh file (load_mesh).
// `sha256` (if given) receives the file's digest, empty for a built-in shape.
TriangleMesh load_mesh_source(const std::string& spec, std::string* sha256 = nullptr);
// A decimal count N solves the Tammes problem for N views; anything else is read as a file (write
// ./144 for a file named 144). Throws InputError for a bad count or file.
// solve_tammes(n): the shipped set (shipped_tammes_set) when there is one for n and the options are
// the defaults, else from a per-user cache (bit-identical to a fresh solve), else solved and
// cached.
std::vector<Eigen::Vector3d> cached_tammes_directions(int n, const TammesOptions& tammes);
ViewSpace make_view_space(const std::string& spec, double radius, const TammesOptions& tammes = {});
std::string visibility_method_name(VisibilityMethod method);

// Throws InputError for bad parameters (grid < 2, radii not positive, ...), meshes or view files.
BuiltInstance build_visibility_instance(const InstanceBuildOptions& options);

// The instance's name for a mesh source: the file's stem, or the built-in shape's name.
std::string instance_name_for(const std::string& mesh_spec);

}  // namespace osvp
