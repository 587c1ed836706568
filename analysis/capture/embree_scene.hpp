// Nearest-hit queries against a triangle mesh with Embree 3 (Intel's ray-tracing kernels), the
// default engine of MeshRayCaster (ray_caster.hpp).
//
// The scene is one triangle geometry of the mesh's vertices in single precision, built with
// high quality and the robust flag (watertight: a ray through a shared edge cannot slip between
// its two triangles). Triangles are two-sided. The BVH is built on the calling thread only
// (device "threads=1"), so the structure, and with it the triangle reported where two are hit at
// the same distance, does not depend on the machine's core count. A committed scene is
// read-only, and queries from any number of threads are safe.
// Costs: build O(n log n); a query O(log n) expected, a packet of 16 coherent rays (one origin,
// neighbouring pixels) traverses the hierarchy once for all of them.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "analysis/capture/ray_caster.hpp"

struct RTCSceneTy;

namespace osvp {

class EmbreeScene {
 public:
  // Throws std::runtime_error with Embree's message if Embree cannot build the scene.
  explicit EmbreeScene(const TriangleMesh& mesh);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  [[nodiscard]] std::optional<RayHit> intersect(const Eigen::Vector3d& origin,
                                                const Eigen::Vector3d& direction,
                                                double t_max) const;
  // `count` <= 16 rays from `origin`, unit directions; hits[k] for directions[k].
  void intersect_packet(const Eigen::Vector3d& origin, const Eigen::Vector3d* directions, int count,
                        std::optional<RayHit>* hits) const;

 private:
  RTCSceneTy* scene_ = nullptr;
};

}  // namespace osvp
