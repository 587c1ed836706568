// What produced an output: osvp's version and commit, the compiler and the libraries.
#pragma once

#include <string>

namespace osvp {

std::string osvp_version();      // e.g. "0.1.0"
std::string osvp_git_commit();   // commit built from ("-dirty": with local edits), or "unknown"
std::string compiler_version();  // e.g. "GCC 12.2.0"

}  // namespace osvp
