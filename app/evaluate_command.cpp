// `osvp evaluate`: the reconstruction quality of a plan, as PSNR and SSIM of a radiance field
// trained on the planned views of the true mesh, at novel test views.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/evaluation/evaluation_outputs.hpp"
#include "analysis/evaluation/plan_scene.hpp"
#include "app/command_context.hpp"
#include "app/common_options.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"

namespace osvp {
namespace {

struct EvaluateArgs {
  std::string mesh, plan, out;
  EvaluationSettings settings;
  int threads = 0;
  int contact_views = 4;
  int field_grid = 0;
};

// One line on a terminal, rewritten in place; nothing when stderr is not a terminal.
class EvaluateProgress {
 public:
  void operator()(const EvaluationProgress& p) {
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (p.phase == last_phase_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_phase_ = p.phase;
    last_draw_ = now;
    std::string line = "\r\033[Kosvp evaluate: " + p.phase + " " + std::to_string(p.done);
    if (p.total > 0) line += "/" + std::to_string(p.total);
    if (p.phase == "train") line += ", loss " + format_fixed(p.loss, 5);
    std::cerr << line << std::flush;
  }
  EvaluateProgress() = default;
  EvaluateProgress(const EvaluateProgress&) = delete;
  EvaluateProgress& operator=(const EvaluateProgress&) = delete;
  // Clears the line, also when an error or Ctrl-C ends the command.
  ~EvaluateProgress() {
    if (tty_ && !last_phase_.empty()) std::cerr << "\r\033[K" << std::flush;
  }

 private:
  bool tty_ = ::isatty(STDERR_FILENO) != 0;
  std::string last_phase_;
  std::chrono::steady_clock::time_point last_draw_;
};

std::string default_out_dir(const std::string& plan_file) {
  std::filesystem::path dir = std::filesystem::path(plan_file).parent_path();
  if (dir.empty()) dir = ".";
  return (dir / "evaluation").string();
}

void check_args(const EvaluateArgs& a) {
  const EvaluationSettings& s = a.settings;
  if (s.width < 1 || s.height < 1) throw InputError("--width and --height must be >= 1");
  if (s.test_views.count < 1) throw InputError("--test-views must be >= 1");
  if (s.field.iterations < 0) throw InputError("--iterations must be >= 0 (0: the default)");
  if (a.threads < 0) throw InputError("--threads must be >= 0");
  if (a.contact_views < 1) throw InputError("--contact-views must be >= 1");
  if (a.field_grid != 0 && (a.field_grid < 2 || a.field_grid > 512))
    throw InputError("--field-grid must be in [2, 512] (0: the field's coarse-to-fine default)");
}

void print_summary(const EvaluateArgs& a, const PlanScene& p, const EvaluationResult& r,
                   const std::string& dir, std::ostream& out) {
  out << "mesh       " << a.mesh << " (" << p.mesh_triangles << " triangles, " << p.appearance
      << ")\n";
  out << "plan       " << p.plan_file << " (" << r.training_views << " training views)\n";
  out << "test views " << r.test_views.size() << " at radius " << format_double(r.test_views.radius)
      << ", " << format_fixed(r.test_views.min_angle_to_avoided_degrees, 2)
      << " deg from the nearest candidate or planned view\n";
  out << "images     " << r.camera.width << "x" << r.camera.height << "\n";
  out << "field      " << r.field.iterations << " iterations, grid " << r.field.final_grid
      << ", loss " << format_double(r.field.final_loss) << "\n";
  out << "quality    PSNR " << format_fixed(r.psnr_mean, 2) << " dB, SSIM "
      << format_fixed(r.ssim_mean, 4) << " (mean of " << r.scores.size() << " test views)\n";
  out << "times      render " << format_fixed(r.seconds.render_training + r.seconds.render_test, 3)
      << " | train " << format_fixed(r.seconds.train, 3) << " | render field "
      << format_fixed(r.seconds.render_field, 3) << " | metrics "
      << format_fixed(r.seconds.metrics, 3) << " | total " << format_fixed(r.seconds.total, 3)
      << " s\n";
  out << "outputs    " << dir << "/{evaluation.json, contact_sheet.png}\n";
}

}  // namespace

void add_evaluate_command(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<EvaluateArgs>();
  EvaluationSettings& s = args->settings;
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "reconstruction quality of a plan: PSNR and SSIM of a radiance field trained on the "
      "planned views of the true mesh, at novel test views");
  cmd->footer(
      "The true mesh is placed as `osvp capture` places it, rendered at the planned poses (the "
      "only training data) and at test views spread uniformly over the view hemisphere (none "
      "within 1 degree of a candidate view), composited on a white background. Writes "
      "DIR/evaluation.json and DIR/contact_sheet.png (default DIR: evaluation/ in the plan's "
      "directory); nothing is written if anything fails.");
  cmd->add_option("mesh", args->mesh,
                  "the TRUE mesh: a file (PLY, OBJ, STL, OFF, glTF, ...) or builtin:NAME")
      ->required();
  cmd->add_option("plan", args->plan, "the plan's transforms.json, or a directory containing one")
      ->required();
  cmd->add_option("-o,--out", args->out, "output directory (default: PLANDIR/evaluation)");
  cmd->add_option("--test-views", s.test_views.count, "novel views the field is judged on")
      ->capture_default_str();
  cmd->add_option("--width", s.width, "evaluation image width (the plan's intrinsics rescaled)")
      ->capture_default_str();
  cmd->add_option("--height", s.height, "evaluation image height")->capture_default_str();
  cmd->add_option("--iterations", s.field.iterations,
                  "training iterations of the field (0: its default)")
      ->capture_default_str();
  add_seed_option(*cmd, s.field.seed, "seed of the field's training");
  cmd->add_option("--threads", args->threads,
                  "threads (0 = all cores; results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--field-grid", args->field_grid,
                  "one grid of N vertices per side instead of the field's coarse-to-fine stages "
                  "(0: the default; small N for quick checks)")
      ->capture_default_str();
  cmd->add_option("--contact-views", args->contact_views, "test views on the contact sheet")
      ->capture_default_str();
  cmd->callback([args, &context] {
    context.run = [args, &context] {
      check_args(*args);
      EvaluationSettings settings = args->settings;
      settings.field.threads = args->threads;
      settings.render.threads = args->threads;
      settings.kept_images = args->contact_views;
      if (args->field_grid > 0) {
        settings.field.grid_sizes = {args->field_grid};
        settings.field.grid_growth_at.clear();
      }
      const PlanScene plan = load_plan_scene(args->mesh, args->plan);
      const std::string dir = args->out.empty() ? default_out_dir(plan.plan_file) : args->out;
      check_evaluation_directory(dir);
      EvaluateProgress progress;
      const EvaluationResult result =
          evaluate_reconstruction(plan.scene, settings, [&](const EvaluationProgress& p) {
            throw_if_interrupted(context);
            progress(p);
          });
      throw_if_interrupted(context);
      EvaluationRecord record;
      record.mesh = args->mesh;
      record.plan_file = plan.plan_file;
      record.plan_json = plan.plan_json;
      record.candidate_views = plan.candidate_views;
      record.mesh_triangles = plan.mesh_triangles;
      record.appearance = plan.appearance;
      record.settings = settings;
      write_evaluation_outputs(dir, result, record);
      print_summary(*args, plan, result, dir, std::cout);
    };
  });
}

}  // namespace osvp
