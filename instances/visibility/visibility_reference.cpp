#include "instances/visibility/visibility_reference.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <stdexcept>

namespace osvp {
namespace {

std::vector<std::int32_t> visible_from(const octomap::OcTree& tree, const SurfaceVoxels& voxels,
                                       const CameraPose& pose, const VisibilityOptions& options) {
  const ViewRays rays = make_view_rays(voxels, pose, options);
  const octomap::point3d position(static_cast<float>(pose.position().x()),
                                  static_cast<float>(pose.position().y()),
                                  static_cast<float>(pose.position().z()));
  const octomap::point3d origin = tree.keyToCoord(tree.coordToKey(position));
  if (origin.x() != rays.origin[0] || origin.y() != rays.origin[1] || origin.z() != rays.origin[2])
    throw std::logic_error("snap_to_voxel_centre disagrees with OctoMap");
  std::vector<std::int32_t> seen;
  for (const auto& d : rays.directions) {
    octomap::point3d end;
    if (!tree.castRay(origin, octomap::point3d(d[0], d[1], d[2]), end, /*ignoreUnknown=*/true,
                      options.max_range))
      continue;
    const octomap::OcTreeKey key = tree.coordToKey(end);
    const std::int32_t hit = voxels.find(VoxelKey{{key[0], key[1], key[2]}});
    if (hit < 0) throw std::logic_error("castRay stopped in a cell that is not a surface voxel");
    seen.push_back(hit);
  }
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  return seen;
}

}  // namespace

Visibility compute_visibility_reference(const SurfaceVoxels& voxels,
                                        const std::vector<CameraPose>& views,
                                        const VisibilityOptions& options) {
  octomap::OcTree tree(voxels.resolution);
  fill_octree(voxels, tree);
  Visibility out;
  out.seen_by_view.reserve(views.size());
  for (const auto& pose : views) {
    throw_if_interrupted(options.interrupt);
    out.seen_by_view.push_back(visible_from(tree, voxels, pose, options));
  }
  return out;
}

}  // namespace osvp
