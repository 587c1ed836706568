// Loading meshes from files with assimp (PLY, OBJ, STL, OFF, glTF/GLB, DAE, ...).
//
// The scene graph is flattened with aiProcess_PreTransformVertices, so every mesh instance
// appears where its node transforms put it, and all meshes are merged into one TriangleMesh
// (visibility is about the whole object, not its parts). Faces are triangulated; point and line
// primitives and degenerate triangles (repeated or collinear vertices: zero area) are dropped,
// because they have no surface to voxelize. Vertex colours of the first colour channel are kept
// when every merged mesh has them. Otherwise textures are kept when every merged mesh has
// texture coordinates (channel 0) and a material whose diffuse (glTF 2: base colour) texture is
// an image texture_image.hpp decodes, embedded in the file or a file named relative to the mesh's
// directory: the corner uvs and decoded images of triangle_mesh.hpp. A texture that cannot be
// used (undecodable, a missing file, a part without one) never fails the load, which planning needs
// only the geometry of; the mesh is then untextured and texture_note says why.
#pragma once

#include <string>

#include "instances/mesh/triangle_mesh.hpp"

namespace osvp {

// Throws InputError naming `path` if the file cannot be read (with assimp's message), claims more
// elements in its header than it holds (OFF, PLY: mesh_file_guard.hpp, checked before assimp
// allocates them), has a face index out of range, no triangle of positive area, or a NaN or
// infinite coordinate.
// The file is read once (a pipe or FIFO works); `sha256`, if given, receives the hex digest of
// the bytes read.
TriangleMesh load_mesh(const std::string& path, std::string* sha256 = nullptr);

}  // namespace osvp
