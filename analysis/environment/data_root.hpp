// Optional data outside the repository, found through one data root.
//
// The tests need nothing of it (their subset is in tests/data). The benchmarks and paper/ read the
// complete public libraries and the authors' view patterns from DATA_ROOT:
//   DATA_ROOT/benchmarks/orlib/*.txt        OR-Library set covering (J.E. Beasley), all sets
//   DATA_ROOT/benchmarks/steiner/data.*     Steiner triple covering instances
//   DATA_ROOT/benchmarks/known-optima.tsv   best objectives of the two (columns as tests/data's)
//   DATA_ROOT/reference/hemisphere/N.txt    the paper authors' N-view hemisphere patterns
// DATA_ROOT is $OSVP_DATA if set, else the folder the build was configured with
// (OSVP_DEFAULT_DATA_ROOT, `../shared` beside the source tree), which may not exist.
#pragma once

#include <string>
#include <vector>

namespace osvp {

// The data root (see above); it need not exist.
std::string data_root();

// DATA_ROOT/relative if that file exists. Otherwise throws InputError with one line naming the
// missing path, what it is and where to get it.
std::string data_file(const std::string& relative);

// Where `relative` comes from and how to get it (the second half of data_file's message).
std::string data_file_origin(const std::string& relative);

// One row of a public mesh list (benchmarks/meshes.tsv, meshes-hard.tsv: name, Debian package,
// path in the package, sha256, notes; scripts/fetch-meshes.sh stores the mesh as NAME.EXT).
struct MeshListEntry {
  std::string name;
  std::string package;
  std::string path_in_package;
  // The file scripts/fetch-meshes.sh makes of it in `cache`: cache/NAME.EXT.
  [[nodiscard]] std::string cached_file(const std::string& cache) const;
};

// The rows of a mesh list (after its header line). Throws InputError naming `table` if it cannot
// be read.
std::vector<MeshListEntry> read_mesh_list(const std::string& table);

}  // namespace osvp
