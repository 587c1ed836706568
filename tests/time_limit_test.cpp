// Time limits and Ctrl-C: every back end and the beta search return within their limit plus 10 %
// (plus 50 ms) with a checked solution or an honest "unknown", a valid bound and never a false
// "optimal"; `osvp plan` and `osvp study` interrupted by SIGINT exit 130 and leave no file.
//
// The instances take far longer than the limits: rail507 (63009 columns; CBC spends seconds in
// its set-up and Ipopt in its first factorization before either looks at a clock) and a view
// planning stand-in at alpha 10. The wall time is measured around the call itself, in process,
// so process start-up and instance reading do not count.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "analysis/plan/beta_search.hpp"
#include "analysis/plan/planner.hpp"
#include "analysis/verification/checked_solve.hpp"
#include "analysis/verification/checker.hpp"
#include "formulations/formulation.hpp"
#include "instances/base/deadline.hpp"
#include "instances/formats/instance_io.hpp"
#include "solvers/backend.hpp"
#include "solvers/branch_and_bound.hpp"
#include "solvers/solve_in_child.hpp"
#include "tests/synthetic_view_planning.hpp"
#include "tests/test_support.hpp"

extern char** environ;

namespace osvp {
namespace {

// The rule: the limit plus 10% plus 50 ms. Under AddressSanitizer the work around a
// back end's own clock (formulating, presolving and checking a probe) runs several times slower,
// so the fixed part grows; the proportional part, what the back ends control, stays 10%.
#ifdef OSVP_SANITIZED
constexpr double kFixedAllowance = 0.5;
constexpr double kSlowdown = 4;
#else
constexpr double kFixedAllowance = 0.05;
constexpr double kSlowdown = 1;
#endif

double allowed(double limit) {
  return limit * 1.1 + kFixedAllowance;
}

const Instance& rail507() {
  static const Instance model =
      formulate(read_instance(testing::data_path("benchmarks/orlib/rail507.txt")), {}).model;
  return model;
}
constexpr double kRail507Optimum = 174;

// A result at a time limit: a checked solution or "unknown", a valid bound, no false proof.
void expect_honest(const Instance& model, const Solution& s, double optimum) {
  EXPECT_NE(s.status, SolveStatus::kInfeasible) << s.message;
  if (s.status == SolveStatus::kOptimal) {
    EXPECT_EQ(s.objective, optimum) << "a false optimal";
  }
  if (has_solution(s.status)) {
    const Verdict v = check_solution(model, s);
    EXPECT_TRUE(v.ok) << v.problem;
    EXPECT_GE(s.objective, optimum);
  }
  EXPECT_TRUE(std::isfinite(s.lower_bound)) << s.lower_bound;
  EXPECT_GE(s.lower_bound, 0);
  EXPECT_LE(s.lower_bound, optimum + 1e-6);
}

class BackendTimeLimit : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendTimeLimit, ReturnsWithinTheLimitWithAnHonestResult) {
  const Instance& model = rail507();
  auto backend = make_backend(GetParam());
  SolverOptions options;
  options.time_limit_seconds = 0.5;
  const Deadline clock;
  const Solution s = backend->solve(model, options);
  const double seconds = clock.elapsed();
  EXPECT_LE(seconds, allowed(options.time_limit_seconds)) << s.message;
  expect_honest(model, s, kRail507Optimum);
}

// Ctrl-C during a solve: the flag is set from another thread; the back end returns as promptly
// as at its time limit.
TEST_P(BackendTimeLimit, ReturnsPromptlyWhenInterrupted) {
  const Instance& model = rail507();
  auto backend = make_backend(GetParam());
  std::atomic<bool> interrupt{false};
  SolverOptions options;
  options.time_limit_seconds = 60;
  options.interrupt = &interrupt;
  std::thread presser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    interrupt.store(true);
  });
  const Deadline clock;
  const Solution s = backend->solve(model, options);
  const double seconds = clock.elapsed();
  presser.join();
  EXPECT_LE(seconds, allowed(0.4)) << s.message;
  expect_honest(model, s, kRail507Optimum);
}

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (const auto& b : available_backends()) names.push_back(b.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, BackendTimeLimit, ::testing::ValuesIn(backend_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

// The default path of `osvp solve`: presolve plus the back end, one limit for both.
TEST(TimeLimit, PresolvedSolveStaysWithinTheLimit) {
  const Instance& model = rail507();
  for (const std::string name : {"exact", "cbc"}) {
    auto backend = make_backend(name);
    SolverOptions options;
    options.time_limit_seconds = 1.0;
    const Deadline clock;
    const PresolvedSolve r = solve_with_presolve_checked(*backend, model, options);
    EXPECT_LE(clock.elapsed(), allowed(1.0) + 0.1) << name << ": the checker's time is extra";
    expect_honest(model, r.solution, kRail507Optimum);
  }
}

Instance hard_view_instance() {
  testing::StandInSpec spec;
  spec.views = 144;
  spec.points = 3000;
  spec.alpha = 4;
  return testing::view_planning_stand_in(spec);
}

// The beta search: the total limit covers every probe and the final solve.
TEST(TimeLimit, BetaSearchHonoursItsTotalLimit) {
  const Instance raw = hard_view_instance();
  FormulationOptions f;
  f.alpha = 4;
  f.start_view = ColumnIndex(0);
  for (const std::string name : {"exact", "cbc", "lp-ipopt", "local-search"}) {
    for (const BetaSearchMode mode :
         {BetaSearchMode::kPaperGrid, BetaSearchMode::kExactBreakpoints}) {
      auto backend = make_backend(name);
      SolverOptions options;
      options.time_limit_seconds = 0.6;
      BetaSearchOptions search;
      search.mode = mode;
      search.optimal_probes = true;
      search.total_time_limit_seconds = 1.0;
      const Deadline clock;
      const BetaSearchResult r = search_beta(raw, f, *backend, options, search);
      const double seconds = clock.elapsed();
      EXPECT_LE(seconds, allowed(1.0)) << name << " " << beta_search_mode_name(mode);
      // The limit is what ended the search: a probe ran out of time, or the total did.
      EXPECT_FALSE(r.decided) << name << ": the instance is too easy to test a limit";
      if (r.found) {
        EXPECT_NE(r.note.find("may not be the largest"), std::string::npos) << r.note;
      } else {
        EXPECT_NE(r.note.find("none proved infeasible"), std::string::npos) << r.note;
      }
      for (const auto& p : r.probes) EXPECT_LE(p.seconds, allowed(0.6) + 0.1) << name;
      if (r.found) {
        const Verdict v = check_solution(r.model.model, r.solution);
        EXPECT_TRUE(v.ok) << v.problem;
        EXPECT_LE(r.solution.lower_bound, r.solution.objective + 1e-9);
      }
    }
  }
}

// An interrupt while the carry order's back end and its speculative final solve run on two
// threads stops both promptly; the result says what was not proved.
TEST(TimeLimit, BetaSearchStopsBothThreadsWhenInterrupted) {
  const Instance raw = hard_view_instance();
  FormulationOptions f;
  f.alpha = 4;
  f.start_view = ColumnIndex(0);
  BranchAndBoundBackend exact;
  std::atomic<bool> interrupt{false};
  SolverOptions options;
  options.interrupt = &interrupt;
  BetaSearchOptions search;
  search.optimal_probes = false;
  search.speculative_final = true;
  search.heuristic_moves = 100;  // short checks: the back end starts well before the interrupt
  std::thread presser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    interrupt.store(true);
  });
  const Deadline clock;
  const BetaSearchResult r = search_beta(raw, f, exact, options, search);
  const double seconds = clock.elapsed();
  presser.join();
  EXPECT_LE(seconds, allowed(1.0));
  // Interrupted in a probe (undecided) or in the final optimum (not proved optimal).
  EXPECT_TRUE(!r.decided || r.solution.status != SolveStatus::kOptimal)
      << "the instance is too easy to test an interrupt";
  // The heuristic checks found a feasible beta before the interrupt, so the back end's probe
  // had a speculative final solve beside it (the decision is the decider's, the default).
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.decider_probes(), 1);
  const Verdict v = check_solution(r.model.model, r.solution);
  EXPECT_TRUE(v.ok) << v.problem;
}

