#include "paper/paper_runs.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>
#include <sstream>

#include "analysis/environment/data_root.hpp"
#include "analysis/evaluation/plan_scene.hpp"
#include "analysis/plan/plan_outputs.hpp"
#include "analysis/plan/planner.hpp"
#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"
#include "instances/mesh/degradation.hpp"
#include "instances/mesh/mesh_loader.hpp"
#include "instances/mesh/normalization.hpp"
#include "instances/voxels/surface_voxels.hpp"

namespace osvp::paper {
namespace {

struct MeshFile {
  std::string name, path;
};

std::vector<MeshFile> public_meshes(const PaperConfig& c) {
  const std::regex only(c.only.empty() ? "." : c.only);
  std::vector<MeshFile> out;
  for (const MeshListEntry& e :
       read_mesh_list(std::string(OSVP_SOURCE_DIR) + "/benchmarks/meshes.tsv")) {
    if (!std::regex_search(e.name, only)) continue;
    const std::string file = e.cached_file(c.mesh_cache);
    if (!std::filesystem::exists(file))
      throw InputError(file, 0, "missing: run scripts/fetch-meshes.sh first");
    out.push_back({e.name, file});
  }
  return out;
}

// The candidate view set: the authors' 144.txt from the data root, or osvp's Tammes set.
std::string view_set(const PaperConfig& c) {
  return c.views == "authors" ? data_file("reference/hemisphere/144.txt") : c.views;
}

// The PRV pattern of n views: the authors' N.txt from the data root, or Tammes n ("").
std::string pattern_for(const PaperConfig& c, int n) {
  return c.views == "authors" ? data_file("reference/hemisphere/" + std::to_string(n) + ".txt")
                              : "";
}

std::vector<Eigen::Vector3d> positions_of(const PlanResult& plan) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& v : plan.views) p.push_back(v.position);
  return p;
}

Run evaluate(const PlanResult& plan, const SurfaceVoxels& truth, const TriangleMesh& truth_mesh,
             const PaperConfig& c, const std::string& object, const std::string& experiment,
             const std::string& variant, int alpha) {
  Run r;
  r.object = object;
  r.experiment = experiment;
  r.variant = variant;
  r.alpha = alpha;
  r.views = static_cast<int>(plan.views.size());
  r.beta = plan.beta;
  r.movement_m = plan.movement_cost_m();
  r.plan_seconds = plan.seconds;
  r.solver_status = plan.solution ? status_name(plan.solution->status) : "-";
  r.path_optimal = plan.path.optimal;
  EvaluationOptions eo;
  eo.metres_per_unit = plan.options.object_radius_m;
  r.proxies = evaluate_views_on_voxels(truth, positions_of(plan), alpha, eo);
  if (c.image_metrics) {
    const EvaluationResult images =
        evaluate_reconstruction(scene_of_plan(plan, truth_mesh), c.evaluation);
    r.psnr = images.psnr_mean;
    r.ssim = images.ssim_mean;
    r.evaluate_seconds = images.seconds.total;
  }
  return r;
}

// The plan's outputs (plan.svg, PLY, ...) and gnuplot data for the 3-D view-configuration figure.
void write_view_configuration(const PlanResult& plan, const std::string& out_dir,
                              const std::string& object) {
  write_plan_outputs(plan, out_dir + "/plans/" + object);
  std::string views, voxels, path;
  for (std::size_t k = 0; k < plan.views.size(); ++k) {
    const auto& p = plan.views[k].position;
    views += format_double(p.x()) + " " + format_double(p.y()) + " " + format_double(p.z()) + " " +
             std::to_string(k + 1) + "\n";
  }
  for (const auto& c : plan.built.voxels.centres)
    voxels += format_double(c.x()) + " " + format_double(c.y()) + " " + format_double(c.z()) + "\n";
  for (const auto& w : plan.waypoints)
    path += format_double(w.x()) + " " + format_double(w.y()) + " " + format_double(w.z()) + "\n";
  std::filesystem::create_directories(out_dir + "/data");
  write_file_atomically(out_dir + "/data/views_" + object + ".dat", views);
  write_file_atomically(out_dir + "/data/voxels_" + object + ".dat", voxels);
  write_file_atomically(out_dir + "/data/path_" + object + ".dat", path);
}

void progress(const Run& r) {
  std::fprintf(stderr, "paper: %-12s %-7s %-12s alpha %d: %2d views, %.3f m, share>=2 %.3f, %.2f s",
               r.object.c_str(), r.experiment.c_str(), r.variant.c_str(), r.alpha, r.views,
               r.movement_m, r.proxies.share_seen_by_2, r.plan_seconds);
  if (r.psnr)
    std::fprintf(stderr, ", PSNR %.2f dB, SSIM %.4f (%.1f s)", *r.psnr, r.ssim.value_or(0),
                 r.evaluate_seconds);
  std::fprintf(stderr, "\n");
}

}  // namespace

