// Running a study: the runs of the grid (or of one shard), one row each, `jobs` at a time.
//
// Every run is independent (its own back end, its own plan), so with jobs > 1 each run is a
// process of its own, forked from the study's single thread, and the rows are put back into
// grid order: the same study gives the same CSV bytes whatever the completion order, except
// for the time columns (and results a time limit decided).
//
// Why processes, not threads: CBC and Ipopt run in a child process of their own to honour a
// hard time limit (instances/base/child_process.hpp), and a fork from a multi-threaded process
// copies whatever lock another thread held at that moment (the allocator's, a stdio stream's) into
// a child that can then never take it: measured, a parallel study with CBC hung in the
// AddressSanitizer build, its CBC child waiting forever on the allocator lock of the other
// thread. A run process is single-threaded, so its own forks are safe. It also isolates the
// libraries that are not safe to run twice at once in one process (CBC, coin-or/Cbc#332;
// Ipopt with MUMPS, coin-or/Ipopt#733), so runs of every back end go side by side, and a run's
// memory is returned when it ends. The cost is a fork per run: measured, 20 greedy runs on
// scp41 take 0.06 s with two run processes (0.07 s in-process), a few milliseconds per run at
// most, beside runs of tenths of seconds and more.
//
// Scheduling: the first run in grid order that can start. A matched baseline can start when
// its ours run is done (ours runs come first in each group, so they are taken first).
//
// A run's own failure (no feasible plan, a demand above a row's length) is its row: status
// "failed" with the message. A checker rejection is a row with status "check-failed" (a bug,
// reported by the command's exit code). Ctrl-C stops every run promptly (run processes and
// their children are killed) and throws Interrupted; an internal error, or a run process that
// dies, stops the study and is rethrown. Neither leaves any row behind.
#pragma once

#include <memory>

#include "instances/mesh/triangle_mesh.hpp"
#include "instances/voxels/surface_voxels.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/study/csv.hpp"
#include "analysis/study/study_schema.hpp"
#include "analysis/study/study_spec.hpp"
#include "instances/instance.hpp"

namespace osvp {

// An object made ready once for all its runs: instance files are read (and shared by the
// runs), meshes are loaded once to report a bad file before any run starts.
struct LoadedObject {
  std::string name;  // the instance's name
  bool has_geometry = true;
  std::shared_ptr<const TriangleMesh> prior;  // meshes with a degradation: what is planned on
  std::shared_ptr<const SurfaceVoxels> truth_voxels;  // meshes: the true surface, in the plan frame
  std::shared_ptr<const TriangleMesh> truth;  // meshes with image metrics: the raw true mesh
  std::optional<Instance> raw;                // instance objects
  double read_seconds = 0;
};

// Throws InputError for an object that cannot be read; also fills the view cache (Tammes).
std::vector<LoadedObject> load_study_objects(const StudySpec& spec);

// One run. `matched_views` is the view count of a matched baseline's ours run (nullopt when it
// has no plan). Throws Interrupted; other failures are the outcome's status.
RunOutcome run_study_run(const StudySpec& spec, const StudyRun& run, const LoadedObject& object,
                         std::optional<std::int32_t> matched_views,
                         const std::atomic<bool>* interrupt);

// Reported after every finished run (from the study's thread).
struct RunReport {
  std::int64_t done = 0;   // runs finished so far
  std::int64_t total = 0;  // runs to do (in this shard)
  const StudyRun* run = nullptr;
  std::string object, status, summary;  // one-line description of the result
  double seconds = 0;
};

struct StudyRunOptions {
  int jobs = 1;
  std::optional<Shard> shard;
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(std::int64_t runs)> on_start;  // before the first run, with the run count
  std::function<void(const RunReport&)> on_run_done;
};

struct StudyResult {
  CsvRecord header;
  std::vector<CsvRecord> rows;  // in grid order
  std::int64_t runs_in_study = 0;
  std::int64_t failed = 0;          // status failed or skipped
  std::int64_t check_failures = 0;  // status check-failed
};

StudyResult run_study(const StudySpec& spec, const StudyRunOptions& options);

}  // namespace osvp
