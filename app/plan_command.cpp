// `osvp plan`: the main job, a prior mesh in, ordered camera poses and the path out.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "analysis/plan/plan_outputs.hpp"
#include "analysis/plan/planner.hpp"
#include "app/command_context.hpp"
#include "app/common_options.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"

namespace osvp {
namespace {

struct PlanArgs {
  std::string mesh = "builtin:default";
  std::string out;
  std::string beta_probes = "carry";
  std::string decider = "alternate";
  std::string filter = "paper", beta_search = "grid", planner = "ours", edge_model = "protocol",
              visibility = "fast";
  std::string up = "+z", front;
  std::vector<double> rotate, initial_view, object_pose;
  std::string base_frame = "base_link";
  std::optional<double> beta;
  bool json = false;
  bool no_presolve = false;
  PlanOptions options;
};

std::string default_out_dir(const PlanResult& plan) {
  return "osvp-out/" + plan.built.instance.name;
}

void print_summary(const PlanResult& plan, const std::string& dir, std::ostream& out) {
  const PlanOptions& o = plan.options;
  out << "object     " << plan.built.instance.name << " (" << o.mesh
      << "): " << plan.built.voxels.keys.size() << " voxels, " << plan.built.instance.num_columns()
      << " candidate views\n";
  out << "plan       " << planner_kind_name(o.planner) << ": " << plan.views.size() << " views";
  if (o.planner == PlannerKind::kOptimized) {
    out << ", alpha " << o.alpha << ", beta " << format_double(plan.beta);
    if (plan.search)
      out << " (" << beta_search_mode_name(o.beta_search) << " search, "
          << (plan.search->decided && !plan.search->heuristic ? "proved largest"
                                                              : "not proved largest")
          << ")";
    const Solution& s = *plan.solution;
    out << ", " << status_name(s.status) << " (" << s.backend << ", bound "
        << format_double(s.lower_bound) << ")";
  }
  out << "\n";
  if (plan.search) {
    const BetaSearchResult& b = *plan.search;
    out << "beta search " << beta_probe_order_name(b.order) << ": " << b.probes.size()
        << " probes (" << b.backend_probes() << " by " << o.solver << ", " << b.decider_probes()
        << " by the decider, " << b.heuristic_probes()
        << " by the heuristic check), proofs: " << b.infeasibility_proofs() << " infeasible, "
        << b.optimality_proofs() << " optimal\n";
  }
  out << "movement   " << format_fixed(plan.movement_cost_m(), 3) << " m ("
      << format_fixed(plan.movement_cost(), 3) << " object units), path "
      << (plan.path.optimal ? "proved shortest"
                            : "heuristic, gap " + format_fixed(100 * plan.path.gap(), 2) + " %")
      << " (" << plan.path.method << ")\n";
  out << "times      ";
  for (const auto& t : plan.times) out << t.stage << " " << format_fixed(t.seconds, 3) << " | ";
  out << "total " << format_fixed(plan.seconds, 3) << " s\n";
  out << "outputs    " << dir
      << "/{plan.json, transforms.json, views.ply, path.ply, prior.bt, plan.svg"
      << (o.object_pose ? ", poses.yaml}\n" : "}\n");
}

// The flags, in the order --help lists them.
void add_object_flags(CLI::App& cmd, PlanArgs& args) {
  cmd.add_option("mesh", args.mesh, "prior mesh (any format assimp reads) or builtin:NAME")
      ->capture_default_str();
  cmd.add_option("-o,--out", args.out, "output directory (default osvp-out/<object>)");
}

void add_beta_flags(CLI::App& cmd, PlanArgs& args) {
  PlanOptions& o = args.options;
  cmd.add_option("--alpha", o.alpha, "views required per surface voxel")->capture_default_str();
  cmd.add_option("--beta", args.beta, "fixed distance-constraint beta (no search)");
  cmd.add_option("--beta-search", args.beta_search,
                 "grid (paper: 0, 1.0, ..., 9.9) or exact (breakpoints)")
      ->capture_default_str();
  cmd.add_flag("--optimal-probes", o.optimal_probes,
               "solve every beta probe to optimality, as the paper (same result, slower)");
  cmd.add_option("--beta-probes", args.beta_probes,
                 "carry (results carry across probes, heuristic check first) or bisect (paper)")
      ->check(CLI::IsMember(names_of(kBetaProbeOrderNames)))
      ->capture_default_str();
  cmd.add_flag(
      "--serial-probes", [&o](std::int64_t) { o.speculative_final = false; },
      "carry: solve the final optimum after the last back-end probe instead of beside "
      "it on a second core (same result)");
  cmd.add_option("--decider", args.decider,
                 "carry, exact back end: who decides feasibility just above the largest known "
                 "feasible beta: alternate (CDCL and branch-and-bound in turns), cdcl (CaDiCaL) "
                 "or backend (same beta)")
      ->check(CLI::IsMember(names_of(kBetaDeciderNames)))
      ->capture_default_str();
  cmd.add_option("--solver", o.solver, "back end: exact, cbc, cdcl, local-search, greedy, lp-ipopt")
      ->capture_default_str();
}

void add_view_space_flags(CLI::App& cmd, PlanArgs& args) {
  PlanOptions& o = args.options;
  cmd.add_option("--views", o.views,
                 "candidate views: N (Tammes on the hemisphere) or a file of unit vectors")
      ->capture_default_str();
  cmd.add_option("--view-radius", o.view_radius, "view sphere radius, object units")
      ->capture_default_str();
  cmd.add_option("--grid", o.grid, "voxels across [-1, 1]")->capture_default_str();
  cmd.add_option("--visibility", args.visibility, "fast or reference (OctoMap castRay)")
      ->capture_default_str();
  cmd.add_option("--filter", args.filter,
                 "row filter: paper (> threshold views), stated (< alpha views dropped), none")
      ->capture_default_str();
  cmd.add_option("--filter-threshold", o.filter_threshold, "paper filter threshold")
      ->capture_default_str();
  cmd.add_option("--object-radius", o.object_radius_m,
                 "real object radius in metres (scales all outputs)")
      ->capture_default_str();
}

void add_frame_flags(CLI::App& cmd, PlanArgs& args) {
  cmd.add_option(
         "--initial-view", args.initial_view,
         "initial camera position X Y Z in object units (the start view is the nearest candidate)")
      ->expected(3);
  cmd.add_option("--up", args.up,
                 "the mesh axis that points up in the robot frame (+y for glTF/GLB)")
      ->capture_default_str();
  cmd.add_option("--front", args.front,
                 "the mesh axis facing the input camera; turned towards the initial view");
  cmd.add_option("--rotate", args.rotate,
                 "extra rotation of the mesh: RX RY RZ degrees (applied first, x then y then z)")
      ->expected(3);
  cmd.add_option("--object-pose", args.object_pose,
                 "the object's pose in the robot base frame: X Y Z [QW QX QY QZ] (metres, unit "
                 "quaternion w first); adds base-frame poses to plan.json and writes poses.yaml")
      ->expected(3, 7);
  cmd.add_option("--base-frame", args.base_frame,
                 "frame id of the robot base for --object-pose (poses.yaml)")
      ->capture_default_str();
}

void add_solve_flags(CLI::App& cmd, PlanArgs& args) {
  PlanOptions& o = args.options;
  add_seed_option(cmd, o.seed, "random seed");
  cmd.add_option("--time-limit", o.time_limit_seconds, "per solve, seconds")->capture_default_str();
  cmd.add_option("--total-time-limit", o.total_time_limit_seconds,
                 "for the whole beta search, seconds");
  cmd.add_option("--move-budget", o.move_budget,
                 "local-search: moves per solve (default: 10000 per beta probe; --time-limit still "
                 "applies)");
  cmd.add_flag("--no-presolve", args.no_presolve, "solve the formulated models without presolve");
}

void add_baseline_and_path_flags(CLI::App& cmd, PlanArgs& args) {
  PlanOptions& o = args.options;
  cmd.add_option(
         "--planner", args.planner,
         "ours, random (start view + count-1 random) or pattern (fixed pattern of count views)")
      ->capture_default_str();
  cmd.add_option("--count", o.count, "views for --planner random or pattern");
  cmd.add_option("--pattern", o.pattern_file,
                 "pattern file of unit vectors (default: Tammes pattern of --count views)");
  cmd.add_option("--edge-model", args.edge_model,
                 "protocol (segment, arc, segment) or shortest (tangents and arc)")
      ->capture_default_str();
  cmd.add_option("--obstacle-radius", o.obstacle_radius,
                 "obstacle sphere radius for the path, object units")
      ->capture_default_str();
  cmd.add_flag("--json", args.json, "print plan.json to stdout instead of the summary");
}

// --rotate RX RY RZ (degrees, about x, then y, then z) as a rotation matrix.
Eigen::Matrix3d extra_rotation(const std::vector<double>& degrees) {
  if (degrees.empty()) return Eigen::Matrix3d::Identity();
  for (double a : degrees)
    if (!std::isfinite(a)) throw InputError("--rotate angles must be finite");
  const double d = M_PI / 180;
  return (Eigen::AngleAxisd(degrees[2] * d, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(degrees[1] * d, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(degrees[0] * d, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The flags' text parsed into the planner's options: every enum through its name table.
PlanOptions plan_options(const PlanArgs& args) {
  PlanOptions options = args.options;
  check_move_budget_flag(options.move_budget, options.solver);
  options.mesh = args.mesh;
  options.beta = args.beta;
  options.presolve = !args.no_presolve;
  options.beta_probe_order = parse_choice("--beta-probes", args.beta_probes, kBetaProbeOrderNames);
  options.decider = parse_choice("--decider", args.decider, kBetaDeciderNames);
  options.row_filter = parse_choice("--filter", args.filter, kRowFilterNames);
  options.beta_search = parse_choice("--beta-search", args.beta_search, kBetaSearchModeNames);
  options.planner = parse_choice("--planner", args.planner, kPlannerKindNames);
  options.edge_model = parse_choice("--edge-model", args.edge_model, kEdgeModelNames);
  options.visibility = parse_choice("--visibility", args.visibility, kVisibilityMethodNames);
  if (!args.initial_view.empty())
    options.initial_view =
        Eigen::Vector3d(args.initial_view[0], args.initial_view[1], args.initial_view[2]);
  const Eigen::Matrix3d extra = extra_rotation(args.rotate);
  if (args.base_frame.empty()) throw InputError("--base-frame must not be empty");
  if (!args.object_pose.empty()) {
    options.object_pose = object_pose_from_values(args.object_pose);
    options.object_pose->frame_id = args.base_frame;
  }
  options.mesh_rotation = frame_rotation(args.up, args.front, options.initial_view) * extra;
  return options;
}

void run_plan_command(const PlanArgs& args, CommandContext& context) {
  const PlanOptions options = plan_options(args);
  // An explicit -o is claimed (checked and locked) before the work, so a directory osvp may
  // not write, or one another plan is writing, fails at once; the default one depends on the
  // object's name and is claimed after planning.
  std::optional<OutputDirectory> out;
  if (!args.out.empty()) out.emplace(args.out);
  const PlanResult plan = run_plan(options, &context.interrupted);
  throw_if_interrupted(context);
  const std::string dir = args.out.empty() ? default_out_dir(plan) : args.out;
  if (!out) out.emplace(dir);
  write_plan_outputs(plan, *out);
  if (args.json) {
    std::cout << plan_to_json(plan).dump(2) << "\n";
  } else {
    print_summary(plan, dir, std::cout);
  }
}

}  // namespace

void add_plan_command(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "plan views and the path for a prior mesh (default: a built-in mug)");
  add_object_flags(*cmd, *args);
  add_beta_flags(*cmd, *args);
  add_view_space_flags(*cmd, *args);
  add_frame_flags(*cmd, *args);
  add_solve_flags(*cmd, *args);
  add_baseline_and_path_flags(*cmd, *args);
  cmd->callback(
      [args, &context] { context.run = [args, &context] { run_plan_command(*args, context); }; });
}

}  // namespace osvp
