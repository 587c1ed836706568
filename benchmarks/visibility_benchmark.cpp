// Visibility stage on the 12 public meshes: voxels, rows kept by the paper's filter (> 20 views),
// nonzeros, OctoMap castRay (reference) time, fast time, their ratio, and whether the two give
// identical visible sets; plus the hemisphere Tammes solver for N = 144.
// Usage: osvp_bench_visibility [--repeats N] [--views FILE] [--threads T] [--meshes DIR]
//   --repeats  median wall time of N runs of each implementation (default 3)
//   --views    N (osvp's Tammes set, default 144) or a file of view directions (the authors' set:
//   $OSVP_DATA/reference/hemisphere/144.txt)
//   --threads  threads of the fast implementation (default 0: all cores)
//   --meshes   the mesh cache of scripts/fetch-meshes.sh (default $OSVP_MESH_CACHE, else
//              ${XDG_CACHE_HOME:-$HOME/.cache}/osvp/meshes)
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "benchmarks/bench_support.hpp"
#include "instances/base/error.hpp"
#include "instances/mesh/mesh_loader.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/views/view_space.hpp"
#include "instances/visibility/instance_builder.hpp"
#include "instances/visibility/visibility_fast.hpp"
#include "instances/visibility/visibility_instance.hpp"
#include "instances/visibility/visibility_reference.hpp"
#include "instances/voxels/shell_closure.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace {

using namespace osvp;

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  int threads = 0;
  std::string views_file = "144";
  std::string cache = bench::default_mesh_cache();
  CLI::App app(
      "Visibility stage on the 12 public meshes: OctoMap castRay (reference) against the fast "
      "implementation, and the hemisphere Tammes solver for N = 144",
      "osvp_bench_visibility");
  bench::add_repeats_option(app, repeats, "median wall time of N runs of each implementation");
  bench::add_views_file_option(app, views_file,
                               "N (osvp's Tammes set) or a file of view directions");
  app.add_option("--threads", threads, "threads of the fast implementation (0: all cores)")
      ->type_name("T")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  bench::add_meshes_option(app, cache);
  bench::parse_command_line(app, argc, argv);
  const auto meshes = bench::mesh_table(cache);
  for (const auto& m : meshes)
    if (!std::filesystem::exists(m.file)) {
      std::fprintf(
          stderr,
          "%s is missing: run scripts/fetch-meshes.sh (or set OSVP_MESH_CACHE / --meshes)\n",
          m.file.c_str());
      return 1;
    }
  try {
    const ViewSpace views = make_view_space(views_file, 3.0);
    const std::vector<CameraPose> poses = view_poses(views);
    VisibilityOptions options;
    options.threads = threads;
    const unsigned used_threads =
        threads > 0 ? static_cast<unsigned>(threads) : std::thread::hardware_concurrency();
    std::printf(
        "views: %s (%d), grid 50, exact-overlap voxels, fast on %u threads, median of %d runs\n\n",
        views_file.c_str(), views.size(), used_threads, repeats);
    std::printf(
        "| mesh | triangles | closed mesh | voxels | closed shell | rows > 20 views | nonzeros | "
        "reference s | fast s | ratio | identical |\n");
    std::printf("|---|---:|:-:|---:|:-:|---:|---:|---:|---:|---:|:-:|\n");
    std::vector<double> ratios;
    bool all_identical = true;
    for (const auto& m : meshes) {
      const NormalizedMesh mesh = normalize_mesh(load_mesh(m.file));
      const SurfaceVoxels voxels = voxelize_surface(mesh.mesh, grid_resolution(50));
      // The shell check is only meaningful for a closed mesh (every edge shared by two faces).
      const bool closed_mesh = count_open_or_inconsistent_edges(mesh.mesh) == 0;
      const ShellClosure shell = check_shell_closure(mesh.mesh, voxels);
      const std::string shell_text = !closed_mesh ? "n/a"
                                     : shell.closed()
                                         ? "yes"
                                         : "NO (" + std::to_string(shell.leaked) + " leaked)";
      Visibility reference, fast;
      const double t_ref = bench::median_seconds(
          repeats, [&] { reference = compute_visibility_reference(voxels, poses, options); });
      const double t_fast = bench::median_seconds(
          repeats, [&] { fast = compute_visibility_fast(voxels, poses, options); });
      const bool identical = reference == fast;
      all_identical &= identical;
      VisibilitySource source;
      source.mesh = m.file;
      source.visibility_method = "reference";
      const Instance instance =
          make_visibility_instance(m.name, voxels, views, poses, reference, options, source);
      ratios.push_back(t_ref / t_fast);
      std::printf("| %s | %zu | %s | %d | %s | %d | %lld | %.3f | %.4f | %.1f | %s |\n",
                  m.name.c_str(), mesh.mesh.triangles.size(), closed_mesh ? "yes" : "no",
                  voxels.size(), shell_text.c_str(), rows_seen_by_more_than(instance, 20),
                  static_cast<long long>(instance.matrix.num_nonzeros()), t_ref, t_fast,
                  t_ref / t_fast, identical ? "yes" : "NO");
      std::fflush(stdout);
    }
    std::printf(
        "\nreference / fast: geometric mean %.1f, min %.1f; identical visible sets on all meshes: "
        "%s\n",
        bench::geometric_mean(ratios), *std::min_element(ratios.begin(), ratios.end()),
        all_identical ? "yes" : "NO");
    std::printf("authors' view set: min separation %.3f deg\n",
                min_angular_separation_degrees(views.directions));
    TammesResult tammes;
    const double t_tammes = bench::seconds_of([&] { tammes = solve_tammes(144); });
    std::printf(
        "Tammes N = 144 (hemisphere, NLopt): min separation %.3f deg, %lld evaluations, %.2f s\n",
        tammes.min_separation_degrees, static_cast<long long>(tammes.evaluations), t_tammes);
    return all_identical ? 0 : 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
