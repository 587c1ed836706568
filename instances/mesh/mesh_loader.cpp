#include "instances/mesh/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "instances/base/error.hpp"
#include "instances/base/sha256.hpp"
#include "instances/base/text_reader.hpp"
#include "instances/mesh/mesh_file_guard.hpp"
#include "instances/mesh/texture_image.hpp"

namespace osvp {
namespace {

// assimp's messages can span lines; the user gets one line.
std::string one_line(std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message.empty() ? "unknown error" : message;
}

bool all_meshes_have_colors(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    if (!scene.mMeshes[m]->HasVertexColors(0)) return false;
  return scene.mNumMeshes > 0;
}

// The diffuse texture of a material (glTF 2: the base colour), if it names one.
std::optional<std::string> diffuse_texture_of(const aiMaterial& material) {
  for (const aiTextureType type : {aiTextureType_DIFFUSE, aiTextureType_BASE_COLOR}) {
    aiString name;
    if (material.GetTextureCount(type) > 0 && material.GetTexture(type, 0, &name) == AI_SUCCESS &&
        name.length > 0)
      return std::string(name.C_Str());
  }
  return std::nullopt;
}

// The textures of a scene's materials, decoded once each; the first problem is kept as the
// reason the mesh is not textured.
class SceneTextures {
 public:
  SceneTextures(const aiScene& scene, const std::string& mesh_path)
      : scene_(scene), directory_(std::filesystem::path(mesh_path).parent_path()) {}

  // Index into textures() of mesh `m`'s texture, or nullopt with note() saying why not.
  std::optional<std::int32_t> texture_of(const aiMesh& mesh) {
    if (!mesh.HasTextureCoords(0)) return fail("a part has no texture coordinates");
    if (mesh.mMaterialIndex >= scene_.mNumMaterials) return fail("a part has no material");
    const auto name = diffuse_texture_of(*scene_.mMaterials[mesh.mMaterialIndex]);
    if (!name) return fail("a part's material has no diffuse texture");
    if (const auto it = index_.find(*name); it != index_.end()) return it->second;
    std::optional<TextureImage> image = decode(*name);
    if (!image) return std::nullopt;
    const auto index = static_cast<std::int32_t>(textures_.size());
    textures_.push_back(std::move(*image));
    index_.emplace(*name, index);
    return index;
  }
  [[nodiscard]] std::vector<TextureImage> take_textures() { return std::move(textures_); }
  [[nodiscard]] const std::string& note() const { return note_; }

 private:
  std::nullopt_t fail(const std::string& why) {
    if (note_.empty()) note_ = why;
    return std::nullopt;
  }

  std::optional<TextureImage> decode(const std::string& name) {
    std::vector<std::uint8_t> bytes;
    std::string source = name;
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(name.c_str())) {
      source = "embedded texture " + name;
      if (embedded->mHeight > 0) return raw_texels(*embedded, source);
      const auto* data = reinterpret_cast<const std::uint8_t*>(embedded->pcData);
      bytes.assign(data, data + embedded->mWidth);
    } else {
      std::string relative = name;
      for (char& c : relative)
        if (c == '\\') c = '/';  // Windows separators in OBJ materials
      const std::filesystem::path file = directory_ / relative;
      source = file.string();
      try {
        const std::string text = read_file_bytes(file.string());
        bytes.assign(text.begin(), text.end());
      } catch (const InputError&) {
        return fail("texture " + name + " cannot be read");
      }
    }
    try {
      return decode_texture(bytes.data(), bytes.size(), source);
    } catch (const InputError& e) {
      return fail(std::string("texture ") + name + ": " + e.what());
    }
  }

  // An uncompressed embedded texture: BGRA texels, row 0 at the top.
  static TextureImage raw_texels(const aiTexture& in, const std::string& source) {
    TextureImage out;
    out.width = static_cast<int>(in.mWidth);
    out.height = static_cast<int>(in.mHeight);
    out.source = source;
    const std::size_t n = static_cast<std::size_t>(in.mWidth) * in.mHeight;
    out.rgb.reserve(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      out.rgb.push_back(in.pcData[i].r);
      out.rgb.push_back(in.pcData[i].g);
      out.rgb.push_back(in.pcData[i].b);
    }
    return out;
  }

  const aiScene& scene_;
  std::filesystem::path directory_;
  std::vector<TextureImage> textures_;
  std::map<std::string, std::int32_t> index_;
  std::string note_;
};

// Per-corner texture coordinates of mesh `in`'s triangles (the faces append_mesh keeps).
void append_corner_uvs(const aiMesh& in, std::int32_t texture, TriangleMesh& out) {
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3) continue;
    std::array<Eigen::Vector2f, 3> uvs;
    for (unsigned k = 0; k < 3; ++k) {
      const aiVector3D& uv = in.mTextureCoords[0][face.mIndices[k]];
      uvs[k] = Eigen::Vector2f(uv.x, uv.y);
    }
    out.corner_uvs.push_back(uvs);
    out.triangle_textures.push_back(texture);
  }
}

