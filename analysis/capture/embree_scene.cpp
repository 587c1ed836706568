#include "analysis/capture/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace osvp {
namespace {

std::string embree_error_text(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

// One device for the process: Embree devices are thread-safe, and creating one per scene would
// repeat its CPU detection.
RTCDevice shared_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (d == nullptr)
      throw std::runtime_error("Embree: cannot create a device: " +
                               embree_error_text(rtcGetDeviceError(nullptr)));
    return d;
  }();
  return device;
}

void check(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree: ") + what + ": " + embree_error_text(code));
}

}  // namespace

EmbreeScene::EmbreeScene(const TriangleMesh& mesh) {
  RTCDevice device = shared_device();
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  check(device, "cannot create a triangle geometry");
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    check(device, "cannot allocate the mesh buffers");
    throw std::runtime_error("Embree: cannot allocate the mesh buffers");
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int a = 0; a < 3; ++a)
      vertices[3 * i + static_cast<std::size_t>(a)] = static_cast<float>(mesh.vertices[i][a]);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      indices[3 * i + static_cast<std::size_t>(k)] =
          static_cast<unsigned>(mesh.triangles[i][static_cast<std::size_t>(k)]);
  rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
  rtcCommitGeometry(geometry);
  scene_ = rtcNewScene(device);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
  try {
    check(device, "cannot build the scene");
  } catch (...) {
    rtcReleaseScene(scene_);
    throw;
  }
}

EmbreeScene::~EmbreeScene() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

std::optional<RayHit> EmbreeScene::intersect(const Eigen::Vector3d& origin,
                                             const Eigen::Vector3d& direction, double t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit ray{};
  ray.ray.org_x = static_cast<float>(origin.x());
  ray.ray.org_y = static_cast<float>(origin.y());
  ray.ray.org_z = static_cast<float>(origin.z());
  ray.ray.dir_x = static_cast<float>(direction.x());
  ray.ray.dir_y = static_cast<float>(direction.y());
  ray.ray.dir_z = static_cast<float>(direction.z());
  ray.ray.tnear = 0;
  ray.ray.tfar =
      std::isinf(t_max) ? std::numeric_limits<float>::infinity() : static_cast<float>(t_max);
  ray.ray.mask = ~0u;
  ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &ray);
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return RayHit{ray.ray.tfar, static_cast<std::int32_t>(ray.hit.primID), ray.hit.u, ray.hit.v};
}

void EmbreeScene::intersect_packet(const Eigen::Vector3d& origin, const Eigen::Vector3d* directions,
                                   int count, std::optional<RayHit>* hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) int valid[16];
  alignas(64) RTCRayHit16 packet;
  for (int k = 0; k < 16; ++k) {
    valid[k] = k < count ? -1 : 0;
    const Eigen::Vector3d& d = directions[k < count ? k : 0];
    packet.ray.org_x[k] = static_cast<float>(origin.x());
    packet.ray.org_y[k] = static_cast<float>(origin.y());
    packet.ray.org_z[k] = static_cast<float>(origin.z());
    packet.ray.dir_x[k] = static_cast<float>(d.x());
    packet.ray.dir_y[k] = static_cast<float>(d.y());
    packet.ray.dir_z[k] = static_cast<float>(d.z());
    packet.ray.tnear[k] = 0;
    packet.ray.tfar[k] = std::numeric_limits<float>::infinity();
    packet.ray.time[k] = 0;
    packet.ray.mask[k] = ~0u;
    packet.ray.id[k] = static_cast<unsigned>(k);
    packet.ray.flags[k] = 0;
    packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, scene_, &context, &packet);
  for (int k = 0; k < count; ++k) {
    if (packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID)
      hits[k].reset();
    else
      hits[k] = RayHit{packet.ray.tfar[k], static_cast<std::int32_t>(packet.hit.primID[k]),
                       packet.hit.u[k], packet.hit.v[k]};
  }
}

}  // namespace osvp
