// The rays of the protocol's visibility rule, shared by both implementations.
//
// For view v and occupied voxel centre p: project p into v's image (unrounded pixel); skip p if it
// is behind the camera or outside the image. Otherwise the ray starts at v's position snapped to
// the centre of its voxel (OctoMap's keyToCoord(coordToKey(c)), in float) and points to the
// pixel deprojected at depth `max_range` (in double, then stored as float for OctoMap's point3d).
// The first occupied voxel on that ray, within `max_range` of the origin, is what v sees "at" p;
// it need not be p itself. Generating the rays once, in one place, means the reference (OctoMap
// castRay) and the fast traversal start from bit-identical origins and directions, so they can be
// compared exactly.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "instances/base/deadline.hpp"
#include "instances/views/camera.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace osvp {

struct VisibilityOptions {
  CameraIntrinsics camera;
  double max_range = 4;  // object units: castRay's maxRange and the deprojection depth
  int threads = 0;       // fast implementation only; 0 = std::thread::hardware_concurrency()
  // Ctrl-C: looked at before every view; when set, the computation throws Interrupted.
  const std::atomic<bool>* interrupt = nullptr;
};

using Float3 = std::array<float, 3>;

struct ViewRays {
  Float3 origin{};                 // snapped view position
  std::vector<Float3> directions;  // not normalized (castRay normalizes)
};

// OctoMap's cell centre of a point, as castRay's origin: float(keyToCoord(coordToKey(p))).
Float3 snap_to_voxel_centre(const Eigen::Vector3d& point, double resolution);

ViewRays make_view_rays(const SurfaceVoxels& voxels, const CameraPose& pose,
                        const VisibilityOptions& options);

// What every view sees: seen_by_view[v] = sorted unique indices of the voxels that are a first hit
// of some ray of view v.
struct Visibility {
  std::vector<std::vector<std::int32_t>> seen_by_view;
  [[nodiscard]] std::int64_t num_pairs() const;
  bool operator==(const Visibility&) const = default;
};

}  // namespace osvp
