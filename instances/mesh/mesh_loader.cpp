#include "instances/mesh/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "instances/base/error.hpp"
#include "instances/base/sha256.hpp"
#include "instances/base/text_reader.hpp"
#include "instances/mesh/mesh_file_guard.hpp"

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
  // Only positions and colours are used; dropping the rest keeps big files cheap.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS |
                                  aiComponent_ANIMATIONS | aiComponent_TEXTURES |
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
  TriangleMesh mesh = weld_and_clean(raw);
  if (mesh.triangles.empty())
    throw InputError(path, 0, "the mesh has no triangle of positive area");
  return mesh;
}

}  // namespace osvp
