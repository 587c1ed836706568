// Imperfect priors: the cut keeps one side and the fraction of the extent, the noise is bounded,
// along the normals and seeded, the smoothing removes noise and thins thin parts first, the coarse
// re-voxelization is a closed union of cubes that closes narrow holes.
#include <gtest/gtest.h>

#include "analysis/capture/ray_caster.hpp"

#include <cmath>
#include <map>

#include "instances/base/error.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/mesh/degradation.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/voxels/shell_closure.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace osvp {
namespace {

bool all_finite(const TriangleMesh& mesh) {
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) return false;
  return true;
}

// Edges used by exactly one triangle (the boundary of an open mesh).
std::vector<std::pair<std::int32_t, std::int32_t>> boundary_edges(const TriangleMesh& mesh) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> count;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++count[std::minmax(t[k], t[(k + 1) % 3])];
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  for (const auto& [edge, n] : count)
    if (n == 1) out.push_back(edge);
  return out;
}

TEST(CutAwayPart, KeepsTheSideBelowThePlaneAndTheAreaOfItsZone) {
  // Unit sphere, top 30% of the height cut away: the plane is z = 1 - 0.3 * 2 = 0.4. By
  // Archimedes the area of a spherical zone is proportional to its height, so 70% of the surface
  // remains (the icosphere's facets follow this within its tessellation error).
  const TriangleMesh sphere = make_icosphere(4);
  const TriangleMesh cut = cut_away_part(sphere, Eigen::Vector3d(0, 0, 2), 0.3);
  ASSERT_TRUE(all_finite(cut));
  double max_z = -2, min_z = 2;
  for (const auto& v : cut.vertices) {
    max_z = std::max(max_z, v.z());
    min_z = std::min(min_z, v.z());
  }
  EXPECT_NEAR(max_z, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(min_z, -1.0);
  EXPECT_NEAR(surface_area(cut) / surface_area(sphere), 0.7, 0.003);
  // A clean cut: the only open edges are the new ones on the plane (clipped triangles share the
  // new vertices, so no crack opens elsewhere), and they go once around the circle of radius
  // sqrt(1 - 0.4^2).
  const auto boundary = boundary_edges(cut);
  ASSERT_GT(boundary.size(), 50u);
  double length = 0;
  for (const auto& [a, b] : boundary) {
    EXPECT_NEAR(cut.vertices[a].z(), 0.4, 1e-12);
    EXPECT_NEAR(cut.vertices[b].z(), 0.4, 1e-12);
    length += (cut.vertices[a] - cut.vertices[b]).norm();
  }
  EXPECT_NEAR(length, 2 * M_PI * std::sqrt(1 - 0.16), 0.01);
}

TEST(CutAwayPart, HalfABoxAlongMinusXKeepsExactlyHalfItsSurface) {
  // The box is symmetric: cutting the half at x < 0 (direction -x, fraction 0.5, plane x = 0)
  // keeps the +x face and half of the four faces around x, i.e. half the surface, exactly.
  const TriangleMesh box = make_box(Eigen::Vector3d(1.6, 1.2, 0.8), 4);
  const TriangleMesh cut = cut_away_part(box, -Eigen::Vector3d::UnitX(), 0.5);
  for (const auto& v : cut.vertices) EXPECT_GE(v.x(), 0.0);
  EXPECT_NEAR(surface_area(cut), 0.5 * surface_area(box), 1e-12);
}

TEST(CutAwayPart, InterpolatesColoursAndRejectsCutsThatRemoveEverything) {
  TriangleMesh sphere = make_icosphere(3);
  for (const auto& v : sphere.vertices)
    sphere.vertex_colors.emplace_back(static_cast<float>((v.z() + 1) / 2), 0.f, 1.f);
  const TriangleMesh cut = cut_away_part(sphere, Eigen::Vector3d::UnitZ(), 0.25);  // z <= 0.5
  ASSERT_EQ(cut.vertex_colors.size(), cut.vertices.size());
  // Red was linear in z on every edge, so the new vertices carry the value at z.
  for (std::size_t i = 0; i < cut.vertices.size(); ++i)
    EXPECT_NEAR(cut.vertex_colors[i].x(), (cut.vertices[i].z() + 1) / 2, 1e-6);
  EXPECT_NEAR(surface_area(cut_away_part(sphere, Eigen::Vector3d::UnitZ(), 0.0)),
              surface_area(sphere), 1e-12);
  EXPECT_THROW(cut_away_part(sphere, Eigen::Vector3d::UnitZ(), 1.0), InputError);
  EXPECT_THROW(cut_away_part(sphere, Eigen::Vector3d::UnitZ(), -0.1), InputError);
  EXPECT_THROW(cut_away_part(sphere, Eigen::Vector3d::Zero(), 0.3), InputError);
  EXPECT_THROW(cut_away_part(TriangleMesh{}, Eigen::Vector3d::UnitZ(), 0.3), InputError);
}

TEST(SurfaceNoise, IsBoundedAlongTheNormalsAndReproducedBySeed) {
  // The mug in its own units (radius about 0.8): the amplitude is in object units, so vertices
  // move by at most amplitude * scale, along their normals, and the largest of thousands of
  // uniform draws comes close to the bound.
  const TriangleMesh mug = weld_and_clean(make_mug());
  const double scale = normalize_mesh(mug).scale;
  const double amplitude = 0.02;
  const TriangleMesh noisy = add_surface_noise(mug, amplitude, 7);
  ASSERT_EQ(noisy.vertices.size(), mug.vertices.size());
  ASSERT_EQ(noisy.triangles, mug.triangles);
  ASSERT_TRUE(all_finite(noisy));
  const double bound = amplitude * scale;
  double largest = 0;
  std::int32_t moved = 0;
  for (std::size_t i = 0; i < mug.vertices.size(); ++i) {
    const double d = (noisy.vertices[i] - mug.vertices[i]).norm();
    EXPECT_LE(d, bound * (1 + 1e-12));
    largest = std::max(largest, d);
    moved += d > 0 ? 1 : 0;
  }
  EXPECT_GT(largest, 0.99 * bound);
  EXPECT_GT(moved, static_cast<std::int32_t>(mug.vertices.size()) * 9 / 10);
  // Along the normal: on the sphere the area-weighted normal is radial, so every vertex stays on
  // its ray from the centre.
  const TriangleMesh sphere = make_icosphere(3);
  const TriangleMesh bumpy = add_surface_noise(sphere, 0.05, 3);
  for (std::size_t i = 0; i < sphere.vertices.size(); ++i)
    EXPECT_NEAR(bumpy.vertices[i].normalized().dot(sphere.vertices[i]), 1.0, 1e-6);
  // Seeded: the same seed gives the same bits, another seed other bits.
  EXPECT_EQ(add_surface_noise(mug, amplitude, 7).vertices, noisy.vertices);
  EXPECT_NE(add_surface_noise(mug, amplitude, 8).vertices, noisy.vertices);
  EXPECT_EQ(add_surface_noise(mug, 0.0, 7).vertices, mug.vertices);
  EXPECT_THROW(add_surface_noise(mug, -0.01, 7), InputError);
}

double relative_radius_spread(const TriangleMesh& mesh) {
  const TriangleMesh m = normalize_mesh(mesh).mesh;
  double sum = 0, sum2 = 0;
  for (const auto& v : m.vertices) {
    sum += v.norm();
    sum2 += v.squaredNorm();
  }
  const double n = static_cast<double>(m.vertices.size());
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
}

TEST(LaplacianSmoothing, TakesANoisySphereBackTowardsTheSphere) {
  const TriangleMesh noisy = add_surface_noise(make_icosphere(4), 0.05, 1);
  const double spread_noisy = relative_radius_spread(noisy);
  const TriangleMesh smooth5 = smooth_laplacian(noisy, 5);
  const TriangleMesh smooth20 = smooth_laplacian(noisy, 20);
  EXPECT_GT(spread_noisy, 0.02);
  EXPECT_LT(relative_radius_spread(smooth5), 0.25 * spread_noisy);
  EXPECT_LT(relative_radius_spread(smooth20), relative_radius_spread(smooth5));
  // Smoothing removes the bumps' extra area (and shrinks): the area falls with every step.
  EXPECT_LT(surface_area(smooth5), surface_area(noisy));
  EXPECT_LT(surface_area(smooth20), surface_area(smooth5));
  EXPECT_EQ(smooth_laplacian(noisy, 20).vertices, smooth20.vertices);  // deterministic
  EXPECT_EQ(smooth_laplacian(noisy, 0).vertices, weld_and_clean(noisy).vertices);
  EXPECT_THROW(smooth_laplacian(noisy, -1), InputError);
  EXPECT_THROW(smooth_laplacian(noisy, 3, 0.0), InputError);
}

// Tube radius over ring radius of a torus around the z axis, from its vertices.
double tube_to_ring_ratio(const TriangleMesh& mesh) {
  double ring = 0;
  for (const auto& v : mesh.vertices) ring += std::hypot(v.x(), v.y());
  ring /= static_cast<double>(mesh.vertices.size());
  double tube = 0;
  for (const auto& v : mesh.vertices) tube += std::hypot(std::hypot(v.x(), v.y()) - ring, v.z());
  tube /= static_cast<double>(mesh.vertices.size());
  return tube / ring;
}

TEST(LaplacianSmoothing, ThinsThinPartsFirst) {
  // The torus's tube (radius 0.35) is curved about three times as strongly as its ring (radius
  // 1), so Laplacian smoothing shrinks the tube much faster: thin parts thin out and vanish first,
  // as legs and handles do in coarse generated meshes.
  const TriangleMesh torus = make_torus(TorusShape{});
  const double before = tube_to_ring_ratio(torus);
  EXPECT_NEAR(before, 0.35, 0.01);
  EXPECT_LT(tube_to_ring_ratio(smooth_laplacian(torus, 30)), 0.9 * before);
  EXPECT_LT(tube_to_ring_ratio(smooth_laplacian(torus, 100)), 0.65 * before);
}

TEST(CoarsenByVoxels, IsTheClosedBoundaryOfTheCellsTheSurfaceEncloses) {
  // Without smoothing the mesh is the boundary of a union of cubes: its enclosed volume is the
  // number of solid cells times the cell volume (only if every face is there and oriented
  // outwards), and the solid contains the sphere and lies within a cell diagonal of it.
  const TriangleMesh sphere = make_icosphere(4);
  const int cells = 12;
  const double r = grid_resolution(cells);
  const TriangleMesh coarse = coarsen_by_voxels(sphere, cells, 0);
  const OutsideRegion outside(voxelize_surface(normalize_mesh(sphere).mesh, r));
  const std::int64_t solid = outside.grid().num_cells() - outside.reached_count();
  EXPECT_NEAR(signed_volume(coarse), static_cast<double>(solid) * r * r * r, 1e-9);
  EXPECT_GT(signed_volume(coarse), 4.0 / 3.0 * M_PI);
  for (const auto& v : coarse.vertices) EXPECT_LE(v.norm(), 1 + std::sqrt(3.0) * r + 1e-9);
  // Smoothing rounds it without changing what it is made of.
  const TriangleMesh rounded = coarsen_by_voxels(sphere, cells);
  EXPECT_EQ(rounded.triangles.size(), coarse.triangles.size());
  EXPECT_LT(surface_area(rounded), surface_area(coarse));
  EXPECT_EQ(coarsen_by_voxels(sphere, cells).vertices, rounded.vertices);  // deterministic
  EXPECT_THROW(coarsen_by_voxels(sphere, 1), InputError);
}

TEST(CoarsenByVoxels, ClosesAHoleNarrowerThanACell) {
  // A fat torus whose hole has radius 0.15 / 0.85 = 0.18 object units: a ray down its axis
  // passes through the true hole, but at 8 cells (0.25 per cell) the hole's cells touch the
  // surface, so the coarse prior has it closed, as a low-resolution reconstruction would; at 40
  // cells (0.05) it stays open.
  TorusShape shape;
  shape.major_radius = 0.5;
  shape.minor_radius = 0.35;
  const TriangleMesh torus = make_torus(shape);
  const auto hit_on_axis = [](const TriangleMesh& mesh) {
    return MeshRayCaster(mesh).intersect({0, 0, 3}, {0, 0, -1}).has_value();
  };
  EXPECT_FALSE(hit_on_axis(torus));
  EXPECT_TRUE(hit_on_axis(coarsen_by_voxels(torus, 8)));
  EXPECT_FALSE(hit_on_axis(coarsen_by_voxels(torus, 40)));
}

TEST(DegradeMesh, ParsesSpecsAndChainsThem) {
  const TriangleMesh sphere = make_icosphere(3);
  EXPECT_EQ(degrade_mesh(sphere, "cut:+z:0.3").vertices,
            cut_away_part(sphere, Eigen::Vector3d::UnitZ(), 0.3).vertices);
  EXPECT_EQ(degrade_mesh(sphere, "cut:-y:0.2").vertices,
            cut_away_part(sphere, -Eigen::Vector3d::UnitY(), 0.2).vertices);
  EXPECT_EQ(degrade_mesh(sphere, "noise:0.01:4").vertices,
            add_surface_noise(sphere, 0.01, 4).vertices);
  EXPECT_EQ(degrade_mesh(sphere, "smooth:3").vertices, smooth_laplacian(sphere, 3).vertices);
  EXPECT_EQ(degrade_mesh(sphere, "none").vertices, sphere.vertices);
  EXPECT_EQ(degrade_mesh(sphere, "coarse:16").vertices, coarsen_by_voxels(sphere, 16).vertices);
  EXPECT_EQ(
      degrade_mesh(sphere, "cut:z:0.2,noise:0.01:1").vertices,
      add_surface_noise(cut_away_part(sphere, Eigen::Vector3d::UnitZ(), 0.2), 0.01, 1).vertices);
  for (const char* bad :
       {"", "cut:w:0.3", "cut:z", "cut:z:abc", "noise:0.1", "noise:0.1:-1", "smooth:-1", "smooth:x",
        "blur:3", "cut:z:1", "none,", "coarse:1", "coarse:16:2"}) {
    EXPECT_THROW(degrade_mesh(sphere, bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace osvp
