// A triangle mesh as plain data: the input of the visibility stage and of simulated capture.
//
// Every mesh source (a file read with assimp, a shape built in code) produces this one type, so
// normalization, voxelization and the tests do not depend on where the mesh came from.
//
// Appearance (optional, used only by the renderer of analysis/capture): vertex colours, or a
// texture. A textured mesh stores its texture coordinates per triangle corner, not per vertex,
// so welding vertices by position (weld_and_clean) cannot merge the two sides of a texture seam:
// the surface point p = w0 a + w1 b + w2 c of triangle t has the colour of texture
// triangle_textures[t] at uv = w0 uv_0 + w1 uv_1 + w2 uv_2, with uv_k = corner_uvs[t][k].
// Invariant of a textured mesh (has_texture()): corner_uvs and triangle_textures have one entry
// per triangle and every triangle_textures entry indexes `textures`. Otherwise all three are
// empty.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace osvp {

// An 8-bit RGB image to texture a mesh with, row 0 at the top (as image files store it): texel
// (x, y) is rgb[3 (y width + x) + channel]. Texture coordinates follow assimp and OpenGL:
// (0, 0) is the bottom-left corner of the image, (1, 1) the top-right, repeating outside [0, 1].
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  std::string source;  // where it came from (file name, "embedded *0", ...), for reports
  bool operator==(const TextureImage&) const = default;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  // Counter-clockwise seen from outside for the shapes built in code; files keep their own order
  // (nothing downstream depends on the orientation).
  std::vector<std::array<std::int32_t, 3>> triangles;
  // Empty, or one RGB colour in [0, 1] per vertex.
  std::vector<Eigen::Vector3f> vertex_colors;
  // Texture (see above): empty, or one entry per triangle.
  std::vector<std::array<Eigen::Vector2f, 3>> corner_uvs;
  std::vector<std::int32_t> triangle_textures;
  std::vector<TextureImage> textures;
  // Why a file's textures were not kept (e.g. a format that is not decoded), empty if they were
  // or if it has none; reported with the appearance the renderer falls back to.
  std::string texture_note;

  [[nodiscard]] bool has_vertex_colors() const {
    return !vertex_colors.empty() && vertex_colors.size() == vertices.size();
  }
  [[nodiscard]] bool has_texture() const {
    return !textures.empty() && corner_uvs.size() == triangles.size() &&
           triangle_textures.size() == triangles.size();
  }
};

// Throws InputError if the appearance data break the invariants above (sizes, texture indices,
// texture sizes).
void check_appearance(const TriangleMesh& mesh);

// Merges vertices with bit-identical positions (keeping the first one's colour and the order of
// first appearance), drops triangles that then repeat a vertex or have exactly zero area (with
// their corner texture coordinates), and drops vertices no triangle uses. Importers duplicate
// vertices per face or per seam, and the normalization centre (mean of the vertices) must not
// depend on that.
TriangleMesh weld_and_clean(const TriangleMesh& mesh);

// Signed volume enclosed (sum of det[a b c] / 6 over triangles): positive for a
// closed mesh oriented outwards. Used to check the orientation of the built-in shapes.
double signed_volume(const TriangleMesh& mesh);

// Number of directed edges (a, b) that do not occur exactly once with their reverse (b, a) also
// occurring exactly once: 0 for a closed, consistently oriented mesh.
std::int64_t count_open_or_inconsistent_edges(const TriangleMesh& mesh);

}  // namespace osvp
