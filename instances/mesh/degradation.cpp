#include "instances/mesh/degradation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "instances/base/text_reader.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/voxels/shell_closure.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace osvp {
namespace {

// Welds, then insists on what every degradation promises: finite and non-empty.
TriangleMesh finish(const TriangleMesh& mesh, const std::string& what) {
  TriangleMesh out = weld_and_clean(mesh);
  if (out.triangles.empty()) throw InputError(what + " leaves no triangle of the mesh");
  for (const auto& v : out.vertices)
    if (!v.allFinite()) throw InputError(what + " produced a non-finite vertex");
  return out;
}

void require_triangles(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.triangles.empty()) throw InputError(what + ": the mesh has no triangle");
}

// Clips the triangles of a mesh to the half-space s(v) <= 0 (s = signed distance to the plane).
class HalfSpaceClipper {
 public:
  HalfSpaceClipper(const TriangleMesh& mesh, std::vector<double> signed_distance)
      : mesh_(mesh), s_(std::move(signed_distance)) {
    out_.vertices = mesh.vertices;
    out_.vertex_colors = colored() ? mesh.vertex_colors : std::vector<Eigen::Vector3f>{};
  }

  TriangleMesh clip() {
    for (const auto& t : mesh_.triangles) clip_triangle(t);
    return std::move(out_);
  }

 private:
  [[nodiscard]] bool colored() const {
    return !mesh_.vertices.empty() && mesh_.vertex_colors.size() == mesh_.vertices.size();
  }
  [[nodiscard]] bool kept(std::int32_t v) const { return s_[static_cast<std::size_t>(v)] <= 0; }

  // Sutherland-Hodgman against one plane keeps the vertex order, hence the orientation.
  void clip_triangle(const std::array<std::int32_t, 3>& t) {
    std::vector<std::int32_t> polygon;
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = t[static_cast<std::size_t>(k)];
      const std::int32_t b = t[static_cast<std::size_t>((k + 1) % 3)];
      if (kept(a)) polygon.push_back(a);
      if (kept(a) != kept(b)) polygon.push_back(crossing(a, b));
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
      out_.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  }

  // The point where edge (a, b) meets the plane, made once per edge so neighbours share it.
  std::int32_t crossing(std::int32_t a, std::int32_t b) {
    const auto key = std::minmax(a, b);
    const auto [it, inserted] = crossings_.try_emplace({key.first, key.second}, 0);
    if (!inserted) return it->second;
    const auto i = static_cast<std::size_t>(key.first), j = static_cast<std::size_t>(key.second);
    const double w = s_[i] / (s_[i] - s_[j]);  // s_i and s_j have opposite signs
    it->second = static_cast<std::int32_t>(out_.vertices.size());
    out_.vertices.push_back(mesh_.vertices[i] + w * (mesh_.vertices[j] - mesh_.vertices[i]));
    if (colored())
      out_.vertex_colors.push_back(mesh_.vertex_colors[i] +
                                   static_cast<float>(w) *
                                       (mesh_.vertex_colors[j] - mesh_.vertex_colors[i]));
    return it->second;
  }

  const TriangleMesh& mesh_;
  std::vector<double> s_;
  TriangleMesh out_;
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> crossings_;
};

// Area-weighted vertex normals (unit, or zero where the triangle normals cancel).
std::vector<Eigen::Vector3d> vertex_normals(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
    for (auto v : t) normals[static_cast<std::size_t>(v)] += n;
  }
  for (auto& n : normals)
    if (n.squaredNorm() > 0) n.normalize();
  return normals;
}