void append_mesh(const aiMesh& in, bool keep_colors, TriangleMesh& out, const std::string& path) {
  const auto base = static_cast<std::int32_t>(out.vertices.size());
  for (unsigned v = 0; v < in.mNumVertices; ++v) {
    const aiVector3D& p = in.mVertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(
          path, 0,
          "vertex " + std::to_string(out.vertices.size()) + " has a NaN or infinite coordinate");
    out.vertices.emplace_back(p.x, p.y, p.z);
    if (keep_colors) {
      const aiColor4D& c = in.mColors[0][v];
      out.vertex_colors.emplace_back(std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f),
                                     std::clamp(c.b, 0.0f, 1.0f));
    }
  }
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines have no surface
    // Some importers (PLY, OFF) pass a face's indices through unchecked.
    for (unsigned k = 0; k < 3; ++k)
      if (face.mIndices[k] >= in.mNumVertices)
        throw InputError(path, 0,
                         "face " + std::to_string(out.triangles.size()) + " refers to vertex " +
                             std::to_string(face.mIndices[k]) + " of a mesh with " +
                             std::to_string(in.mNumVertices) + " vertices");
    out.triangles.push_back({base + static_cast<std::int32_t>(face.mIndices[0]),
                             base + static_cast<std::int32_t>(face.mIndices[1]),
                             base + static_cast<std::int32_t>(face.mIndices[2])});
  }
}

// assimp's format hint for bytes read from a stream: the name's extension, else the format the
// bytes start with ("" lets assimp try every importer).
std::string format_hint(const std::string& path, const std::string& content) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext.size() > 1) return ext.substr(1);
  const std::string_view head(content.data(), std::min<std::size_t>(content.size(), 80));
  if (head.substr(0, 3) == "ply") return "ply";
  if (head.substr(0, 4) == "glTF") return "glb";
  if (head.find("OFF") != std::string_view::npos) return "off";
  if (head.substr(0, 6) == "solid ") return "stl";
  return "";
}

// Textures through the corner uvs if every part has a decodable diffuse texture; otherwise none,
// with the reason in texture_note if any part has a texture.
void add_textures(const aiScene& scene, const std::string& path, TriangleMesh& mesh) {
  bool any = false;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& part = *scene.mMeshes[m];
    any = any || (part.mMaterialIndex < scene.mNumMaterials &&
                  diffuse_texture_of(*scene.mMaterials[part.mMaterialIndex]));
  }
  if (!any) return;
  SceneTextures textures(scene, path);
  TriangleMesh uvs;  // only its corner_uvs and triangle_textures
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const auto texture = textures.texture_of(*scene.mMeshes[m]);
    if (!texture) {
      mesh.texture_note = textures.note();
      return;
    }
    append_corner_uvs(*scene.mMeshes[m], *texture, uvs);
  }
  mesh.corner_uvs = std::move(uvs.corner_uvs);
  mesh.triangle_textures = std::move(uvs.triangle_textures);
  mesh.textures = textures.take_textures();
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, std::string* sha256) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(path, 0, "cannot open: " + ec.message());
  if (!fs::exists(status)) throw InputError(path, 0, "no such file");
  if (fs::is_directory(status)) throw InputError(path, 0, "is a directory, not a mesh file");
  // The bytes are read once: checked by the guard, and given to assimp from memory unless the
  // file is a regular one (a .gltf names its buffers by path, so assimp must open those itself).
  const std::string content = read_file_bytes(path);
  if (sha256 != nullptr) *sha256 = sha256_hex(content);
  if (counted_mesh_format(path, content) != CountedMeshFormat::kNone)
    check_mesh_counts(path, content);
  else
    check_polygon_sizes(path, content);
  if (content.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path, 0, "file is empty");
  Assimp::Importer importer;
  // Only positions, colours, texture coordinates and textures are used; dropping the rest keeps
  // big files cheap.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_LIGHTS | aiComponent_CAMERAS);
  const unsigned flags =
      aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_PreTransformVertices;
  const aiScene* scene = fs::is_regular_file(status)
                             ? importer.ReadFile(path, flags)
                             : importer.ReadFileFromMemory(content.data(), content.size(), flags,
                                                           format_hint(path, content).c_str());
  if (scene == nullptr)
    throw InputError(path, 0, "cannot read mesh: " + one_line(importer.GetErrorString()));
  const bool keep_colors = all_meshes_have_colors(*scene);
  TriangleMesh raw;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    append_mesh(*scene->mMeshes[m], keep_colors, raw, path);
  if (!keep_colors) add_textures(*scene, path, raw);
  TriangleMesh mesh = weld_and_clean(raw);
  if (mesh.triangles.empty())
    throw InputError(path, 0, "the mesh has no triangle of positive area");
  return mesh;
}

}  // namespace osvp
