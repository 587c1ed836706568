// analysis/capture/appearance: the procedural texture is seeded, view-independent and contrasted.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/capture/appearance.hpp"
#include "analysis/capture/capture.hpp"
#include "analysis/capture/ray_caster.hpp"
#include "instances/base/random.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/mesh/normalization.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

TEST(ProceduralTexture, ASurfacePointHasTheSameColourInEveryView) {
  // The pixel (320, 240) of a camera with its principal point at that pixel's centre looks along
  // the optical axis; look_at(C, P) puts P on it. Two views of the same point P from different
  // sides of its normal give the colour computed by hand from ProceduralTexture::colour(P).
  const TriangleMesh mesh = normalize_mesh(builtin_shape("sphere")).mesh;
  const MeshRayCaster caster(mesh);
  CameraIntrinsics camera;
  camera.cx = 320.5;
  camera.cy = 240.5;
  const RenderOptions options;
  const ProceduralTexture texture(options.procedural);
  const Eigen::Vector3d light = options.light_direction.normalized();
  int distinct = 0;
  Eigen::Vector3f previous(-1, -1, -1);
  for (const std::size_t t : {100u, 1234u, 2500u, 4000u}) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]],
                          c = mesh.vertices[tri[2]];
    const Eigen::Vector3d point = 0.2 * a + 0.5 * b + 0.3 * c;
    Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    if (normal.dot(point) < 0) normal = -normal;
    const Eigen::Vector3d side = normal.unitOrthogonal();
    const Eigen::Vector3f albedo = texture.colour(point);
    const double intensity = 0.3 + 0.7 * std::max(0.0, normal.dot(light));
    for (const double s : {0.4, -0.4}) {
      const CameraPose pose = look_at(point + 2.5 * (normal + s * side).normalized(), point);
      const RgbaImage image = render_image(caster, camera, pose, options);
      const std::uint8_t* rgba = image.at(320, 240);
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(rgba[ch], std::lround(255 * intensity * albedo[ch]), 1)
            << "triangle " << t << " side " << s << " channel " << ch;
    }
    distinct += (albedo - previous).cwiseAbs().maxCoeff() > 0.05f ? 1 : 0;
    previous = albedo;
  }
  EXPECT_EQ(distinct, 4);  // the points do not all have one colour
}

TEST(ProceduralTexture, IsSeededAndHasStrongLocalContrast) {
  ProceduralTextureOptions options;
  const ProceduralTexture texture(options);
  EXPECT_EQ(texture.colour({0.3, -0.2, 0.7}), ProceduralTexture(options).colour({0.3, -0.2, 0.7}));
  options.seed = 2;
  const ProceduralTexture other(options);
  // Over random points of the unit cube: every channel spreads over [0, 1], and points 0.05 apart
  // (a fifth of a first-octave cell) differ visibly on average.
  Random random(5);
  double sum[3] = {0, 0, 0}, squares[3] = {0, 0, 0}, neighbour = 0, seeds = 0;
  constexpr int kPoints = 2000;
  for (int k = 0; k < kPoints; ++k) {
    const Eigen::Vector3d p(2 * random.uniform() - 1, 2 * random.uniform() - 1,
                            2 * random.uniform() - 1);
    const Eigen::Vector3f c = texture.colour(p);
    for (int ch = 0; ch < 3; ++ch) {
      sum[ch] += c[ch];
      squares[ch] += c[ch] * c[ch];
    }
    const Eigen::Vector3d step =
        0.05 *
        Eigen::Vector3d(random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5)
            .normalized();
    neighbour += (texture.colour(p + step) - c).cwiseAbs().sum() / 3;
    seeds += (other.colour(p) - c).cwiseAbs().sum() / 3;
  }
  for (int ch = 0; ch < 3; ++ch) {
    const double mean = sum[ch] / kPoints;
    const double sd = std::sqrt(squares[ch] / kPoints - mean * mean);
    EXPECT_NEAR(mean, 0.5, 0.1) << ch;
    EXPECT_GT(sd, 0.2) << ch;
  }
  EXPECT_GT(neighbour / kPoints, 0.05);
  EXPECT_GT(seeds / kPoints, 0.2);
}

}  // namespace
}  // namespace osvp