// Neighbours of each vertex along the edges of the triangles, sorted and unique.
std::vector<std::vector<std::int32_t>> vertex_neighbours(const TriangleMesh& mesh) {
  std::vector<std::vector<std::int32_t>> adjacent(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      adjacent[static_cast<std::size_t>(a)].push_back(b);
      adjacent[static_cast<std::size_t>(b)].push_back(a);
    }
  for (auto& list : adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return adjacent;
}

// The boundary of the union of the cells the flood fill from outside does not reach: a face for
// every side of such a cell that borders a reached cell. Vertices are cell corners, shared.
class CubeBoundary {
 public:
  CubeBoundary(const OutsideRegion& outside, double resolution)
      : outside_(outside), grid_(outside.grid()), resolution_(resolution) {}

  TriangleMesh build() {
    for (std::int64_t cell = 0; cell < grid_.num_cells(); ++cell) {
      if (outside_.reached_index(cell)) continue;
      const auto key = grid_.key_of(cell);
      for (int a = 0; a < 3; ++a)
        for (int step : {-1, 1}) {
          auto next = key;
          next[static_cast<std::size_t>(a)] += step;
          const std::int64_t neighbour = grid_.index_of(next[0], next[1], next[2]);
          if (neighbour < 0 || outside_.reached_index(neighbour)) add_face(key, a, step);
        }
    }
    return std::move(mesh_);
  }

 private:
  // The face of cell `key` on side `step` of axis a; counter-clockwise seen from outside, since
  // e_b x e_c = e_a for the cyclic axes b, c.
  void add_face(const std::array<std::int32_t, 3>& key, int a, int step) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    std::array<std::int32_t, 4> corner{};
    const int offsets[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k = 0; k < 4; ++k) {
      std::array<std::int32_t, 3> p = key;
      p[static_cast<std::size_t>(a)] += step > 0 ? 1 : 0;
      p[static_cast<std::size_t>(b)] += offsets[k][0];
      p[static_cast<std::size_t>(c)] += offsets[k][1];
      corner[static_cast<std::size_t>(k)] = vertex(p);
    }
    if (step < 0) std::swap(corner[1], corner[3]);
    mesh_.triangles.push_back({corner[0], corner[1], corner[2]});
    mesh_.triangles.push_back({corner[0], corner[2], corner[3]});
  }

  std::int32_t vertex(const std::array<std::int32_t, 3>& lattice) {
    const auto [it, inserted] =
        index_.try_emplace(lattice, static_cast<std::int32_t>(mesh_.vertices.size()));
    if (inserted) {
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a)
        p[a] = static_cast<double>(lattice[static_cast<std::size_t>(a)] - kOctomapKeyOffset) *
               resolution_;
      mesh_.vertices.push_back(p);
    }
    return it->second;
  }

  const OutsideRegion& outside_;
  const OccupancyGrid& grid_;
  double resolution_;
  TriangleMesh mesh_;
  std::map<std::array<std::int32_t, 3>, std::int32_t> index_;
};

Eigen::Vector3d axis_direction(const std::string& axis, const std::string& spec) {
  std::string name = axis;
  double sign = 1;
  if (!name.empty() && (name[0] == '+' || name[0] == '-')) {
    sign = name[0] == '-' ? -1 : 1;
    name = name.substr(1);
  }
  if (name == "x") return sign * Eigen::Vector3d::UnitX();
  if (name == "y") return sign * Eigen::Vector3d::UnitY();
  if (name == "z") return sign * Eigen::Vector3d::UnitZ();
  throw InputError("degradation '" + spec + "': axis '" + axis +
                   "' is not one of +x -x +y -y +z -z");
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

double number_of(const std::string& text, const std::string& spec) {
  double value = 0;
  if (!parse_finite_double(text, value))
    throw InputError("degradation '" + spec + "': '" + text + "' is not a finite number");
  return value;
}

std::int64_t integer_of(const std::string& text, const std::string& spec) {
  std::int64_t value = 0;
  if (!parse_int64(text, value))
    throw InputError("degradation '" + spec + "': '" + text + "' is not an integer");
  return value;
}

TriangleMesh apply_one(const TriangleMesh& mesh, const std::string& spec) {
  const std::vector<std::string> p = split(spec, ':');
  const auto expect_fields = [&](std::size_t n, const char* form) {
    if (p.size() != n)
      throw InputError(
          "degradation '" + spec + "': expected " + form +
          " (none, cut:AXIS:FRACTION, noise:AMPLITUDE:SEED, smooth:ITERATIONS, coarse:CELLS)");
  };
  if (p.empty()) expect_fields(1, "a kind");
  if (p[0] == "none") {
    expect_fields(1, "none");
    return mesh;
  }
  if (p[0] == "cut") {
    expect_fields(3, "cut:AXIS:FRACTION");
    return cut_away_part(mesh, axis_direction(p[1], spec), number_of(p[2], spec));
  }
  if (p[0] == "noise") {
    expect_fields(3, "noise:AMPLITUDE:SEED");
    const std::int64_t seed = integer_of(p[2], spec);
    if (seed < 0) throw InputError("degradation '" + spec + "': the seed must be >= 0");
    return add_surface_noise(mesh, number_of(p[1], spec), static_cast<std::uint64_t>(seed));
  }
  if (p[0] == "coarse") {
    expect_fields(2, "coarse:CELLS");
    const std::int64_t n = integer_of(p[1], spec);
    if (n < 2 || n > kMaxCellsPerAxis)
      throw InputError("degradation '" + spec + "': cells must be in [2, " +
                       std::to_string(kMaxCellsPerAxis) + "]");
    return coarsen_by_voxels(mesh, static_cast<int>(n));
  }
  if (p[0] == "smooth") {
    expect_fields(2, "smooth:ITERATIONS");
    const std::int64_t n = integer_of(p[1], spec);
    if (n < 0 || n > 1000000)
      throw InputError("degradation '" + spec + "': iterations must be in [0, 1000000]");
    return smooth_laplacian(mesh, static_cast<int>(n));
  }
  throw InputError(
      "degradation '" + spec + "': unknown kind '" + p[0] +
      "' (none, cut:AXIS:FRACTION, noise:AMPLITUDE:SEED, smooth:ITERATIONS, coarse:CELLS)");
}

}  // namespace

