#include "analysis/capture/appearance.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "instances/base/error.hpp"
#include "instances/base/random.hpp"

namespace osvp {
namespace {

double fade(double t) {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

// floor(x) as an integer; inline, where std::floor is a library call on baseline x86-64 (no
// SSE 4.1) and was a large share of the texture's cost. Points that far out (|x| >= 2^62, only
// on meshes far from normalized) all fall in lattice cell 0 rather than overflow.
std::int64_t floor_int(double x) {
  if (!(std::abs(x) < 0x1p62)) return 0;
  const auto i = static_cast<std::int64_t>(x);
  return static_cast<double>(i) > x ? i - 1 : i;
}

// Wraps an integer lattice coordinate into the table (period 256; two's complement for < 0).
std::uint8_t wrap(std::int64_t i) {
  return static_cast<std::uint8_t>(i & 255);
}

}  // namespace

std::string_view appearance_name(Appearance appearance) {
  return name_of(kAppearanceNames, appearance);
}

std::string_view appearance_choice_name(AppearanceChoice choice) {
  return name_of(kAppearanceChoiceNames, choice);
}

std::optional<AppearanceChoice> parse_appearance_choice(std::string_view name) {
  return value_of(kAppearanceChoiceNames, name);
}

Appearance resolve_appearance(const TriangleMesh& mesh, AppearanceChoice choice) {
  switch (choice) {
    case AppearanceChoice::kAuto:
      if (mesh.has_vertex_colors()) return Appearance::kVertexColors;
      if (mesh.has_texture()) return Appearance::kTexture;
      return Appearance::kProcedural;
    case AppearanceChoice::kVertexColors:
      if (!mesh.has_vertex_colors()) throw InputError("the mesh has no vertex colours");
      return Appearance::kVertexColors;
    case AppearanceChoice::kTexture:
      if (!mesh.has_texture())
        throw InputError("the mesh has no texture" +
                         (mesh.texture_note.empty() ? "" : " (" + mesh.texture_note + ")"));
      return Appearance::kTexture;
    case AppearanceChoice::kProcedural:
      return Appearance::kProcedural;
    case AppearanceChoice::kUniform:
      return Appearance::kUniform;
  }
  throw InputError("unknown appearance");
}

ProceduralTexture::ProceduralTexture(const ProceduralTextureOptions& options) : options_(options) {
  if (!(std::isfinite(options.frequency) && options.frequency > 0))
    throw InputError("the procedural texture frequency must be positive");
  if (!(std::isfinite(options.contrast) && options.contrast > 0))
    throw InputError("the procedural texture contrast must be positive");
  if (options.octaves < 1 || options.octaves > 16)
    throw InputError("the procedural texture octaves must be in [1, 16]");
  Random random(options.seed);
  std::vector<std::uint8_t> order(256);
  std::iota(order.begin(), order.end(), std::uint8_t{0});
  random.shuffle(order);
  std::copy(order.begin(), order.end(), permutation_.begin());
  for (auto& v : values_) v = Eigen::Vector3d(random.uniform(), random.uniform(), random.uniform());
  for (int k = 0; k < options.octaves; ++k)
    offsets_.emplace_back(256 * random.uniform(), 256 * random.uniform(), 256 * random.uniform());
}

// The arithmetic below is that of the formula in the header, operation for operation in a fixed
// order (blend along x, then y, then z), in scalars: the lattice reads and blends of the four
// octaves are the renderer's largest cost after the ray casts themselves.
void ProceduralTexture::noise(double x, double y, double z, double out[3]) const {
  const std::int64_t ix = floor_int(x), iy = floor_int(y), iz = floor_int(z);
  const double wx = fade(x - static_cast<double>(ix));
  const double wy = fade(y - static_cast<double>(iy));
  const double wz = fade(z - static_cast<double>(iz));
  // Lattice values of the 8 corners, hashed axis by axis, then blended along x, y and z.
  const std::uint8_t hx0 = permutation_[wrap(ix)], hx1 = permutation_[wrap(ix + 1)];
  double along_x[4][3];  // index 2 dz + dy
  for (int dy = 0; dy < 2; ++dy) {
    const std::uint8_t h0 = permutation_[wrap(hx0 + iy + dy)];
    const std::uint8_t h1 = permutation_[wrap(hx1 + iy + dy)];
    for (int dz = 0; dz < 2; ++dz) {
      const Eigen::Vector3d& a = values_[permutation_[wrap(h0 + iz + dz)]];
      const Eigen::Vector3d& b = values_[permutation_[wrap(h1 + iz + dz)]];
      double* blended = along_x[2 * dz + dy];
      for (int c = 0; c < 3; ++c) blended[c] = a[c] + wx * (b[c] - a[c]);
    }
  }
  for (int c = 0; c < 3; ++c) {
    const double y0 = along_x[0][c] + wy * (along_x[1][c] - along_x[0][c]);
    const double y1 = along_x[2][c] + wy * (along_x[3][c] - along_x[2][c]);
    out[c] = y0 + wz * (y1 - y0);
  }
}

Eigen::Vector3f ProceduralTexture::colour(const Eigen::Vector3d& point) const {
  double sum[3] = {0, 0, 0};
  double amplitude = 1, total = 0, scale = options_.frequency;
  for (int k = 0; k < options_.octaves; ++k) {
    const Eigen::Vector3d& offset = offsets_[static_cast<std::size_t>(k)];
    double n[3];
    noise(scale * point.x() + offset.x(), scale * point.y() + offset.y(),
          scale * point.z() + offset.z(), n);
    for (int c = 0; c < 3; ++c) sum[c] += amplitude * n[c];
    total += amplitude;
    amplitude *= 0.5;
    scale *= 2;
  }
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const double value = 0.5 + options_.contrast * (sum[c] / total - 0.5);
    // Not finite only for points beyond the lattice's reach (floor_int): mid-grey.
    out[c] = std::isfinite(value) ? static_cast<float>(std::clamp(value, 0.0, 1.0)) : 0.5f;
  }
  return out;
}

Eigen::Vector3f sample_texture(const TextureImage& texture, const Eigen::Vector2f& uv) {
  const double x = static_cast<double>(uv.x()) * texture.width - 0.5;
  const double y = (1 - static_cast<double>(uv.y())) * texture.height - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  const auto wrap_to = [](double i, int n) {
    const auto m = static_cast<std::int64_t>(std::fmod(i, static_cast<double>(n)));
    return static_cast<std::size_t>(m < 0 ? m + n : m);
  };
  const std::size_t xa = wrap_to(x0, texture.width), xb = wrap_to(x0 + 1, texture.width);
  const std::size_t ya = wrap_to(y0, texture.height), yb = wrap_to(y0 + 1, texture.height);
  const auto w = static_cast<std::size_t>(texture.width);
  const auto texel = [&](std::size_t tx, std::size_t ty, int c) {
    return static_cast<double>(texture.rgb[3 * (ty * w + tx) + static_cast<std::size_t>(c)]);
  };
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const double top = (1 - fx) * texel(xa, ya, c) + fx * texel(xb, ya, c);
    const double bottom = (1 - fx) * texel(xa, yb, c) + fx * texel(xb, yb, c);
    out[c] = static_cast<float>(((1 - fy) * top + fy * bottom) / 255.0);
  }
  return out;
}

