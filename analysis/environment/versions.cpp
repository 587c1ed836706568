#include "analysis/environment/versions.hpp"

#include <CbcConfig.h>
#include <IpoptConfig.h>
#include <embree3/rtcore_config.h>
#include <png.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "instances/base/version.hpp"

#ifndef OSVP_OCTOMAP_VERSION
#define OSVP_OCTOMAP_VERSION "unknown"
#endif
#ifndef OSVP_ASSIMP_VERSION
#define OSVP_ASSIMP_VERSION "unknown"
#endif
#ifndef OSVP_NLOPT_VERSION
#define OSVP_NLOPT_VERSION "unknown"
#endif

namespace osvp {

nlohmann::ordered_json versions_json() {
  nlohmann::ordered_json v;
  v["osvp"] = osvp_version();
  v["commit"] = osvp_git_commit();
  v["compiler"] = compiler_version();
  v["ipopt"] = IPOPT_VERSION;
  v["cbc"] = CBC_VERSION;
  v["octomap"] = OSVP_OCTOMAP_VERSION;
  v["assimp"] = OSVP_ASSIMP_VERSION;
  v["nlopt"] = OSVP_NLOPT_VERSION;
  v["embree"] = RTC_VERSION_STRING;
  v["libpng"] = PNG_LIBPNG_VER_STRING;
  v["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
               "." + std::to_string(EIGEN_MINOR_VERSION);
  v["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                       std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  return v;
}

}  // namespace osvp
