// analysis/capture/ray_caster and embree_scene: the ray caster against analytic geometry and
// brute force, vertex colours, thread counts, and Embree against the own BVH.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/capture/capture.hpp"
#include "analysis/capture/ray_caster.hpp"
#include "instances/base/random.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/mesh/normalization.hpp"
#include "tests/capture_test_support.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::opaque_pixels;
using testing::pixel_is_clear;

// A ray origin 1.2 to 3.2 from the centre in a random direction and a random target in the
// centred unit cube, drawn in a fixed order (within one expression the order would be the
// compiler's choice).
std::pair<Eigen::Vector3d, Eigen::Vector3d> random_ray_towards_the_centre(Random& random) {
  const double distance = 1.2 + 2 * random.uniform();
  const double x = 2 * random.uniform() - 1, y = 2 * random.uniform() - 1;
  const Eigen::Vector3d origin =
      distance * Eigen::Vector3d(x, y, 2 * random.uniform() - 1).normalized();
  const double tx = random.uniform() - 0.5, ty = random.uniform() - 0.5;
  return {origin, Eigen::Vector3d(tx, ty, random.uniform() - 0.5)};
}

TEST(RayCaster, SilhouetteOfTheSphereIsTheProjectedDisc) {
  // A unit sphere on the optical axis at distance D is seen under the half-angle asin(1 / D); its
  // image is the ellipse of semi-axes fx tan, fy tan around the principal point, of area
  // pi fx fy / (D^2 - 1). The icosphere is inscribed in the sphere, so slightly smaller.
  const MeshRayCaster caster(normalize_mesh(builtin_shape("sphere")).mesh);
  const CameraIntrinsics camera;
  for (const double distance : {3.0, 3.5}) {  // the disc fits in the image
    const RgbaImage image = render_image(caster, camera, look_at({0, 0, distance}));
    const double disc = M_PI * camera.fx * camera.fy / (distance * distance - 1);
    EXPECT_NEAR(opaque_pixels(image) / disc, 1.0, 0.01) << distance;
    EXPECT_EQ(image.at(324, 248)[3], 255);
    for (const auto& [x, y] : {std::pair{0, 0}, {639, 0}, {0, 479}, {639, 479}})
      EXPECT_TRUE(pixel_is_clear(image, x, y));
  }
  // Off the axis too: a view from the side sees the same disc (the camera looks at the centre).
  const RgbaImage side = render_image(caster, camera, look_at({2, -1, 1.5}));
  const double d2 = 4 + 1 + 2.25;
  EXPECT_NEAR(opaque_pixels(side) / (M_PI * camera.fx * camera.fy / (d2 - 1)), 1.0, 0.01);
}

