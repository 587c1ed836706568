// Simulated capture and evaluation on the truth: the two ray-casting engines side by side
// (Embree and the own BVH: build, one 640 x 480 render with 1 thread and all threads), PNG
// encoding at several zlib levels, and the coverage proxies of 40 views, on the mug and the
// public meshes.
// Usage: osvp_bench_capture [--repeats N] [--meshes DIR]
//   --repeats  median over N runs (default 5); a render time is the median over 8 views of the
//              144 candidates and the repeats, the engines alternating view by view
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
#include "instances/mesh/mesh_loader.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/views/view_space.hpp"
#include "instances/visibility/instance_builder.hpp"

namespace {

using namespace osvp;

// The built-in mug (file empty), then the public meshes that are in the cache.
std::vector<bench::MeshEntry> cached_meshes(const std::string& cache) {
  std::vector<bench::MeshEntry> out{{"mug (builtin)", ""}};
  for (const auto& m : bench::mesh_table(cache))
    if (std::filesystem::exists(m.file)) out.push_back(m);
  return out;
}

struct EngineTimes {
  double own = 0, embree = 0;  // median seconds per image
  double embree_uniform = 0;   // Embree with the uniform appearance: ray casting without texture
};

// Median render time of each engine, alternating engines view by view and repeat by repeat so
// that both see the same load of a shared machine.
EngineTimes render_times(const MeshRayCaster& own, const MeshRayCaster& embree,
                         const std::vector<CameraPose>& views, int repeats, int threads) {
  const CameraIntrinsics camera;
  RenderOptions options;
  options.threads = threads;
  RenderOptions uniform = options;
  uniform.appearance = AppearanceChoice::kUniform;
  std::vector<double> own_times, embree_times, uniform_times;
  for (const auto& pose : views)
    for (int r = 0; r < repeats; ++r) {
      own_times.push_back(bench::seconds_of([&] { render_image(own, camera, pose, options); }));
      embree_times.push_back(
          bench::seconds_of([&] { render_image(embree, camera, pose, options); }));
      uniform_times.push_back(
          bench::seconds_of([&] { render_image(embree, camera, pose, uniform); }));
    }
  return {bench::median(own_times), bench::median(embree_times), bench::median(uniform_times)};
}

void print_png_table(const RgbaImage& image, int repeats) {
  std::printf(
      "\nPNG encoding of the first view of the mug (640 x 480 RGBA), median of %d runs; level = "
      "zlib compression level (6 = zlib's default, the former setting)\n\n",
      3 * repeats);
  std::printf("| zlib level | encode ms | KB | ms vs level 6 |\n|---:|---:|---:|---:|\n");
  std::vector<std::pair<int, std::pair<double, std::size_t>>> rows;
  double level6 = 0;
  for (const int level : {6, 1, 2, 3, 9}) {
    std::size_t bytes = 0;
    const double t =
        bench::median_seconds(3 * repeats, [&] { bytes = encode_png(image, level).size(); });
    if (level == 6) level6 = t;
    std::printf("| %d%s | %.1f | %.0f | %.2f |\n", level,
                level == kDefaultPngCompression ? " (default)" : "", 1e3 * t,
                static_cast<double>(bytes) / 1024, t / level6);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  std::string cache = bench::default_mesh_cache();
  CLI::App app(
      "Simulated capture and evaluation on the truth: Embree against the own BVH (build and "
      "render), PNG encoding levels and coverage proxies on the mug and the public meshes",
      "osvp_bench_capture");
  bench::add_repeats_option(app, repeats,
                            "median over N runs; a render time is the median over 8 views of the "
                            "144 candidates and the repeats");
  bench::add_meshes_option(app, cache, "; missing meshes are skipped");
  bench::parse_command_line(app, argc, argv);
  try {
    const auto directions = make_view_space("144", 3.0).directions;
    std::vector<CameraPose> render_views;
    for (std::size_t v = 0; v < directions.size(); v += 18)
      render_views.push_back(look_at(3 * directions[v]));
    std::vector<Eigen::Vector3d> evaluation_views;
    for (std::size_t k = 0; k < 40; ++k)
      evaluation_views.push_back(3 * directions[k * directions.size() / 40]);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    std::printf(
        "640 x 480, %zu views of the 144 candidates at radius 3, median of %d runs each, engines "
        "alternating; shading with the mesh's appearance; all threads = %u; coverage proxies of "
        "%zu views at grid 50 (voxelize + visibility + proxies)\n\n",
        render_views.size(), repeats, cores, evaluation_views.size());
    std::printf(
        "| mesh | triangles | appearance | build ms own BVH | build ms Embree | render ms own BVH "
        "(1 thread) | render ms Embree (1 thread) | render ms Embree, uniform grey (1 thread) | "
        "render ms own BVH (%u threads) | render ms Embree (%u threads) | own / Embree (1 "
        "thread) | proxies ms |\n",
        cores, cores);
    std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    RgbaImage mug_image;
    for (const auto& m : cached_meshes(cache)) {
      const TriangleMesh mesh =
          normalize_mesh(m.file.empty() ? make_mug() : load_mesh(m.file)).mesh;
      const double build_own =
          bench::median_seconds(repeats, [&] { MeshRayCaster caster(mesh, RayEngine::kOwnBvh); });
      const double build_embree =
          bench::median_seconds(repeats, [&] { MeshRayCaster caster(mesh, RayEngine::kEmbree); });
      const MeshRayCaster own(mesh, RayEngine::kOwnBvh), embree(mesh, RayEngine::kEmbree);
      const EngineTimes one = render_times(own, embree, render_views, repeats, 1);
      const EngineTimes all = render_times(own, embree, render_views, repeats, 0);
      if (m.file.empty())
        mug_image = render_image(embree, CameraIntrinsics{}, render_views.front());
      const double proxies = bench::median_seconds(
          repeats, [&] { evaluate_views_on_mesh(mesh, evaluation_views, 3, EvaluationOptions{}); });
      const std::string appearance(
          appearance_name(resolve_appearance(mesh, AppearanceChoice::kAuto)));
      std::printf(
          "| %s | %zu | %s | %.2f | %.2f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f |\n",
          m.name.c_str(), mesh.triangles.size(), appearance.c_str(), 1e3 * build_own,
          1e3 * build_embree, 1e3 * one.own, 1e3 * one.embree, 1e3 * one.embree_uniform,
          1e3 * all.own, 1e3 * all.embree, one.own / one.embree, 1e3 * proxies);
      std::fflush(stdout);
    }
    print_png_table(mug_image, repeats);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
