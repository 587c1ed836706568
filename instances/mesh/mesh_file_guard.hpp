// Memory and truncation guard for mesh files whose header states element counts (OFF, PLY),
// checked before assimp sees the file.
//
// assimp allocates what such a header claims before reading the data: "OFF\n1000000000
// 1000000000 0\n" (27 bytes) makes it allocate and touch ~23 GB (the process is killed), and a
// file shorter than its header says makes it abort (OFF: an ai_assert in TriangulateProcess) or
// read out of bounds (binary PLY). So the counts are checked against the file first:
// - OFF (by the .off extension or an [ST][C][N][4][n]OFF header): the file must hold at least one
//   non-empty, non-comment line per vertex and per face after the counts;
// - ASCII PLY: at least one non-empty line per element after end_header;
// - binary PLY: the body is walked element by element (scalars by size, lists by their count) and
//   must not end early.
// Other formats (OBJ, STL, glTF/GLB, ...) carry no counts that assimp trusts this way (STL and
// glTF check theirs against the data) and pass unchecked. The guard checks sizes only; whether
// the data are numbers, indices in range and coordinates finite is checked after loading.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace osvp {

enum class CountedMeshFormat { kNone, kOff, kPly };

// The format whose counts need checking, from the file name's extension and its first bytes
// (`head` may be just the start of the file).
CountedMeshFormat counted_mesh_format(const std::string& name, std::string_view head);

// Throws InputError naming `name` if an OFF or PLY header claims more than `content` (the whole
// file) holds, or a face has more than kMaxPolygonVertices vertices; does nothing for other
// formats.
void check_mesh_counts(const std::string& name, std::string_view content);

// Largest face: assimp triangulates a polygon by ear cutting, quadratic in its size (one face of
// 100000 vertices took minutes), while meshes osvp plans from have triangles and small polygons.
inline constexpr std::int64_t kMaxPolygonVertices = 1000;

// The same limit for formats without counts: OBJ faces (by the .obj extension, or a name without
// extension whose bytes are neither OFF nor PLY). Throws InputError naming the line.
void check_polygon_sizes(const std::string& name, std::string_view content);

}  // namespace osvp