TEST(RayCaster, HitsTheSphereWhereTheAnalyticIntersectionIs) {
  // Rays from radius 3 towards points within 0.9 of the centre meet a sphere of radius r at
  // t(r) = -b - sqrt(b^2 - |o|^2 + r^2), b = o . d. The icosphere lies between its inscribed
  // sphere (radius r_in, the smallest distance of a face plane to the centre) and the unit
  // sphere through its vertices, so the hit lies in [t(1), t(r_in)].
  // Embree works in single precision: its hits are within 1e-6 instead of 1e-12.
  for (const auto& [engine, eps] :
       {std::pair{RayEngine::kOwnBvh, 1e-12}, {RayEngine::kEmbree, 1e-6}}) {
    const MeshRayCaster caster(normalize_mesh(builtin_shape("sphere")).mesh, engine);
    double inscribed = 1;
    for (const auto& t : caster.mesh().triangles) {
      const auto& a = caster.mesh().vertices[t[0]];
      const Eigen::Vector3d n =
          (caster.mesh().vertices[t[1]] - a).cross(caster.mesh().vertices[t[2]] - a).normalized();
      inscribed = std::min(inscribed, std::abs(n.dot(a)));
    }
    ASSERT_GT(inscribed, 0.99);
    Random random(3);
    for (int r = 0; r < 2000; ++r) {
      const Eigen::Vector3d o =
          3 * Eigen::Vector3d(2 * random.uniform() - 1, 2 * random.uniform() - 1,
                              2 * random.uniform() - 1)
                  .normalized();
      Eigen::Vector3d target;
      do {
        target = Eigen::Vector3d(2 * random.uniform() - 1, 2 * random.uniform() - 1,
                                 2 * random.uniform() - 1) *
                 0.9;
      } while (target.norm() > 0.9);
      const Eigen::Vector3d d = (target - o).normalized();
      const auto hit = caster.intersect(o, d);
      ASSERT_TRUE(hit) << r;
      const double b = o.dot(d);
      const auto t_at = [&](double radius) {
        return -b - std::sqrt(b * b - o.squaredNorm() + radius * radius);
      };
      EXPECT_GE(hit->t, t_at(1) - eps) << r;
      EXPECT_LE(hit->t, t_at(inscribed) + eps) << r;
      // The reported triangle and barycentrics give the hit point.
      const auto& tri = caster.mesh().triangles[static_cast<std::size_t>(hit->triangle)];
      const auto& vs = caster.mesh().vertices;
      const Eigen::Vector3d point =
          (1 - hit->u - hit->v) * vs[tri[0]] + hit->u * vs[tri[1]] + hit->v * vs[tri[2]];
      EXPECT_LT((point - (o + hit->t * d)).norm(), eps);
    }
    // A ray that misses, and one stopped by t_max.
    EXPECT_FALSE(caster.intersect({0, 0, 3}, {0, 1, 0}));
    EXPECT_FALSE(caster.intersect({0, 0, 3}, {0, 0, -1}, 1.5));
    EXPECT_TRUE(caster.intersect({0, 0, 3}, {0, 0, -1}, 2.5));
  }
}

TEST(RayCaster, HierarchyFindsWhatBruteForceFinds) {
  // The mug has concave parts and thin walls: near and far hits, many overlapping boxes.
  const MeshRayCaster caster(normalize_mesh(builtin_shape("default")).mesh, RayEngine::kOwnBvh);
  EXPECT_GT(caster.num_nodes(), 100);
  Random random(9);
  int hits = 0;
  for (int r = 0; r < 3000; ++r) {
    const auto [o, target] = random_ray_towards_the_centre(random);
    Eigen::Vector3d d = (target - o).normalized();
    if (r % 100 == 0) d = Eigen::Vector3d(0, 0, o.z() > 0 ? -1 : 1);  // zero components
    const auto fast = caster.intersect(o, d);
    const auto slow = caster.intersect_brute_force(o, d);
    ASSERT_EQ(fast.has_value(), slow.has_value()) << r;
    if (!fast) continue;
    ++hits;
    ASSERT_EQ(fast->triangle, slow->triangle) << r;
    ASSERT_EQ(fast->t, slow->t) << r;
  }
  EXPECT_GT(hits, 1500);
}