SurfaceAlbedo::SurfaceAlbedo(const TriangleMesh& mesh, Appearance appearance,
                             const ProceduralTextureOptions& procedural,
                             const Eigen::Vector3f& uniform)
    : mesh_(mesh), appearance_(appearance), uniform_(uniform) {
  if (appearance == Appearance::kVertexColors && !mesh.has_vertex_colors())
    throw InputError("the mesh has no vertex colours");
  if (appearance == Appearance::kTexture && !mesh.has_texture())
    throw InputError("the mesh has no texture");
  if (appearance == Appearance::kProcedural) procedural_.emplace(procedural);
}

Eigen::Vector3f SurfaceAlbedo::at(std::int32_t triangle, double u, double v) const {
  const auto& t = mesh_.triangles[static_cast<std::size_t>(triangle)];
  const double w0 = 1 - u - v;
  switch (appearance_) {
    case Appearance::kVertexColors: {
      const auto& c = mesh_.vertex_colors;
      return static_cast<float>(w0) * c[static_cast<std::size_t>(t[0])] +
             static_cast<float>(u) * c[static_cast<std::size_t>(t[1])] +
             static_cast<float>(v) * c[static_cast<std::size_t>(t[2])];
    }
    case Appearance::kTexture: {
      const auto i = static_cast<std::size_t>(triangle);
      const auto& uvs = mesh_.corner_uvs[i];
      const Eigen::Vector2f uv = static_cast<float>(w0) * uvs[0] + static_cast<float>(u) * uvs[1] +
                                 static_cast<float>(v) * uvs[2];
      return sample_texture(mesh_.textures[static_cast<std::size_t>(mesh_.triangle_textures[i])],
                            uv);
    }
    case Appearance::kProcedural: {
      const auto& p = mesh_.vertices;
      return procedural_->colour(w0 * p[static_cast<std::size_t>(t[0])] +
                                 u * p[static_cast<std::size_t>(t[1])] +
                                 v * p[static_cast<std::size_t>(t[2])]);
    }
    case Appearance::kUniform:
      return uniform_;
  }
  return uniform_;
}

}  // namespace osvp
