// render_image (ray_caster.hpp): tiles over threads, 4 x 4 packets of rays, shading.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "analysis/capture/ray_caster.hpp"
#include "instances/base/error.hpp"

namespace osvp {
namespace {

constexpr int kTile = 16;   // pixels per side of the unit of work of a thread
constexpr int kPacket = 4;  // pixels per side of a packet of rays (16 rays)

std::uint8_t to_byte(double value) {
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
}

class Shader {
 public:
  Shader(const MeshRayCaster& caster, const RenderOptions& options)
      : options_(options),
        albedo_(caster.mesh(), resolve_appearance(caster.mesh(), options.appearance),
                options.procedural, options.grey) {
    const TriangleMesh& mesh = caster.mesh();
    normals_.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
      Eigen::Vector3d n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                              .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
      if (n.squaredNorm() > 0) n.normalize();
      normals_.push_back(n);
    }
  }

  void shade(const RayHit& hit, const Eigen::Vector3d& direction, std::uint8_t* rgba) const {
    Eigen::Vector3d n = normals_[static_cast<std::size_t>(hit.triangle)];
    if (n.dot(direction) > 0) n = -n;  // the side the camera sees
    const Eigen::Vector3d light = options_.lighting == Lighting::kHeadlight
                                      ? Eigen::Vector3d(-direction)
                                      : options_.light_direction;
    const double intensity =
        options_.ambient + (1 - options_.ambient) * std::max(0.0, n.dot(light));
    const Eigen::Vector3f albedo = albedo_.at(hit.triangle, hit.u, hit.v);
    for (int c = 0; c < 3; ++c) rgba[c] = to_byte(intensity * albedo[c]);
    rgba[3] = 255;
  }

 private:
  const RenderOptions& options_;
  SurfaceAlbedo albedo_;
  std::vector<Eigen::Vector3d> normals_;
};

// The pixels of one tile, packet by packet. Rays are cast along the unnormalized direction
// R (X, Y, 1) of pixel_ray_direction (one multiply-add per axis from the previous pixel's), and
// only the directions of hits are normalized, for shading: most pixels miss.
void render_tile(const MeshRayCaster& caster, const Shader& shader, const CameraIntrinsics& camera,
                 const Eigen::Matrix3d& rotation, const Eigen::Vector3d& origin, int x0, int y0,
                 RgbaImage& image) {
  const int x_end = std::min(x0 + kTile, camera.width), y_end = std::min(y0 + kTile, camera.height);
  std::array<Eigen::Vector3d, kPacket * kPacket> directions;
  std::array<std::optional<RayHit>, kPacket * kPacket> hits;
  std::array<std::uint8_t*, kPacket * kPacket> targets{};
  for (int py = y0; py < y_end; py += kPacket)
    for (int px = x0; px < x_end; px += kPacket) {
      int count = 0;
      for (int y = py; y < std::min(py + kPacket, y_end); ++y) {
        const Eigen::Vector3d row =
            rotation.col(2) + ((y + 0.5 - camera.cy) / camera.fy) * rotation.col(1);
        for (int x = px; x < std::min(px + kPacket, x_end); ++x) {
          directions[static_cast<std::size_t>(count)] =
              row + ((x + 0.5 - camera.cx) / camera.fx) * rotation.col(0);
          targets[static_cast<std::size_t>(count)] =
              image.pixels.data() +
              4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) +
                   static_cast<std::size_t>(x));
          ++count;
        }
      }
      caster.intersect_packet(origin, directions.data(), count, hits.data());
      for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
        if (hits[k]) shader.shade(*hits[k], directions[k].normalized(), targets[k]);
    }
}

}  // namespace

Eigen::Vector3d pixel_ray_direction(const CameraIntrinsics& camera, const CameraPose& pose, int x,
                                    int y) {
  const Eigen::Vector3d in_camera((x + 0.5 - camera.cx) / camera.fx,
                                  (y + 0.5 - camera.cy) / camera.fy, 1.0);
  return (pose.rotation() * in_camera).normalized();
}

RgbaImage render_image(const MeshRayCaster& caster, const CameraIntrinsics& camera,
                       const CameraPose& pose, const RenderOptions& options) {
  if (camera.width < 1 || camera.height < 1) throw InputError("the image size must be positive");
  RenderOptions checked = options;
  if (checked.lighting == Lighting::kFixed) {
    if (!(checked.light_direction.norm() > 0)) throw InputError("the light direction is zero");
    checked.light_direction.normalize();
  }
  RgbaImage image;
  image.width = camera.width;
  image.height = camera.height;
  const std::size_t pixels =
      static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  image.pixels.resize(4 * pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    for (std::size_t c = 0; c < 3; ++c) image.pixels[4 * i + c] = checked.background[c];
    image.pixels[4 * i + 3] = 0;
  }
  const Shader shader(caster, checked);
  const Eigen::Vector3d origin = pose.position();
  const Eigen::Matrix3d rotation = pose.rotation();
  const int tiles_x = (camera.width + kTile - 1) / kTile;
  const int tiles = tiles_x * ((camera.height + kTile - 1) / kTile);
  std::atomic<int> next_tile{0};
  const auto work = [&] {
    for (int t = next_tile++; t < tiles; t = next_tile++)
      render_tile(caster, shader, camera, rotation, origin, kTile * (t % tiles_x),
                  kTile * (t / tiles_x), image);
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads =
      std::min<unsigned>(options.threads > 0 ? static_cast<unsigned>(options.threads) : hardware,
                         static_cast<unsigned>(tiles));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return image;
}

}  // namespace osvp
