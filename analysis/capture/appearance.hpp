// The albedo (surface colour before lighting) of a mesh's surface points in simulated capture.
//
// Which appearance a mesh gets (resolve_appearance; kAuto picks the first the mesh supports):
//   kVertexColors  the vertex colours interpolated barycentrically (the mesh has vertex colours)
//   kTexture       its texture sampled at the interpolated corner uvs (triangle_mesh.hpp), with
//                  bilinear filtering and repeat wrapping: uv -> texel coordinates
//                  x = u W - 1/2, y = (1 - v) H - 1/2 (texel centres at integers, row 0 at the
//                  top); no mip-mapping, so a point's colour does not depend on the view
//   kProcedural    a seeded solid texture in object coordinates (the coordinates of the mesh the
//                  renderer is given), so every surface point has its own colour, the same in
//                  every view, and a radiance field has texture to triangulate everywhere:
//                    n(p) = sum_k 2^-k N_k(2^k f p + o_k) / sum_k 2^-k,   k = 0 .. octaves-1,
//                    albedo_c(p) = clamp(1/2 + contrast (n_c(p) - 1/2), 0, 1) per channel c,
//                  where N_k is value noise: per channel, uniform [0, 1) values on the integer
//                  lattice (a seeded table of 256 values addressed through a seeded permutation,
//                  period 256 lattice cells) blended with the quintic fade 6t^5 - 15t^4 + 10t^3
//                  along each axis, and o_k a seeded offset per octave. Integer hashing and
//                  double arithmetic only: the same seed gives the same colours on every platform.
//   kUniform       one colour (the neutral grey of RenderOptions)
// Asking for kVertexColors or kTexture explicitly on a mesh without them is an error; kAuto falls
// back from texture to procedural and says why (TriangleMesh::texture_note).
// Costs: vertex colours and uniform O(1) per point; texture 4 texel reads; procedural
// 8 x octaves lattice reads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "instances/base/enum_names.hpp"
#include "instances/mesh/triangle_mesh.hpp"

namespace osvp {

enum class Appearance { kVertexColors, kTexture, kProcedural, kUniform };
enum class AppearanceChoice { kAuto, kVertexColors, kTexture, kProcedural, kUniform };

inline constexpr EnumNames<Appearance, 4> kAppearanceNames{{
    {Appearance::kVertexColors, "vertex-colors"},
    {Appearance::kTexture, "texture"},
    {Appearance::kProcedural, "procedural"},
    {Appearance::kUniform, "uniform"},
}};
inline constexpr EnumNames<AppearanceChoice, 5> kAppearanceChoiceNames{{
    {AppearanceChoice::kAuto, "auto"},
    {AppearanceChoice::kVertexColors, "vertex-colors"},
    {AppearanceChoice::kTexture, "texture"},
    {AppearanceChoice::kProcedural, "procedural"},
    {AppearanceChoice::kUniform, "uniform"},
}};

// "vertex-colors", "texture", "procedural", "uniform" (and "auto" for the choice).
std::string_view appearance_name(Appearance appearance);
std::string_view appearance_choice_name(AppearanceChoice choice);
std::optional<AppearanceChoice> parse_appearance_choice(std::string_view name);

// Throws InputError if `choice` names an appearance the mesh does not have.
Appearance resolve_appearance(const TriangleMesh& mesh, AppearanceChoice choice);

struct ProceduralTextureOptions {
  std::uint64_t seed = 1;
  double frequency = 4;  // lattice cells per object unit of the first octave
  int octaves = 4;
  double contrast = 2.5;  // gain around mid-grey (the octave sum concentrates near 1/2)
};

class ProceduralTexture {
 public:
  // Throws InputError if frequency or contrast is not positive and finite or octaves not in
  // [1, 16].
  explicit ProceduralTexture(const ProceduralTextureOptions& options);
  [[nodiscard]] Eigen::Vector3f colour(const Eigen::Vector3d& point) const;

 private:
  void noise(double x, double y, double z, double out[3]) const;  // one octave, [0, 1)
  ProceduralTextureOptions options_;
  std::array<std::uint8_t, 256> permutation_{};
  std::array<Eigen::Vector3d, 256> values_;
  std::vector<Eigen::Vector3d> offsets_;  // per octave
};

// Bilinear, repeating sample of an RGB texture at uv, in [0, 1] per channel.
Eigen::Vector3f sample_texture(const TextureImage& texture, const Eigen::Vector2f& uv);

// The albedo of points on one mesh under one appearance.
class SurfaceAlbedo {
 public:
  // `mesh` must outlive this object.
  SurfaceAlbedo(const TriangleMesh& mesh, Appearance appearance,
                const ProceduralTextureOptions& procedural, const Eigen::Vector3f& uniform);
  // The point (1 - u - v) a + u b + v c of triangle `triangle` = (a, b, c).
  [[nodiscard]] Eigen::Vector3f at(std::int32_t triangle, double u, double v) const;

 private:
  const TriangleMesh& mesh_;
  Appearance appearance_;
  std::optional<ProceduralTexture> procedural_;
  Eigen::Vector3f uniform_;
};

}  // namespace osvp
