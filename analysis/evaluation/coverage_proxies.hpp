// Evaluation on ground truth: geometric coverage proxies of planned views on the TRUE mesh.
//
// A plan is made on a prior (a generated, possibly wrong mesh); what matters is how well the
// planned views cover the real object. Reconstruction quality itself (PSNR, SSIM of a NeRF
// trained on the images) needs training and is out of scope; these numbers are GEOMETRIC PROXIES
// for it, computed with the planner's own visibility rule on the true surface, and are labelled
// so everywhere (never as PSNR).
//
// Frame: the true mesh is normalized like a prior (normalize_mesh: mean vertex at the origin,
// farthest vertex at radius 1) and the view positions are in those object units, i.e. the robot
// centres the views on the real object. For a degraded prior, the prior's own normalization
// (centre, scale) differs from the truth's; that mismatch is part of the prior's error.
//
// Visibility: the true mesh is voxelized with the planner's voxelizer (default grid 50) and each
// planned view sees the first occupied voxel on each of its rays (compute_visibility_fast, the
// protocol's first-hit rule, with the look-at-centre camera of instances/views/camera.hpp). The
// views are plain positions: they need not be candidates of any view set (a random baseline, a
// PRV pattern and the optimized plan are evaluated alike). Two views at the same position count
// as two views (the nearest-view distance 0 shows it).
//
// Which voxels count. The voxelizer marks every cell the surface passes through, so its shell is
// one to two cells thick, and the cells of the inner layer cannot be the first hit of any ray
// from outside: on the unit sphere at grid 50 only 58% of the 11672 shell voxels can ever be
// seen. A share of all shell voxels would therefore saturate far below 1 and mostly measure the
// voxelization. The shares below are over the EXPOSED voxels instead: those with a face neighbour
// in the empty region connected to the outside (OutsideRegion's flood fill). Every first hit of a
// ray from a view outside the voxels' box is exposed (castRay walks face-adjacent cells, so the
// cell before the hit is connected to the outside), and on the sphere, torus, mug and elephant
// the exposed voxels are exactly the voxels seen by 4000 views spread over the whole sphere: the
// exposed voxels are the outer surface as any camera could see it. Exposed voxels no planned view
// can see, such as the bottom of an object standing on a table, count as unseen.
//   true_voxels, exposed_voxels     all shell voxels of the truth, and its exposed ones.
//   share_seen_by_1 / _2 / _alpha   share of exposed voxels seen by >= 1, >= 2, >= alpha planned
//                                   views. >= 1: what can be reconstructed at all; >= 2: what can
//                                   be triangulated (multi-view consistency constrains depth);
//                                   >= alpha: the plan's own coverage target, on the truth.
//   mean_views_per_voxel            mean number of planned views that see an exposed voxel.
// The spread of viewing directions. The viewing direction of voxel p from view c is the unit
// vector from p's centre to c. For a voxel seen by k >= 2 views:
//   widest baseline   the largest angle between two of its viewing directions. A NeRF (like any
//                     multi-view method) pins down a point's depth only if it is seen from
//                     directions far enough apart: depth uncertainty grows like 1 / sin(angle).
//   dispersion        the mean angle between its viewing directions and their mean direction
//                     (90 degrees if the directions cancel): how evenly the views surround the
//                     point, which also governs how well view-dependent colour is sampled. For two
//                     views it is half the widest baseline.
//   mean_widest_baseline_degrees, mean_dispersion_degrees   means over the voxels with k >= 2
//                                   (NaN if there are none; every such voxel is exposed).
//   share_baseline_above_threshold  share of the exposed voxels whose widest baseline exceeds
//                                   `spread_threshold_degrees` (default 30, a usual minimum
//                                   triangulation angle in multi-view stereo); voxels seen by < 2
//                                   views count as below. Unlike the means it cannot improve by
//                                   losing poorly seen voxels, and adding views never lowers it.
// The layout of the views themselves (the distance constraints' effect):
//   min_ / mean_nearest_view_distance   over the planned views, the distance to the nearest other
//                                   planned view, object units (NaN for fewer than 2 views).
//
// Reading the shares: the first-hit rule on a voxel shell sees little at grazing incidence (from
// about 55 degrees on, the shell's steps hide each other), so a share counts surface seen at a
// useful angle rather than every point in a view's line of sight. One view from radius 3 sees
// 24% of the unit sphere's exposed voxels although its visible cap holds 33% of them; the
// authors' 144 views see 90% (95.9% would be in their caps; the bottom cap is never in view).
// Monotonicity: adding views never lowers share_seen_by_* or share_baseline_above_threshold
// (the views are evaluated independently, and a voxel's widest baseline can only grow).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "instances/mesh/triangle_mesh.hpp"
#include "instances/visibility/visibility_rays.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace osvp {