TEST(RayCaster, VertexColoursComeThroughWithTheShading) {
  // Two separate squares in the plane z = 0: red at x < 0, green at x > 0, seen from (0, 0, 3).
  // The fixed light l = (0.3, 0.2, 1) / |.| meets the normal (0, 0, 1) at cos = 1 / sqrt(1.13):
  // intensity 0.3 + 0.7 cos. With the headlight the centre ray has cos = 1 (full intensity).
  TriangleMesh mesh;
  const auto add_square = [&](double x0, const Eigen::Vector3f& colour) {
    const auto base = static_cast<std::int32_t>(mesh.vertices.size());
    for (const auto& [x, y] : {std::pair{x0, -0.5}, {x0 + 1, -0.5}, {x0 + 1, 0.5}, {x0, 0.5}}) {
      mesh.vertices.emplace_back(x, y, 0);
      mesh.vertex_colors.push_back(colour);
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  };
  add_square(-1, {1, 0, 0});
  add_square(0, {0, 1, 0});
  const MeshRayCaster caster(mesh);
  const CameraIntrinsics camera;
  const CameraPose pose = look_at({0, 0, 3});
  const RgbaImage image = render_image(caster, camera, pose);
  const auto pixel_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d uv = *project(camera, pose, p);
    return std::pair{static_cast<int>(uv.x()), static_cast<int>(uv.y())};
  };
  const auto expected = static_cast<std::uint8_t>(std::lround(255 * (0.3 + 0.7 / std::sqrt(1.13))));
  const auto [rx, ry] = pixel_of({-0.5, 0, 0});
  const auto [gx, gy] = pixel_of({0.5, 0, 0});
  EXPECT_EQ(std::vector<int>(image.at(rx, ry), image.at(rx, ry) + 4),
            (std::vector<int>{expected, 0, 0, 255}));
  EXPECT_EQ(std::vector<int>(image.at(gx, gy), image.at(gx, gy) + 4),
            (std::vector<int>{0, expected, 0, 255}));
  // The uniform appearance: the neutral grey. With the headlight: brighter where the surface
  // faces the camera.
  RenderOptions uniform;
  uniform.appearance = AppearanceChoice::kUniform;
  const RgbaImage grey_image = render_image(caster, camera, pose, uniform);
  EXPECT_EQ(grey_image.at(rx, ry)[0],
            static_cast<std::uint8_t>(std::lround(255 * 0.7 * (0.3 + 0.7 / std::sqrt(1.13)))));
  RenderOptions headlight;
  headlight.lighting = Lighting::kHeadlight;
  const RgbaImage lit = render_image(caster, camera, pose, headlight);
  EXPECT_GE(lit.at(rx, ry)[0], 250);
  EXPECT_EQ(lit.at(rx, ry)[1], 0);
}

TEST(RayCaster, ImagesDoNotDependOnTheThreadCount) {
  // The procedural appearance (the mug has no colours), both engines, an image size that is not a
  // multiple of the tiles or packets.
  const TriangleMesh mesh = normalize_mesh(builtin_shape("default")).mesh;
  const CameraIntrinsics small = rescale_intrinsics(CameraIntrinsics{}, 203, 141);
  const CameraPose pose = look_at({1.5, -2, 1.8});
  for (const RayEngine engine : {RayEngine::kEmbree, RayEngine::kOwnBvh}) {
    const MeshRayCaster caster(mesh, engine);
    RenderOptions options;
    options.threads = 1;
    const RgbaImage one = render_image(caster, small, pose, options);
    EXPECT_GT(opaque_pixels(one), 2000);
    for (const int threads : {2, 3, 7}) {
      options.threads = threads;
      EXPECT_TRUE(render_image(caster, small, pose, options) == one) << threads;
    }
  }
}

// Embree against the own BVH (double precision, independently tested against brute force
// above): the same hits up to single-precision rounding. Where a ray passes within rounding of
// an edge, the two may pick either triangle of the edge, or one may miss a grazing hit; both are
// allowed only that close to an edge.
double edge_margin(const RayHit& hit) {
  return std::min({hit.u, hit.v, 1 - hit.u - hit.v});
}

