#include "instances/mesh/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "instances/base/error.hpp"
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

// The first bytes of a file (enough to recognize an OFF or PLY header).
std::string file_head(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return "";
  std::string head(64, '\0');
  head.resize(std::fread(head.data(), 1, head.size(), f.get()));
  return head;
}

}  // namespace

TriangleMesh load_mesh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, 0, "no such file");
  if (counted_mesh_format(path, file_head(path)) != CountedMeshFormat::kNone)
    check_mesh_counts(path, read_text_file(path));
  Assimp::Importer importer;
  // Only positions and colours are used; dropping the rest keeps big files cheap.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS |
                                  aiComponent_ANIMATIONS | aiComponent_TEXTURES |
                                  aiComponent_LIGHTS | aiComponent_CAMERAS);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_PreTransformVertices);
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