TriangleMesh cut_away_part(const TriangleMesh& mesh, const Eigen::Vector3d& direction,
                           double extent_fraction) {
  const std::string what = "cut_away_part";
  require_triangles(mesh, what);
  if (!direction.allFinite() || !(direction.norm() > 0))
    throw InputError(what + ": the direction must be finite and non-zero");
  if (!(extent_fraction >= 0 && extent_fraction < 1))
    throw InputError(what + ": the fraction of the extent to cut away must be in [0, 1), got " +
                     std::to_string(extent_fraction));
  const Eigen::Vector3d d = direction.normalized();
  double low = d.dot(mesh.vertices.front()), high = low;
  for (const auto& v : mesh.vertices) {
    low = std::min(low, d.dot(v));
    high = std::max(high, d.dot(v));
  }
  const double plane = high - extent_fraction * (high - low);
  std::vector<double> s;
  s.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) s.push_back(d.dot(v) - plane);
  return finish(HalfSpaceClipper(mesh, std::move(s)).clip(), what);
}

TriangleMesh add_surface_noise(const TriangleMesh& mesh, double amplitude_object_units,
                               std::uint64_t seed) {
  const std::string what = "add_surface_noise";
  require_triangles(mesh, what);
  if (!(amplitude_object_units >= 0) || !std::isfinite(amplitude_object_units))
    throw InputError(what + ": the amplitude must be finite and >= 0");
  TriangleMesh out = weld_and_clean(mesh);
  require_triangles(out, what);
  const double step = amplitude_object_units * normalize_mesh(out).scale;
  const std::vector<Eigen::Vector3d> normals = vertex_normals(out);
  Random random(seed);
  for (std::size_t i = 0; i < out.vertices.size(); ++i)
    out.vertices[i] += (step * (2 * random.uniform() - 1)) * normals[i];
  return finish(out, what);
}

TriangleMesh smooth_laplacian(const TriangleMesh& mesh, int iterations, double lambda) {
  const std::string what = "smooth_laplacian";
  require_triangles(mesh, what);
  if (iterations < 0) throw InputError(what + ": the number of iterations must be >= 0");
  if (!(lambda > 0 && lambda <= 1)) throw InputError(what + ": lambda must be in (0, 1]");
  TriangleMesh out = weld_and_clean(mesh);
  require_triangles(out, what);
  const auto neighbours = vertex_neighbours(out);
  std::vector<Eigen::Vector3d> next(out.vertices.size());
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t i = 0; i < out.vertices.size(); ++i) {
      const auto& list = neighbours[i];
      if (list.empty()) {
        next[i] = out.vertices[i];
        continue;
      }
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (auto j : list) mean += out.vertices[static_cast<std::size_t>(j)];
      mean /= static_cast<double>(list.size());
      next[i] = out.vertices[i] + lambda * (mean - out.vertices[i]);
    }
    out.vertices.swap(next);
  }
  return finish(out, what);
}

TriangleMesh coarsen_by_voxels(const TriangleMesh& mesh, int cells, int smoothing_iterations) {
  const std::string what = "coarsen_by_voxels";
  require_triangles(mesh, what);
  if (cells < 2 || cells > kMaxCellsPerAxis)
    throw InputError(what + ": cells must be in [2, " + std::to_string(kMaxCellsPerAxis) + "]");
  if (smoothing_iterations < 0) throw InputError(what + ": smoothing iterations must be >= 0");
  const NormalizedMesh normalized = normalize_mesh(weld_and_clean(mesh));
  const double resolution = grid_resolution(cells);
  const OutsideRegion outside(voxelize_surface(normalized.mesh, resolution));
  TriangleMesh coarse = CubeBoundary(outside, resolution).build();
  require_triangles(coarse, what);
  coarse = smooth_laplacian(coarse, smoothing_iterations);
  for (auto& v : coarse.vertices) v = normalized.centre + normalized.scale * v;
  return finish(coarse, what);
}

TriangleMesh degrade_mesh(const TriangleMesh& mesh, const std::string& spec) {
  if (spec.empty()) throw InputError("degradation spec is empty (use none)");
  TriangleMesh out = mesh;
  for (const std::string& step : split(spec, ',')) out = apply_one(out, step);
  return out;
}

double surface_area(const TriangleMesh& mesh) {
  double twice = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    twice += (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                 .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                 .norm();
  }
  return 0.5 * twice;
}

}  // namespace osvp
