#include "analysis/environment/data_root.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "instances/base/error.hpp"

namespace osvp {

std::string data_root() {
  if (const char* env = std::getenv("OSVP_DATA"); env != nullptr && *env != 0) return env;
  return OSVP_DEFAULT_DATA_ROOT;
}

std::string data_file_origin(const std::string& relative) {
  const auto starts = [&](const char* prefix) { return relative.rfind(prefix, 0) == 0; };
  if (starts("benchmarks/orlib/"))
    return "an OR-Library set covering file (J.E. Beasley, OR-Library: scpinfo); put the library's "
           "files in DATA_ROOT/benchmarks/orlib/";
  if (starts("benchmarks/steiner/"))
    return "a Steiner triple covering instance (data.9 ... data.243, distributed with the "
           "OR-Library-style set covering collections); put them in DATA_ROOT/benchmarks/steiner/";
  if (starts("benchmarks/known-optima.tsv"))
    return "the table of best objectives (format: tests/data/benchmarks/known-optima.tsv)";
  if (starts("reference/hemisphere/"))
    return "one of the paper authors' hemisphere view patterns (N.txt, from the paper's code, "
           "github.com/psc0628/DM-OSVP; not redistributed with osvp, it has no licence); "
           "osvp's own view sets need no file: --views N";
  return "optional data";
}

std::string data_file(const std::string& relative) {
  const std::string path = data_root() + "/" + relative;
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  throw InputError("missing data file " + path + ": " + data_file_origin(relative) +
                   " (set OSVP_DATA to the data root)");
}

std::string MeshListEntry::cached_file(const std::string& cache) const {
  return cache + "/" + name + std::filesystem::path(path_in_package).extension().string();
}

std::vector<MeshListEntry> read_mesh_list(const std::string& table) {
  std::ifstream in(table);
  if (!in) throw InputError(table, 0, "cannot open the mesh list");
  std::vector<MeshListEntry> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    MeshListEntry e;
    std::getline(ss, e.name, '\t');
    std::getline(ss, e.package, '\t');
    std::getline(ss, e.path_in_package, '\t');
    if (!e.name.empty()) out.push_back(std::move(e));
  }
  return out;
}

}  // namespace osvp
