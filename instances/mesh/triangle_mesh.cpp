#include "instances/mesh/triangle_mesh.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>

#include "instances/base/error.hpp"

namespace osvp {
namespace {

using PositionKey = std::tuple<double, double, double>;

bool has_zero_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (b - a).cross(c - a).squaredNorm() == 0.0;
}

}  // namespace

TriangleMesh weld_and_clean(const TriangleMesh& mesh) {
  const bool colored = mesh.has_vertex_colors();
  const bool textured = mesh.has_texture();
  std::map<PositionKey, std::int32_t> first_index;
  std::vector<std::int32_t> merged(mesh.vertices.size());
  std::vector<std::int32_t> representative;  // merged index -> original index
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    const auto [it, inserted] = first_index.try_emplace(
        PositionKey{v.x(), v.y(), v.z()}, static_cast<std::int32_t>(representative.size()));
    if (inserted) representative.push_back(static_cast<std::int32_t>(i));
    merged[i] = it->second;
  }
  // Keep triangles with three distinct vertices and positive area; renumber used vertices in
  // order of first appearance among the merged ones.
  std::vector<std::array<std::int32_t, 3>> kept;
  std::vector<std::size_t> kept_from;  // original triangle of each kept one
  std::vector<char> used(representative.size(), 0);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const std::array<std::int32_t, 3> m{merged[t[0]], merged[t[1]], merged[t[2]]};
    if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;
    if (has_zero_area(mesh.vertices[representative[m[0]]], mesh.vertices[representative[m[1]]],
                      mesh.vertices[representative[m[2]]]))
      continue;
    kept.push_back(m);
    kept_from.push_back(i);
    for (auto k : m) used[k] = 1;
  }
  std::vector<std::int32_t> new_index(representative.size(), -1);
  TriangleMesh out;
  for (std::size_t k = 0; k < representative.size(); ++k) {
    if (!used[k]) continue;
    new_index[k] = static_cast<std::int32_t>(out.vertices.size());
    out.vertices.push_back(mesh.vertices[representative[k]]);
    if (colored) out.vertex_colors.push_back(mesh.vertex_colors[representative[k]]);
  }
  out.triangles.reserve(kept.size());
  for (const auto& t : kept)
    out.triangles.push_back({new_index[t[0]], new_index[t[1]], new_index[t[2]]});
  if (textured) {
    out.textures = mesh.textures;
    for (const std::size_t i : kept_from) {
      out.corner_uvs.push_back(mesh.corner_uvs[i]);
      out.triangle_textures.push_back(mesh.triangle_textures[i]);
    }
  }
  out.texture_note = mesh.texture_note;
  return out;
}

void check_appearance(const TriangleMesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  if (!mesh.vertex_colors.empty() && mesh.vertex_colors.size() != mesh.vertices.size())
    throw InputError("the mesh has " + std::to_string(mesh.vertex_colors.size()) +
                     " vertex colours for " + std::to_string(mesh.vertices.size()) + " vertices");
  const bool any =
      !mesh.corner_uvs.empty() || !mesh.triangle_textures.empty() || !mesh.textures.empty();
  if (!any) return;
  if (mesh.corner_uvs.size() != n || mesh.triangle_textures.size() != n || mesh.textures.empty())
    throw InputError("the mesh's texture data do not match its " + std::to_string(n) +
                     " triangles (" + std::to_string(mesh.corner_uvs.size()) +
                     " corner uv triples, " + std::to_string(mesh.triangle_textures.size()) +
                     " texture indices, " + std::to_string(mesh.textures.size()) + " textures)");
  for (const TextureImage& t : mesh.textures)
    if (t.width < 1 || t.height < 1 ||
        t.rgb.size() != 3 * static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height))
      throw InputError("texture " + t.source + ": its pixels do not match its size");
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = mesh.triangle_textures[i];
    if (k < 0 || static_cast<std::size_t>(k) >= mesh.textures.size())
      throw InputError("triangle " + std::to_string(i) + " refers to texture " + std::to_string(k) +
                       " of " + std::to_string(mesh.textures.size()));
    for (const auto& uv : mesh.corner_uvs[i])
      if (!uv.allFinite())
        throw InputError("triangle " + std::to_string(i) + " has a non-finite texture coordinate");
  }
}

double signed_volume(const TriangleMesh& mesh) {
  double six_volume = 0;
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

std::int64_t count_open_or_inconsistent_edges(const TriangleMesh& mesh) {
  // Directed edge counts: a closed, consistently oriented mesh has each directed edge once and
  // its reverse once.
  std::map<std::pair<std::int32_t, std::int32_t>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  std::int64_t bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int reverse_count = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || reverse_count != 1) ++bad;
  }
  return bad;
}

}  // namespace osvp
