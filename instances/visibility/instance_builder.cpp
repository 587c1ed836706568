#include "instances/visibility/instance_builder.hpp"
#include <cstdlib>
#include "instances/base/atomic_file.hpp"
#include "instances/base/number_format.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "instances/base/error.hpp"
#include "instances/base/sha256.hpp"
#include "instances/base/text_reader.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/mesh/mesh_loader.hpp"
#include "instances/visibility/visibility_fast.hpp"
#include "instances/visibility/visibility_reference.hpp"

namespace osvp {
namespace {

constexpr std::string_view kBuiltinPrefix = "builtin:";

bool is_builtin(const std::string& spec) {
  return spec.rfind(kBuiltinPrefix, 0) == 0;
}

class StageClock {
 public:
  explicit StageClock(std::vector<StageTime>& times) : times_(times) {}
  void done(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    times_.push_back({stage, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }

 private:
  std::vector<StageTime>& times_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void check_parameters(const InstanceBuildOptions& o) {
  if (o.grid < 2 || o.grid > kMaxCellsPerAxis)
    throw InputError::for_field("grid", "must be in [2, " + std::to_string(kMaxCellsPerAxis) +
                                            "], got " + std::to_string(o.grid));
  if (!(o.view_radius > 1) || !std::isfinite(o.view_radius))
    throw InputError::for_field("view_radius",
                                "must be finite and > 1 (the object's radius in object units)");
  // Ray origins become OctoMap keys: they must lie inside its key range.
  const double key_range = (kOctomapKeyOffset - 1) * grid_resolution(o.grid);
  if (o.view_radius >= key_range)
    throw InputError::for_field("view_radius", "must be below " + std::to_string(key_range) +
                                                   " at this grid (the OctoMap key range)");
  if (!(o.object_radius_m > 0) || !std::isfinite(o.object_radius_m))
    throw InputError::for_field("object_radius", "must be positive and finite");
  if (!(o.visibility.max_range > 0) || !std::isfinite(o.visibility.max_range))
    throw InputError("the maximum ray range must be positive and finite");
}

}  // namespace

TriangleMesh load_mesh_source(const std::string& spec, std::string* sha256) {
  if (sha256 != nullptr) sha256->clear();
  if (is_builtin(spec)) return builtin_shape(spec.substr(kBuiltinPrefix.size()));
  return load_mesh(spec, sha256);
}

std::string instance_name_for(const std::string& mesh_spec) {
  if (is_builtin(mesh_spec)) return mesh_spec.substr(kBuiltinPrefix.size());
  return std::filesystem::path(mesh_spec).stem().string();
}

namespace {

// Where solved view sets are kept: $OSVP_CACHE, else $XDG_CACHE_HOME/osvp, else ~/.cache/osvp.
std::string view_cache_directory() {
  if (const char* c = std::getenv("OSVP_CACHE"); c != nullptr && *c != 0)
    return std::string(c) + "/views";
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != 0)
    return std::string(x) + "/osvp/views";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != 0)
    return std::string(h) + "/.cache/osvp/views";
  return "";
}

}  // namespace

std::vector<Eigen::Vector3d> cached_tammes_directions(int n, const TammesOptions& tammes) {
  const TammesOptions defaults;
  if (tammes.rounds == defaults.rounds &&
      tammes.evaluations_per_round == defaults.evaluations_per_round &&
      tammes.starts == defaults.starts) {
    if (const ShippedTammesSet* shipped = shipped_tammes_set(n)) return shipped->directions;
  }
  // The solver is deterministic, so a cached result is bit-identical to a fresh one; the key
  // holds every option, and the directions are stored in round-trip precision.
  const std::string dir = view_cache_directory();
  const std::string key = "tammes-" + std::to_string(n) + "-r" + std::to_string(tammes.rounds) +
                          "-e" + std::to_string(tammes.evaluations_per_round) + "-s" +
                          std::to_string(tammes.starts) + "-v1.txt";
  if (!dir.empty()) {
    const std::string path = dir + "/" + key;
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
      try {
        std::vector<Eigen::Vector3d> cached = read_view_directions(path, 1e-12);
        if (static_cast<int>(cached.size()) == n) return cached;
      } catch (const InputError&) {
        // A damaged cache entry is recomputed and replaced below.
      }
    }
  }
  std::vector<Eigen::Vector3d> directions = solve_tammes(n, tammes).directions;
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!ec) {
      std::string text;
      for (const auto& d : directions)
        text +=
            format_double(d.x()) + " " + format_double(d.y()) + " " + format_double(d.z()) + "\n";
      try {
        write_file_atomically(dir + "/" + key, text);
      } catch (const InputError&) {
        // An unwritable cache only costs the next run the solve.
      }
    }
  }
  return directions;
}

