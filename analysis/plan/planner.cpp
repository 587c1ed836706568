#include "analysis/plan/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "analysis/verification/checked_solve.hpp"
#include "analysis/verification/checker.hpp"
#include "formulations/formulation.hpp"
#include "instances/base/deadline.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"
#include "instances/base/random.hpp"
#include "instances/views/view_space.hpp"
#include "solvers/backend.hpp"

namespace osvp {
namespace {

class StageTimer {
 public:
  explicit StageTimer(std::vector<StageTime>& times)
      : times_(times), last_(std::chrono::steady_clock::now()) {}
  void done(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    times_.push_back({stage, std::chrono::duration<double>(now - last_).count()});
    last_ = now;
  }
  void restart() { last_ = std::chrono::steady_clock::now(); }

 private:
  std::vector<StageTime>& times_;
  std::chrono::steady_clock::time_point last_;
};

void check_options(const PlanOptions& o) {
  if (o.alpha < 1) throw InputError::for_field("alpha", "must be at least 1");
  if (!(o.object_radius_m > 0) || !std::isfinite(o.object_radius_m))
    throw InputError::for_field("object_radius", "must be positive");
  if (!o.initial_view.allFinite()) throw InputError::for_field("initial_view", "must be finite");
  if (o.initial_view.z() < 0)
    throw InputError::for_field("initial_view", "must lie on the upper hemisphere (z >= 0)");
  if (o.beta && (!(*o.beta >= 0) || !std::isfinite(*o.beta)))
    throw InputError::for_field("beta", "must be a finite number >= 0");
  if (!(o.time_limit_seconds > 0)) throw InputError::for_field("time_limit", "must be positive");
  if (!(o.total_time_limit_seconds > 0))
    throw InputError::for_field("total_time_limit", "must be positive");
  if (!(o.view_radius > 0) || !std::isfinite(o.view_radius))
    throw InputError::for_field("view_radius",
                                "must be positive and finite, got " + format_double(o.view_radius));
  if (!(o.obstacle_radius > 0) || o.obstacle_radius >= o.view_radius)
    throw InputError::for_field("obstacle_radius",
                                format_double(o.obstacle_radius) +
                                    " must be positive and smaller than the view radius " +
                                    format_double(o.view_radius));
  if (o.planner != PlannerKind::kOptimized && o.count < 1)
    throw InputError::for_field("count", "must be at least 1 for a baseline planner");
  if (o.planner == PlannerKind::kPattern && o.pattern_file.empty() && o.count > kMaxTammesViews)
    throw InputError::for_field("count", std::to_string(o.count) +
                                             " is more views than a generated "
                                             "pattern can have (at most " +
                                             std::to_string(kMaxTammesViews) +
                                             "); give a pattern file");
}

std::vector<std::int32_t> random_selection(std::int32_t n, std::int32_t start, std::int32_t count,
                                           std::uint64_t seed) {
  if (count > n)
    throw InputError::for_field(
        "count", std::to_string(count) + " exceeds the " + std::to_string(n) + " candidate views");
  std::vector<std::int32_t> others;
  for (std::int32_t j = 0; j < n; ++j)
    if (j != start) others.push_back(j);
  Random rng(seed);
  rng.shuffle(others);
  std::vector<std::int32_t> chosen{start};
  chosen.insert(chosen.end(), others.begin(), others.begin() + (count - 1));
  std::sort(chosen.begin() + 1, chosen.end());
  return chosen;
}

}  // namespace

std::string planner_kind_name(PlannerKind kind) {
  return std::string(name_of(kPlannerKindNames, kind));
}

Eigen::Matrix3d frame_rotation(const std::string& up, const std::string& front,
                               const Eigen::Vector3d& initial_view) {
  auto axis = [](const std::string& name, const char* field) -> Eigen::Vector3d {
    if (name.size() == 2 && (name[0] == '+' || name[0] == '-')) {
      const double s = name[0] == '+' ? 1.0 : -1.0;
      if (name[1] == 'x') return s * Eigen::Vector3d::UnitX();
      if (name[1] == 'y') return s * Eigen::Vector3d::UnitY();
      if (name[1] == 'z') return s * Eigen::Vector3d::UnitZ();
    }
    throw InputError::for_field(field, "'" + name + "' is not an axis (+x, -x, +y, -y, +z, -z)");
  };
  const Eigen::Vector3d u = axis(up, "up");
  Eigen::Matrix3d r =
      Eigen::Quaterniond::FromTwoVectors(u, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (!front.empty()) {
    const Eigen::Vector3d f = r * axis(front, "front");
    if (std::abs(f.z()) > 0.5)
      throw InputError::naming_fields(
          {field_named("front"), {" must be perpendicular to "}, field_named("up")});
    const double target = std::atan2(initial_view.y(), initial_view.x());
    const double current = std::atan2(f.y(), f.x());
    r = Eigen::AngleAxisd(target - current, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r;
  }
  return r;
}

namespace {

InstanceBuildOptions instance_build_options(const PlanOptions& options,
                                            const std::atomic<bool>* interrupt) {
  InstanceBuildOptions build;
  build.mesh = options.mesh;
  build.mesh_data = options.mesh_data;
  build.name = options.name;
  build.mesh_rotation = options.mesh_rotation;
  build.views = options.views;
  build.grid = options.grid;
  build.view_radius = options.view_radius;
  build.object_radius_m = options.object_radius_m;
  build.method = options.visibility;
  build.visibility.interrupt = interrupt;
  return build;
}

FormulationOptions formulation_options(const PlanOptions& options, std::int32_t start_candidate) {
  FormulationOptions f;
  f.alpha = options.alpha;
  f.row_filter = options.row_filter;
  f.filter_threshold = options.filter_threshold;
  f.start_view = ColumnIndex(start_candidate);
  return f;
}

SolverOptions solver_options(const PlanOptions& options, const std::atomic<bool>* interrupt) {
  SolverOptions so;
  so.time_limit_seconds = options.time_limit_seconds;
  so.seed = options.seed;
  so.move_budget = options.move_budget;
  so.interrupt = interrupt;
  return so;
}

BetaSearchOptions beta_search_options(const PlanOptions& options, const Deadline& total) {
  BetaSearchOptions bs;
  bs.mode = options.beta_search;
  bs.presolve = options.presolve;
  bs.optimal_probes = options.optimal_probes;
  bs.order = options.beta_probe_order;
  bs.speculative_final = options.speculative_final;
  bs.decider = options.decider;
  bs.total_time_limit_seconds = std::max(0.0, total.remaining());
  return bs;
}

// The optimum at the fixed options.beta.
void solve_at_fixed_beta(FormulationOptions f, Backend& backend, SolverOptions so,
                         const Deadline& total, PlanResult& plan, StageTimer& timer) {
  const PlanOptions& options = plan.options;
  f.beta = *options.beta;
  plan.model = formulate(plan.built.instance, f);
  timer.done("formulate");
  so.time_limit_seconds = std::min(so.time_limit_seconds, std::max(0.0, total.remaining()));
  plan.solution =
      solve_with_presolve_checked(backend, plan.model->model, so, options.presolve).solution;
  plan.beta = *options.beta;
  timer.done("solve");
}

// The largest feasible beta and the optimum there; InputError when not even beta = 0 is.
void search_and_solve(const FormulationOptions& f, Backend& backend, const SolverOptions& so,
                      const Deadline& total, const std::atomic<bool>* interrupt, PlanResult& plan,
                      StageTimer& timer) {
  const PlanOptions& options = plan.options;
  plan.search =
      search_beta(plan.built.instance, f, backend, so, beta_search_options(options, total));
  timer.done("beta search and solve");
  if (!plan.search->found) {
    throw_if_interrupted(interrupt);
    throw InputError("no feasible plan: alpha " + std::to_string(options.alpha) +
                     " cannot be met even without distance constraints (" +
                     (plan.search->decided ? std::string("proved") : plan.search->note) + ")");
  }
  plan.model = plan.search->model;
  plan.solution = plan.search->solution;
  plan.beta = plan.search->beta;
}

// A solved model is a plan only when it has something to cover and a solution.
void check_solved_model(const PlanResult& plan) {
  const PlanOptions& options = plan.options;
  const Instance& raw = plan.built.instance;
  // A filter that keeps no voxel leaves nothing to plan for: the "plan" would be the start view
  // alone, optimal for an empty model, which is never what was asked.
  if (plan.model->model.num_rows() == 0)
    throw InputError::naming_fields(
        {{"the row filter keeps none of the " + std::to_string(raw.num_rows()) +
          " voxels (filter " + row_filter_name(options.row_filter) +
          (options.row_filter == RowFilter::kPaperCompatible
               ? ", threshold " + std::to_string(options.filter_threshold)
               : std::string()) +
          ", " + std::to_string(raw.num_columns()) +
          " candidate views): nothing to cover; use more views or another "},
         field_named("filter")});
  if (!has_solution(plan.solution->status)) {
    throw InputError(std::string("no feasible plan at beta ") + format_double(plan.beta) + ": " +
                     (plan.solution->status == SolveStatus::kInfeasible ? "proved infeasible"
                                                                        : plan.solution->message));
  }
}

// The optimized planner: formulation, beta (searched or fixed), checked optimum; the selected
// candidates.
std::vector<std::int32_t> optimized_selection(const Deadline& total,
                                              const std::atomic<bool>* interrupt, PlanResult& plan,
                                              StageTimer& timer) {
  const PlanOptions& options = plan.options;
  const FormulationOptions f = formulation_options(options, plan.start_candidate);
  auto backend = make_backend(options.solver);
  const SolverOptions so = solver_options(options, interrupt);
  if (options.beta)
    solve_at_fixed_beta(f, *backend, so, total, plan, timer);
  else
    search_and_solve(f, *backend, so, total, interrupt, plan, timer);
  throw_if_interrupted(interrupt);
  check_solved_model(plan);
  std::vector<std::int32_t> candidates;
  for (ColumnIndex j : plan.solution->columns) candidates.push_back(j.value());
  return candidates;
}

// The views the path visits, and where it starts.
struct VisitPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::int32_t> candidates;  // candidate of each point (empty for a pattern)
  std::int32_t start = 0;                // index into points
};

// The pattern baseline: a fixed pattern, from the pattern view nearest the initial view.
VisitPoints pattern_points(const PlanOptions& options) {
  VisitPoints visit;
  const ViewSpace pattern = make_view_space(
      options.pattern_file.empty() ? std::to_string(options.count) : options.pattern_file,
      options.view_radius);
  visit.points = pattern.positions();
  if (!options.pattern_file.empty() && options.count > 0 &&
      static_cast<std::int32_t>(visit.points.size()) != options.count)
    throw InputError::naming_fields(
        {{options.pattern_file + ": holds " + std::to_string(visit.points.size()) + " views but "},
         field_named("count"),
         {" is " + std::to_string(options.count)}});
  visit.start = nearest_candidate(visit.points, options.initial_view).value();
  return visit;
}

// Selected candidates, from the start candidate (which every selection holds).
VisitPoints selected_points(const Instance& raw, std::vector<std::int32_t> candidates,
                            std::int32_t start_candidate) {
  VisitPoints visit;
  for (std::int32_t c : candidates)
    visit.points.push_back(raw.view_positions[static_cast<std::size_t>(c)]);
  visit.start = static_cast<std::int32_t>(
      std::find(candidates.begin(), candidates.end(), start_candidate) - candidates.begin());
  if (visit.start == static_cast<std::int32_t>(candidates.size()))
    throw InputError("internal: the start view is not in the selection");
  visit.candidates = std::move(candidates);
  return visit;
}

// The shortest open path through the points, its waypoints and the views in visiting order.
void plan_path(const VisitPoints& visit, const std::atomic<bool>* interrupt, PlanResult& plan,
               StageTimer& timer) {
  const PlanOptions& options = plan.options;
  PathGeometry geometry;
  geometry.obstacle_radius = options.obstacle_radius;
  geometry.model = options.edge_model;
  PathOptions po;
  po.time_limit_seconds = options.path_time_limit_seconds;
  po.seed = options.seed;
  po.interrupt = interrupt;
  plan.path = shortest_open_path(visit.points, visit.start, geometry, po);
  throw_if_interrupted(interrupt);
  plan.waypoints = path_waypoints(visit.points, plan.path.order, geometry, options.waypoint_step);
  timer.done("path");
  for (std::size_t k = 0; k < plan.path.order.size(); ++k) {
    const auto at = static_cast<std::size_t>(plan.path.order[k]);
    PlannedView v;
    v.candidate = visit.candidates.empty() ? -1 : visit.candidates[at];
    v.position = visit.points[at];
    v.pose = look_at(v.position);
    v.leg_length = k == 0 ? 0.0 : plan.path.leg_lengths[k - 1];
    plan.views.push_back(v);
  }
}

}  // namespace

PlanResult run_plan(const PlanOptions& options, const std::atomic<bool>* interrupt) {
  check_options(options);
  const Deadline total(options.total_time_limit_seconds, interrupt);
  PlanResult plan;
  plan.options = options;
  StageTimer timer(plan.times);

  plan.built = build_visibility_instance(instance_build_options(options, interrupt));
  for (const auto& t : plan.built.times) plan.times.push_back(t);
  timer.restart();
  throw_if_interrupted(interrupt);
  const Instance& raw = plan.built.instance;
  plan.start_candidate = nearest_candidate(raw.view_positions, options.initial_view).value();

  VisitPoints visit;
  if (options.planner == PlannerKind::kPattern) {
    visit = pattern_points(options);
    timer.done("pattern");
  } else if (options.planner == PlannerKind::kRandom) {
    std::vector<std::int32_t> candidates =
        random_selection(raw.num_columns(), plan.start_candidate, options.count, options.seed);
    timer.done("random selection");
    visit = selected_points(raw, std::move(candidates), plan.start_candidate);
  } else {
    visit = selected_points(raw, optimized_selection(total, interrupt, plan, timer),
                            plan.start_candidate);
  }
  plan_path(visit, interrupt, plan, timer);
  plan.seconds = total.elapsed();
  return plan;
}

}  // namespace osvp