// `osvp plan --time-limit`: every solve of the plan's beta search stays within the per-solve
// limit (the probe's time includes presolve and the checker, hence the extra 0.1 s).
TEST(TimeLimit, PlanHonoursThePerSolveLimit) {
  for (const std::string solver : {"exact", "cbc"}) {
    PlanOptions o;
    o.mesh = "builtin:default";
    o.grid = 30;
    o.alpha = 8;
    o.solver = solver;
    o.optimal_probes = true;
    // Long enough for the easy probe at beta 0 to find a plan, also when slowed by sanitizers
    // beside another test (0.3 s x 4 was not, once in a parallel sanitizer run).
    o.time_limit_seconds = 0.6 * kSlowdown;
    const PlanResult plan = run_plan(o);
    ASSERT_TRUE(plan.search.has_value());
    for (const auto& p : plan.search->probes)
      EXPECT_LE(p.seconds, allowed(o.time_limit_seconds) + 0.1) << solver << " beta " << p.beta;
    const Verdict v = check_solution(plan.model->model, *plan.solution);
    EXPECT_TRUE(v.ok) << v.problem;
  }
}

// --- The child process behind CBC and Ipopt ----------------------------------------------------

TEST(ChildProcess, ReturnsTheResultOrIsKilledAtTheDeadline) {
  const ChildOutcome done = run_in_child([] { return std::string("result"); }, Deadline(5), 0.03);
  EXPECT_EQ(done.kind, ChildOutcome::Kind::kFinished);
  EXPECT_EQ(done.bytes, "result");
  const ChildOutcome slow = run_in_child(
      [] {
        std::this_thread::sleep_for(std::chrono::seconds(30));
        return std::string("late");
      },
      Deadline(0.2), 0.03);
  EXPECT_EQ(slow.kind, ChildOutcome::Kind::kTimedOut);
  EXPECT_TRUE(slow.bytes.empty());
  EXPECT_LE(slow.seconds, allowed(0.2));
  const ChildOutcome crash = run_in_child(
      []() -> std::string {
        std::abort();
        return {};
      },
      Deadline(5), 0.03);
  EXPECT_EQ(crash.kind, ChildOutcome::Kind::kFailed);
  EXPECT_NE(crash.message.find("killed by signal 6"), std::string::npos) << crash.message;
}