ViewSpace make_view_space(const std::string& spec, double radius, const TammesOptions& tammes) {
  ViewSpace views;
  views.radius = radius;
  std::int64_t count = 0;
  if (!spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos) {
    if (!parse_int64(spec, count) || count < 1 || count > kMaxTammesViews)
      throw InputError::for_field("views", spec + ": the number of views must be in [1, " +
                                               std::to_string(kMaxTammesViews) + "]");
    views.directions = cached_tammes_directions(static_cast<int>(count), tammes);
    views.source = "tammes:" + spec;
  } else {
    views.directions = read_view_directions(spec);
    views.source = spec;
  }
  return views;
}

std::string visibility_method_name(VisibilityMethod method) {
  return std::string(name_of(kVisibilityMethodNames, method));
}

BuiltInstance build_visibility_instance(const InstanceBuildOptions& options) {
  check_parameters(options);
  BuiltInstance out;
  StageClock clock(out.times);
  std::string sha256;  // of the bytes loaded: the file is read once, so a pipe works
  TriangleMesh raw =
      options.mesh_data ? *options.mesh_data : load_mesh_source(options.mesh, &sha256);
  for (auto& v : raw.vertices) v = options.mesh_rotation * v;
  const std::string digest = sha256.empty() ? "" : "sha256:" + sha256;
  clock.done("load mesh");
  throw_if_interrupted(options.visibility.interrupt);
  out.mesh = normalize_mesh(raw);
  clock.done("normalize");
  out.voxels = voxelize_surface(out.mesh.mesh, grid_resolution(options.grid));
  clock.done("voxelize");
  throw_if_interrupted(options.visibility.interrupt);
  out.views = make_view_space(options.views, options.view_radius, options.tammes);
  const std::vector<CameraPose> poses = view_poses(out.views);
  clock.done("view space");
  throw_if_interrupted(options.visibility.interrupt);
  // Every voxel centre lies within view_radius + sqrt(3) of every camera (the grid is [-1, 1]^3),
  // so a longer ray sees nothing more; clamping keeps float ray ends finite for any range
  // (1e30 squared overflowed and saw nothing).
  VisibilityOptions visibility_options = options.visibility;
  visibility_options.max_range =
      std::min(visibility_options.max_range, options.view_radius + 2.0 * std::sqrt(3.0));
  const Visibility visibility =
      options.method == VisibilityMethod::kFast
          ? compute_visibility_fast(out.voxels, poses, visibility_options)
          : compute_visibility_reference(out.voxels, poses, visibility_options);
  clock.done("visibility (" + visibility_method_name(options.method) + ")");
  VisibilitySource source;
  source.mesh = options.mesh;
  source.mesh_digest = digest;
  source.centre = out.mesh.centre;
  source.scale = out.mesh.scale;
  source.object_radius_m = options.object_radius_m;
  source.mesh_rotation = options.mesh_rotation;
  source.grid = options.grid;
  source.visibility_method = visibility_method_name(options.method);
  out.instance = make_visibility_instance(
      options.name.empty() ? instance_name_for(options.mesh) : options.name, out.voxels, out.views,
      poses, visibility, options.visibility, source);
  clock.done("instance");
  return out;
}

}  // namespace osvp
