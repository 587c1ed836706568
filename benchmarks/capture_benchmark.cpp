// Simulated capture and evaluation on the truth: ray-caster hierarchy build, one 640 x 480 render
// (1 thread and all threads), PNG encoding, and the coverage proxies of 40 views, on the mug and
// the public meshes.
// Usage: osvp_bench_capture [--repeats N] [--meshes DIR]
//   --repeats  median over N runs (default 5); a render time is the median over 8 views of the
//              144 candidates and the repeats
//   --meshes   the mesh cache of scripts/fetch-meshes.sh (default $OSVP_MESH_CACHE, else
//              ${XDG_CACHE_HOME:-$HOME/.cache}/osvp/meshes); missing meshes are skipped
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "analysis/capture/png_image.hpp"
#include "analysis/capture/ray_caster.hpp"
#include "analysis/evaluation/coverage_proxies.hpp"
#include "benchmarks/bench_support.hpp"
#include "instances/base/error.hpp"
#include "instances/mesh/builtin_shapes.hpp"
#include "instances/visibility/instance_builder.hpp"
#include "instances/mesh/mesh_loader.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/views/view_space.hpp"

namespace {

using namespace osvp;

// The built-in mug (file empty), then the public meshes that are in the cache.
std::vector<bench::MeshEntry> cached_meshes(const std::string& cache) {
  std::vector<bench::MeshEntry> out{{"mug (builtin)", ""}};
  for (const auto& m : bench::mesh_table(cache))
    if (std::filesystem::exists(m.file)) out.push_back(m);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  std::string cache = bench::default_mesh_cache();
  CLI::App app(
      "Simulated capture and evaluation on the truth: ray-caster build, render, PNG encoding and "
      "coverage proxies on the mug and the public meshes",
      "osvp_bench_capture");
  bench::add_repeats_option(app, repeats,
                            "median over N runs; a render time is the median over 8 views of the "
                            "144 candidates and the repeats");
  bench::add_meshes_option(app, cache, "; missing meshes are skipped");
  bench::parse_command_line(app, argc, argv);
  try {
    const auto directions =
        make_view_space("144", 3.0).directions;
    std::vector<CameraPose> render_views;
    for (std::size_t v = 0; v < directions.size(); v += 18)
      render_views.push_back(look_at(3 * directions[v]));
    std::vector<Eigen::Vector3d> evaluation_views;
    for (std::size_t k = 0; k < 40; ++k)
      evaluation_views.push_back(3 * directions[k * directions.size() / 40]);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    std::printf(
        "640 x 480, %zu views of the 144 candidates, median of %d runs; all threads = %u; coverage "
        "proxies of %zu views at grid 50 (voxelize + visibility + proxies)\n\n",
        render_views.size(), repeats, cores, evaluation_views.size());
    std::printf(
        "| mesh | triangles | BVH build ms | render ms (1 thread) | render ms (%u threads) | PNG "
        "encode ms | PNG KB | proxies ms |\n",
        cores);
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    const CameraIntrinsics camera;
    for (const auto& m : cached_meshes(cache)) {
      const TriangleMesh mesh =
          normalize_mesh(m.file.empty() ? make_mug() : load_mesh(m.file)).mesh;
      const double build = bench::median_seconds(repeats, [&] { MeshRayCaster caster(mesh); });
      const MeshRayCaster caster(mesh);
      const auto render_time = [&](int threads) {
        RenderOptions options;
        options.threads = threads;
        std::vector<double> times;
        for (const auto& pose : render_views)
          for (int r = 0; r < repeats; ++r)
            times.push_back(
                bench::seconds_of([&] { render_image(caster, camera, pose, options); }));
        return bench::median(times);
      };
      const double one = render_time(1), all = render_time(0);
      const RgbaImage image = render_image(caster, camera, render_views.front());
      std::size_t bytes = 0;
      const double encode =
          bench::median_seconds(repeats, [&] { bytes = encode_png(image).size(); });
      const double proxies = bench::median_seconds(
          repeats, [&] { evaluate_views_on_mesh(mesh, evaluation_views, 3, EvaluationOptions{}); });
      std::printf("| %s | %zu | %.2f | %.1f | %.1f | %.1f | %.0f | %.0f |\n", m.name.c_str(),
                  mesh.triangles.size(), 1e3 * build, 1e3 * one, 1e3 * all, 1e3 * encode,
                  static_cast<double>(bytes) / 1024, 1e3 * proxies);
      std::fflush(stdout);
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
