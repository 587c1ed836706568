#include "instances/base/version.hpp"

#include "osvp_git_commit.hpp"  // generated at build time by cmake/git_commit.cmake

#ifndef OSVP_VERSION
#define OSVP_VERSION "0.0.0"
#endif

namespace osvp {

std::string osvp_version() {
  return OSVP_VERSION;
}
std::string osvp_git_commit() {
  return OSVP_GIT_COMMIT;
}

std::string compiler_version() {
#if defined(__clang__)
  return "Clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "unknown compiler";
#endif
}

}  // namespace osvp
