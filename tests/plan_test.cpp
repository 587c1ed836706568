// `osvp plan`: the main job end to end, its outputs agreeing with each other, and the baselines.
#include <gtest/gtest.h>

#include <filesystem>

#include "analysis/plan/plan_outputs.hpp"
#include "analysis/plan/planner.hpp"
#include "analysis/verification/checker.hpp"
#include "analysis/verification/solution_file.hpp"
#include "instances/base/error.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::TempDir;

nlohmann::json read_json(const std::string& path) {
  return parse_json_text(testing::read_text(path), path);
}

TEST(Plan, ReadmeMainJobWritesConsistentOutputs) {
  TempDir dir;
  const std::string out = dir.file("mug");
  // Exactly the README's main job (with an explicit output directory).
  const auto r = testing::run_osvp("plan --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("movement"), std::string::npos) << r.out;
  for (const char* f :
       {"plan.json", "transforms.json", "views.ply", "path.ply", "prior.bt", "plan.svg"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  const auto plan = read_json(out + "/plan.json");
  const auto transforms = read_json(out + "/transforms.json");
  ASSERT_EQ(plan["format"], "osvp-plan");
  const auto& views = plan["views"];
  const auto& frames = transforms["frames"];
  ASSERT_GE(views.size(), 6u);
  ASSERT_EQ(views.size(), frames.size());
  double legs = 0;
  for (std::size_t k = 0; k < views.size(); ++k) {
    EXPECT_EQ(frames[k]["osvp_order"], k);
    EXPECT_EQ(frames[k]["osvp_view"], views[k]["candidate"]);
    // transforms.json is the OpenGL convention: same position, y and z axes flipped.
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(frames[k]["transform_matrix"][i][3].get<double>(),
                       views[k]["position"][i].get<double>());
      EXPECT_DOUBLE_EQ(frames[k]["transform_matrix"][i][0].get<double>(),
                       views[k]["camera_to_world"][i][0].get<double>());
      EXPECT_DOUBLE_EQ(frames[k]["transform_matrix"][i][1].get<double>(),
                       -views[k]["camera_to_world"][i][1].get<double>());
      EXPECT_DOUBLE_EQ(frames[k]["transform_matrix"][i][2].get<double>(),
                       -views[k]["camera_to_world"][i][2].get<double>());
    }
    legs += views[k]["leg_cost"].get<double>();
  }
  EXPECT_NEAR(legs, plan["movement_cost"].get<double>(), 1e-9);
  EXPECT_NEAR(plan["movement_cost_m"].get<double>(), 0.1 * plan["movement_cost"].get<double>(),
              1e-12);
  EXPECT_EQ(views[0]["candidate"], plan["start_view"]);
  EXPECT_EQ(plan["solver"]["status"], "optimal");
  EXPECT_EQ(plan["solver"]["columns"].size(), views.size());
  EXPECT_EQ(plan["parameters"]["alpha"], 6);
  EXPECT_TRUE(plan["path"]["optimal"].get<bool>());
  EXPECT_TRUE(plan.contains("versions"));
  EXPECT_EQ(transforms["camera_model"], "OPENCV");
  EXPECT_DOUBLE_EQ(transforms["fl_x"].get<double>(), 610.4045);
}

PlanOptions small_plan() {
  PlanOptions o;
  o.views = "60";
  o.grid = 30;
  o.alpha = 3;
  return o;
}

TEST(Plan, SelectionIsFeasibleAtTheSearchedBetaAndStartsAtTheNearestCandidate) {
  const PlanResult plan = run_plan(small_plan());
  ASSERT_TRUE(plan.solution.has_value());
  EXPECT_TRUE(check_solution(plan.model->model, *plan.solution).ok);
  EXPECT_EQ(plan.views.front().candidate, plan.start_candidate);
  double best = 1e300;
  std::int32_t nearest = -1;
  for (std::int32_t j = 0; j < plan.built.instance.num_columns(); ++j) {
    const double d = (plan.built.instance.view_positions[static_cast<std::size_t>(j)] -
                      plan.options.initial_view)
                         .norm();
    if (d < best) best = d, nearest = j;
  }
  EXPECT_EQ(plan.start_candidate, nearest);
  ASSERT_TRUE(plan.search.has_value());
  EXPECT_TRUE(plan.search->decided);
  // Each view is visited once.
  std::vector<std::int32_t> visited;
  for (const auto& v : plan.views) visited.push_back(v.candidate);
  std::sort(visited.begin(), visited.end());
  EXPECT_EQ(std::adjacent_find(visited.begin(), visited.end()), visited.end());
}

TEST(Plan, FeasibilityProbesGiveThePaperResult) {
  PlanOptions fast = small_plan();
  PlanOptions paper = small_plan();
  paper.optimal_probes = true;
  const PlanResult a = run_plan(fast), b = run_plan(paper);
  EXPECT_EQ(a.beta, b.beta);
  EXPECT_EQ(a.solution->objective, b.solution->objective);
}

TEST(Plan, DeterministicOutputs) {
  const PlanResult a = run_plan(small_plan()), b = run_plan(small_plan());
  ASSERT_EQ(a.views.size(), b.views.size());
  for (std::size_t k = 0; k < a.views.size(); ++k)
    EXPECT_EQ(a.views[k].candidate, b.views[k].candidate);
  EXPECT_EQ(a.movement_cost(), b.movement_cost());
  EXPECT_EQ(views_ply(a), views_ply(b));
  EXPECT_EQ(path_ply(a), path_ply(b));
}

TEST(Plan, RandomAndPatternBaselines) {
  PlanOptions random = small_plan();
  random.planner = PlannerKind::kRandom;
  random.count = 9;
  const PlanResult r = run_plan(random);
  EXPECT_EQ(r.views.size(), 9u);
  EXPECT_EQ(r.views.front().candidate, r.start_candidate);
  random.seed = 2;
  const PlanResult r2 = run_plan(random);
  bool differs = false;
  for (std::size_t k = 0; k < r.views.size(); ++k)
    differs |= r.views[k].candidate != r2.views[k].candidate;
  EXPECT_TRUE(differs) << "another seed, another random selection";

  PlanOptions pattern = small_plan();
  pattern.planner = PlannerKind::kPattern;
  pattern.count = 5;
  testing::TempDir dir;
  pattern.pattern_file = testing::write_tammes_file(5, dir.path());
  const PlanResult p = run_plan(pattern);
  ASSERT_EQ(p.views.size(), 5u);
  for (const auto& v : p.views) EXPECT_NEAR(v.position.norm(), 3.0, 1e-5);
  EXPECT_EQ(p.views.front().candidate, -1);
}

TEST(Plan, FrameRotationPutsGltfUpOnZAndTheFrontTowardsTheInitialView) {
  const Eigen::Vector3d initial(0, 3, 1);
  const Eigen::Matrix3d r = frame_rotation("+y", "+z", initial);
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_THROW(frame_rotation("+q", "", initial), InputError);
  EXPECT_THROW(frame_rotation("+y", "+y", initial), InputError);
}

TEST(Plan, ImpossibleParameters) {
  PlanOptions o = small_plan();
  o.alpha = 0;
  EXPECT_THROW(run_plan(o), InputError);
  o = small_plan();
  o.initial_view = Eigen::Vector3d(0, 0, -3);
  EXPECT_THROW(run_plan(o), InputError);
  o = small_plan();
  o.planner = PlannerKind::kRandom;
  o.count = 500;
  EXPECT_THROW(run_plan(o), InputError);
}

}  // namespace
}  // namespace osvp