struct EvaluationOptions {
  int grid = 50;                 // voxels across [-1, 1], as the planner's
  VisibilityOptions visibility;  // camera, max range (4 object units), threads (0 = all)
  double spread_threshold_degrees = 30;
  double metres_per_unit = 0.1;  // only for the metric copies of the distances in the JSON
};

// Geometric proxies (not image quality). Shares are in [0, 1]; angles in degrees; distances in
// object units.
struct CoverageProxies {
  std::int32_t views = 0;
  std::int32_t alpha = 1;
  int grid = 50;
  std::int32_t true_voxels = 0;                                  // all surface voxels of the truth
  std::int32_t exposed_voxels = 0;                               // the denominator of the shares
  std::int32_t seen_by_1 = 0, seen_by_2 = 0, seen_by_alpha = 0;  // voxel counts
  double share_seen_by_1 = 0, share_seen_by_2 = 0, share_seen_by_alpha = 0;
  double mean_views_per_voxel = 0;
  double spread_threshold_degrees = 30;
  double mean_widest_baseline_degrees = 0;  // over voxels seen by >= 2 views
  double mean_dispersion_degrees = 0;       // over voxels seen by >= 2 views
  double share_baseline_above_threshold = 0;
  double min_nearest_view_distance = 0;
  double mean_nearest_view_distance = 0;
  double metres_per_unit = 0.1;  // from the options, for the metric copies in the JSON
};

// Per voxel of the truth, for pictures and for the summary below.
struct VoxelCoverage {
  std::vector<char> exposed;                    // 1 if the voxel is exposed (see above)
  std::vector<std::int32_t> views;              // planned views that see the voxel
  std::vector<double> widest_baseline_degrees;  // 0 if seen by < 2 views
  std::vector<double> dispersion_degrees;       // 0 if seen by < 2 views
};

// Throws InputError if a position is not finite or not outside the unit ball (the object), or if
// it is beyond the OctoMap key range of the grid.
void check_view_positions(const std::vector<Eigen::Vector3d>& view_positions,
                          double voxel_resolution);

// Exposed voxels: a face neighbour is empty and connected to the outside of the voxels' box.
std::vector<char> exposed_voxels(const SurfaceVoxels& voxels);

// From a visibility already computed for these positions (seen_by_view[v] for position v).
VoxelCoverage voxel_coverage(const SurfaceVoxels& truth,
                             const std::vector<Eigen::Vector3d>& view_positions,
                             const Visibility& visibility);
CoverageProxies summarize_coverage(const VoxelCoverage& coverage,
                                   const std::vector<Eigen::Vector3d>& view_positions,
                                   std::int32_t alpha, const EvaluationOptions& options);

// Visibility of the positions on voxels of the truth (e.g. voxelized once for many plans).
CoverageProxies evaluate_views_on_voxels(const SurfaceVoxels& truth_voxels,
                                         const std::vector<Eigen::Vector3d>& view_positions,
                                         std::int32_t alpha, const EvaluationOptions& options);
// The whole evaluation: voxelize the normalized truth at options.grid, then as above. Throws
// InputError if the mesh is not normalized (a vertex beyond radius 1 + 1e-9), alpha < 1, the
// grid is out of range or a position is invalid.
CoverageProxies evaluate_views_on_mesh(const TriangleMesh& normalized_truth,
                                       const std::vector<Eigen::Vector3d>& view_positions,
                                       std::int32_t alpha, const EvaluationOptions& options);

// Nearest-neighbour distance of each position to the others (empty for < 2 positions).
std::vector<double> nearest_view_distances(const std::vector<Eigen::Vector3d>& positions);

// {"proxies": "geometric ...", "views": ..., ...}; NaN values become null; distances also in
// metres (x metres_per_unit).
nlohmann::ordered_json coverage_proxies_to_json(const CoverageProxies& proxies);

}  // namespace osvp
