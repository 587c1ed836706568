// The raw view-planning instance: which views see which surface voxels.
//
//   rows     = surface voxels, in the order of SurfaceVoxels (sorted keys)
//   columns  = candidate views, in the order of the view space
//   row i    = the views for which voxel i is a first hit (the indicator I(p, v))
//   cost 1 per view; demand 1 for a voxel seen by at least one view, 0 for one seen by none
//   (so the instance is valid and solvable); no fixed columns, no conflicts.
// Geometry: view positions and camera-to-world orientations, voxel centres, all in object units.
// The row filter (> 20 views), alpha, the start view and beta belong to the formulation stage,
// which derives the solved model from this one; nothing is dropped here.
#pragma once

#include <string>
#include <vector>

#include "instances/instance.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/views/camera.hpp"
#include "instances/views/view_space.hpp"
#include "instances/visibility/visibility_rays.hpp"

namespace osvp {

// Where the instance came from, recorded as provenance.
struct VisibilitySource {
  std::string mesh;                                  // file path, or builtin:NAME
  std::string mesh_digest;                           // e.g. "sha256:..." or "bytes:N"; may be empty
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // normalization, in mesh units
  double scale = 1;
  double object_radius_m = 0.1;                                 // metres per object unit
  Eigen::Matrix3d mesh_rotation = Eigen::Matrix3d::Identity();  // applied before normalization
  int grid = 50;
  std::string voxelization = "exact-overlap";
  std::string visibility_method;  // fast or reference
};

Instance make_visibility_instance(const std::string& name, const SurfaceVoxels& voxels,
                                  const ViewSpace& views, const std::vector<CameraPose>& poses,
                                  const Visibility& visibility, const VisibilityOptions& options,
                                  const VisibilitySource& source);

// The poses of a view space: each position looks at the origin with the protocol's up-vector rule.
std::vector<CameraPose> view_poses(const ViewSpace& views);

// Number of rows seen by more than `threshold` views (the paper keeps rows with > 20).
std::int32_t rows_seen_by_more_than(const Instance& instance, std::int32_t threshold);

}  // namespace osvp