TEST(ChildProcess, SolutionsCrossThePipeUnchanged) {
  Solution s;
  s.columns = {ColumnIndex(3), ColumnIndex(7)};
  s.objective = 12.5;
  s.status = SolveStatus::kFeasible;
  s.lower_bound = 11.25;
  s.backend = "cbc";
  s.seconds = 0.75;
  s.seed = 42;
  s.message = "time limit reached";
  s.options = {{"threads", "1"}};
  s.statistics = {{"nodes", 17}, {"lp_iterations", 1234}};
  const Solution t = decode_solution(encode_solution(s));
  EXPECT_EQ(t.columns, s.columns);
  EXPECT_EQ(t.objective, s.objective);
  EXPECT_EQ(t.status, s.status);
  EXPECT_EQ(t.lower_bound, s.lower_bound);
  EXPECT_EQ(t.backend, s.backend);
  EXPECT_EQ(t.seconds, s.seconds);
  EXPECT_EQ(t.seed, s.seed);
  EXPECT_EQ(t.message, s.message);
  EXPECT_EQ(t.options, s.options);
  EXPECT_EQ(t.statistics, s.statistics);
  const std::string bytes = encode_solution(s);
  EXPECT_THROW(decode_solution(bytes.substr(0, bytes.size() - 3)), std::runtime_error);
}

// --- Ctrl-C on the command line ---------------------------------------------------------------

pid_t start_osvp(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv_strings = {testing::osvp_binary()};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits up to `seconds` for the child; kills it (and fails) if it hangs. Returns its exit code.
int wait_exit_code(pid_t pid, double seconds) {
  const Deadline clock(seconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (clock.expired()) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      ADD_FAILURE() << "osvp did not exit within " << seconds << " s of SIGINT";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (WIFSIGNALED(status)) {
    ADD_FAILURE() << "osvp was killed by signal " << WTERMSIG(status);
    return -1;
  }
  return WEXITSTATUS(status);
}

// Nothing but the log in the folder: no output, no temporary file or folder.
void expect_only_log(const std::string& folder) {
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder))
    EXPECT_EQ(e.path().filename().string(), "log.txt") << e.path();
}