TEST(RayCaster, EmbreeFindsWhatTheOwnBvhFinds) {
  for (const std::string name : {"default", "sphere", "torus", "cup"}) {
    const TriangleMesh mesh = normalize_mesh(builtin_shape(name)).mesh;
    const MeshRayCaster own(mesh, RayEngine::kOwnBvh), embree(mesh, RayEngine::kEmbree);
    EXPECT_EQ(embree.num_nodes(), 0);
    Random random(11);
    int hits = 0, same_triangle = 0;
    constexpr int kRays = 4000;
    for (int r = 0; r < kRays; ++r) {
      const auto [o, target] = random_ray_towards_the_centre(random);
      const Eigen::Vector3d d = (target - o).normalized();
      const auto a = own.intersect(o, d);
      const auto b = embree.intersect(o, d);
      if (a.has_value() != b.has_value()) {
        EXPECT_LT(edge_margin(a ? *a : *b), 1e-4) << name << " ray " << r;
        continue;
      }
      if (!a) continue;
      ++hits;
      EXPECT_NEAR(b->t, a->t, 1e-5) << name << " ray " << r;
      if (a->triangle == b->triangle) {
        ++same_triangle;
        // The points the barycentrics give: single precision is ill-conditioned for grazing
        // rays (one torus ray is 1.2e-4 off), so 5e-4 object units, a tenth of a pixel at the
        // view radius, and not 1e-6.
        const auto& tri = mesh.triangles[static_cast<std::size_t>(a->triangle)];
        const auto point = [&](const RayHit& h) {
          return Eigen::Vector3d((1 - h.u - h.v) * mesh.vertices[tri[0]] +
                                 h.u * mesh.vertices[tri[1]] + h.v * mesh.vertices[tri[2]]);
        };
        EXPECT_LT((point(*a) - point(*b)).norm(), 5e-4) << name << " ray " << r;
      } else {
        EXPECT_LT(edge_margin(*a), 1e-4) << name << " ray " << r;
      }
    }
    EXPECT_GT(hits, kRays / 4) << name;
    EXPECT_GE(same_triangle, hits - hits / 200) << name;  // at most 0.5 % near edges
  }
  // t_max and packets: a packet gives the single-ray hits.
  const MeshRayCaster embree(normalize_mesh(builtin_shape("sphere")).mesh);
  EXPECT_FALSE(embree.intersect({0, 0, 3}, {0, 0, -1}, 1.5));
  EXPECT_TRUE(embree.intersect({0, 0, 3}, {0, 0, -1}, 2.5));
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < 13; ++k)
    directions.push_back(Eigen::Vector3d(0.03 * k - 0.2, 0.4 - 0.05 * k, -1).normalized());
  std::vector<std::optional<RayHit>> packet(13);
  embree.intersect_packet({0, 0, 3}, directions.data(), 13, packet.data());
  int packet_hits = 0;
  for (int k = 0; k < 13; ++k) {
    const auto single = embree.intersect({0, 0, 3}, directions[static_cast<std::size_t>(k)]);
    ASSERT_EQ(packet[static_cast<std::size_t>(k)].has_value(), single.has_value()) << k;
    if (!single) continue;
    ++packet_hits;
    EXPECT_EQ(packet[static_cast<std::size_t>(k)]->triangle, single->triangle) << k;
    EXPECT_NEAR(packet[static_cast<std::size_t>(k)]->t, single->t, 1e-6) << k;
  }
  EXPECT_GT(packet_hits, 5);
}

TEST(RayCaster, EnginesRenderTheSameImage) {
  // Pixels differ only where a ray passes within rounding of an edge or the silhouette.
  const TriangleMesh mesh = normalize_mesh(builtin_shape("default")).mesh;
  const CameraIntrinsics camera = rescale_intrinsics(CameraIntrinsics{}, 320, 240);
  const CameraPose pose = look_at({2, 1.2, 1.5});
  const RgbaImage a = render_image(MeshRayCaster(mesh, RayEngine::kOwnBvh), camera, pose);
  const RgbaImage b = render_image(MeshRayCaster(mesh, RayEngine::kEmbree), camera, pose);
  int differ = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    int most = 0;
    for (std::size_t c = 0; c < 4; ++c)
      most = std::max(most, std::abs(a.pixels[i + c] - b.pixels[i + c]));
    differ += most > 1 ? 1 : 0;
  }
  EXPECT_GT(opaque_pixels(a), 10000);
  EXPECT_LT(differ, opaque_pixels(a) / 500);
}

}  // namespace
}  // namespace osvp