const std::vector<std::string>& paper_parts() {
  static const std::vector<std::string> parts = {"table1", "ablation", "baselines", "prior"};
  return parts;
}

bool PaperConfig::has_part(const std::string& part) const {
  return std::find(parts.begin(), parts.end(), part) != parts.end();
}

std::vector<Run> run_experiments(const PaperConfig& c) {
  std::vector<Run> runs;
  const std::string views = view_set(c);
  for (const MeshFile& mesh : public_meshes(c)) {
    const TriangleMesh raw = load_mesh(mesh.path);
    const SurfaceVoxels truth = voxelize_surface(normalize_mesh(raw).mesh, grid_resolution(50));
    const auto record = [&](const PlanResult& plan, const std::string& experiment,
                            const std::string& variant, int alpha) {
      runs.push_back(evaluate(plan, truth, raw, c, mesh.name, experiment, variant, alpha));
      progress(runs.back());
    };
    PlanOptions base;
    base.mesh = mesh.path;
    base.views = views;
    for (int alpha : c.alphas) {
      PlanOptions o = base;
      o.alpha = alpha;
      const PlanResult ours = run_plan(o);
      record(ours, "ours", "", alpha);
      if (alpha == c.prior_alpha) write_view_configuration(ours, c.out_dir, mesh.name);
      if (c.has_part("ablation")) {
        PlanOptions flat = o;
        flat.beta = 0.0;
        record(run_plan(flat), "beta0", "", alpha);
      }
      if (!c.has_part("baselines")) continue;
      const int count = static_cast<int>(ours.views.size());
      for (int seed = 1; seed <= c.random_seeds; ++seed) {
        PlanOptions rnd = o;
        rnd.planner = PlannerKind::kRandom;
        rnd.count = count;
        rnd.seed = static_cast<std::uint64_t>(seed);
        record(run_plan(rnd), "random", "seed " + std::to_string(seed), alpha);
      }
      PlanOptions pat = o;
      pat.planner = PlannerKind::kPattern;
      pat.count = count;
      pat.pattern_file = pattern_for(c, count);
      record(run_plan(pat), "pattern",
             pat.pattern_file.empty() ? "tammes " + std::to_string(count)
                                      : std::to_string(count) + ".txt",
             alpha);
    }
    if (!c.has_part("prior")) continue;
    // Prior quality: plan on a degraded copy of the truth, evaluate on the truth.
    for (const std::string& spec : c.degradations) {
      PlanOptions o = base;
      o.alpha = c.prior_alpha;
      o.mesh_data = std::make_shared<const TriangleMesh>(degrade_mesh(raw, spec));
      o.name = mesh.name + "-" + spec;
      record(run_plan(o), "prior", spec, c.prior_alpha);
    }
  }
  return runs;
}

std::string runs_csv(const std::vector<Run>& runs) {
  std::ostringstream out;
  out << "object,experiment,variant,alpha,views,beta,movement_m,plan_s,solver_status,path_optimal,"
         "exposed_voxels,"
         "share_seen_by_1,share_seen_by_2,share_seen_by_alpha,mean_widest_baseline_deg,mean_"
         "dispersion_deg,"
         "share_baseline_above_30deg,min_nearest_view_m,mean_nearest_view_m,psnr,ssim,evaluate_s\n";
  for (const Run& r : runs) {
    const auto& p = r.proxies;
    const double m = p.metres_per_unit;
    out << r.object << ',' << r.experiment << ",\"" << r.variant << "\"," << r.alpha << ','
        << r.views << ',' << format_double(r.beta) << ',' << format_double(r.movement_m) << ','
        << format_fixed(r.plan_seconds, 3) << ',' << r.solver_status << ','
        << (r.path_optimal ? "yes" : "no") << ',' << p.exposed_voxels << ','
        << format_double(p.share_seen_by_1) << ',' << format_double(p.share_seen_by_2) << ','
        << format_double(p.share_seen_by_alpha) << ','
        << format_double(p.mean_widest_baseline_degrees) << ','
        << format_double(p.mean_dispersion_degrees) << ','
        << format_double(p.share_baseline_above_threshold) << ','
        << format_double(p.min_nearest_view_distance * m) << ','
        << format_double(p.mean_nearest_view_distance * m) << ','
        << (r.psnr ? format_double(*r.psnr) : "") << ',' << (r.ssim ? format_double(*r.ssim) : "")
        << ',' << (r.psnr ? format_fixed(r.evaluate_seconds, 3) : "") << '\n';
  }
  return out.str();
}

}  // namespace osvp::paper