// No process is left whose command line names the folder (run processes of a study, CBC or
// Ipopt children: forks keep the parent's command line). Killed children may take a moment.
void expect_no_process_left(const std::string& folder) {
  std::vector<std::string> left;
  for (int attempt = 0; attempt < 100; ++attempt) {
    left.clear();
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
      const std::string pid = e.path().filename().string();
      if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream in(e.path() / "cmdline", std::ios::binary);
      const std::string cmdline((std::istreambuf_iterator<char>(in)), {});
      if (cmdline.find(folder) != std::string::npos) left.push_back(pid);
    }
    if (left.empty()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << left.size() << " processes left, the first pid " << left.front();
}

void interrupt_twice(pid_t pid, int first_ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(first_ms));
  kill(pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  kill(pid, SIGINT);  // a second Ctrl-C must neither hang nor crash
}

struct InterruptCase {
  const char* name;
  std::vector<std::string> args;  // {D}: the folder
  int first_ms;                   // when the first SIGINT is sent
  double exit_within_s = 10;      // after the second SIGINT
};

class CtrlC : public ::testing::TestWithParam<InterruptCase> {};

TEST_P(CtrlC, ExitsWith130AndWritesNothing) {
  testing::TempDir dir;
  std::vector<std::string> args = GetParam().args;
  for (auto& a : args)
    if (auto p = a.find("{D}"); p != std::string::npos) a.replace(p, 3, dir.path());
  const std::string log = dir.file("log.txt");
  const pid_t pid = start_osvp(args, log);
  ASSERT_GT(pid, 0);
  interrupt_twice(pid, GetParam().first_ms);
  EXPECT_EQ(wait_exit_code(pid, GetParam().exit_within_s), 130) << testing::read_text(log);
  EXPECT_NE(testing::read_text(log).find("interrupted"), std::string::npos)
      << testing::read_text(log);
  expect_only_log(dir.path());
  expect_no_process_left(dir.path());
}

void PrintTo(const InterruptCase& c, std::ostream* os) {
  *os << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Commands, CtrlC,
    ::testing::Values(
        // The plan spends ~1.6 s in visibility at grid 100 (0.4 s at 50), then the local
        // search runs every probe of the beta search to its 5 s limit; CBC's probes run in a
        // child process. The first SIGINT comes late enough for osvp to have started (before
        // main installs its handler, SIGINT just kills the process).
        // Visibility looks at the flag before every view (~10-20 ms each at grid 100).
        InterruptCase{
            "plan_during_visibility", {"plan", "--grid", "100", "-o", "{D}/plan"}, 800, 1.0},
        InterruptCase{"plan_during_search",
                      {"plan", "--solver", "local-search", "--time-limit", "5", "--move-budget",
                       "1000000000", "-o", "{D}/plan"},  // every probe runs to its limit
                      1500},
        InterruptCase{"plan_during_cbc",
                      {"plan", "--solver", "cbc", "--optimal-probes", "--time-limit", "20", "-o",
                       "{D}/plan"},  // about 7 s of CBC probes after 0.1 s of visibility
                      2200},
        InterruptCase{"study",
                      {"study", "--objects", "builtin:default", "builtin:cup", "--alphas", "3-8",
                       "--solvers", "local-search", "--time-limit", "5", "-o", "{D}/study.csv"},
                      1500},
        // Two run processes, one of them inside CBC's child process at the interrupt.
        InterruptCase{"study_in_processes_with_cbc",
                      {"study", "--objects", "builtin:default", "builtin:cup", "--alphas", "5-8",
                       "--solvers", "cbc,local-search", "--optimal-probes", "--time-limit", "20",
                       "--jobs", "2", "-o", "{D}/study.csv"},
                      2200}),
    [](const ::testing::TestParamInfo<InterruptCase>& info) {
      return std::string(info.param.name);
    });

}  // namespace
}  // namespace osvp
