// The bad-input catalogue: malformed meshes, instances, solutions, study files, flags and output
// paths, each run through the `osvp` binary. Every case must end with exactly one stderr line
// (the whole line is compared, so a vague or changed message fails the test), its documented
// exit code (docs/cli.md), and no output: neither the destination nor any temporary file beside
// it (".NAME.tmp.PID...") may exist afterwards.
//
// The inputs are tiny files written into a fresh folder ({D} in the command and the message);
// {S} is the shared benchmark folder, {T} the repository's tests/data, {P} the flags of a small
// plan (coarse grid, few views) so a case that wrongly succeeds still ends quickly.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::TempDir;

struct CatalogueCase {
  const char* name;
  const char* args;     // osvp arguments
  int exit_code;        // docs/cli.md
  const char* message;  // the whole stderr line, without the trailing newline
  const char* output;   // path that must not exist afterwards ("" when none applies)
};

void PrintTo(const CatalogueCase& c, std::ostream* os) {
  *os << c.name;
}

// The fixture files, small enough to read at a glance.
void write_inputs(const TempDir& d) {
  using testing::write_text;
  // Instances.
  write_text(d.file("empty.txt"), "");
  write_text(d.file("truncated.txt"), "2 3\n1 1 1\n2 1");
  write_text(d.file("huge.txt"), "1000000000000 5\n1 1 1 1 1\n");
  write_text(d.file("negative.txt"), "-3 5\n");
  write_text(d.file("magic.osvp"), "osvp-instanse 1\nname t\n");
  write_text(d.file("range.osvp"),
             "osvp-instance 1\nname t\nrows 1\ncolumns 2\nnonzeros 1\ncoverage\n1 5\nend\n");
  write_text(d.file("nan.osvp"),
             "osvp-instance 1\nname t\nrows 1\ncolumns 1\nnonzeros 1\nview_positions\n0 nan 0\n"
             "coverage\n1 0\nend\n");
  write_text(d.file("huge_nonzeros.osvp"),
             "osvp-instance 1\nname t\nrows 1\ncolumns 1\nnonzeros 1000000000000\n");
  write_text(d.file("rail9.txt"), "1000000000000 3\n");
  write_text(d.file("data.9"), "9 1000000000000\n1 2 3\n");
  write_text(d.file("huge.mtx"),
             "%%MatrixMarket matrix coordinate pattern general\n3 3 1000000000000\n1 1\n");
  write_text(d.file("banner.mtx"),
             "%%MatrixMarket tensor coordinate pattern general\n2 2 1\n1 1\n");
  // Meshes.
  write_text(d.file("empty.off"), "");
  write_text(d.file("nan.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n");
  write_text(d.file("inf.obj"), "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
  write_text(d.file("degenerate.obj"), "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  write_text(d.file("flat.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  write_text(d.file("huge.off"), "OFF\n1000000000 1000000000 0\n");
  write_text(d.file("face.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  write_text(d.file("short.ply"),
             "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
             "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
             "end_header\n0 0 0\n1 0 0\n");
  write_text(d.file("tetra.off"),
             "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  // Views.
  write_text(d.file("nan_views.txt"), "0 0 1\n0 nan 1\n1 0 0\n");
  write_text(d.file("zero_views.txt"), "0 0 1\n0 0 0\n1 0 0\n");
  // Solutions.
  write_text(d.file("empty.json"), "");
  write_text(d.file("format.json"), "{\"format\": \"something-else\", \"status\": \"optimal\"}\n");
  write_text(d.file("negative.json"),
             "{\"format\": \"osvp-solution\", \"status\": \"feasible\", \"objective\": 1,\n"
             " \"columns\": [-1]}\n");
  write_text(d.file("beyond.json"),
             "{\"format\": \"osvp-solution\", \"status\": \"feasible\", \"objective\": 1,\n"
             " \"columns\": [999]}\n");
  write_text(d.file("overflow.json"),
             "{\"format\": \"osvp-solution\", \"status\": \"feasible\", \"objective\": 1e400}\n");
  // Study files.
  write_text(d.file("unknown_key.json"),
             "{\n  \"objects\": \"builtin:sphere\",\n  \"colour\": 3\n}\n");
  write_text(d.file("broken.json"), "{\n  \"objects\": [\"builtin:sphere\",\n");
  // Plans for osvp evaluate: one frame at (0, 0, 3) looking down (transforms.json only), and
  // the same with a plan.json naming a candidate view file that is not there.
  const std::string transforms =
      "{\"w\": 64, \"h\": 48, \"fl_x\": 60, \"fl_y\": 60, \"cx\": 32, \"cy\": 24,\n"
      " \"frames\": [{\"file_path\": \"images/view_000.png\",\n"
      "   \"transform_matrix\": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 3], [0, 0, 0, 1]]}]}\n";
  std::filesystem::create_directories(d.file("evalplan"));
  write_text(d.file("evalplan/transforms.json"), transforms);
  std::filesystem::create_directories(d.file("lost"));
  write_text(d.file("lost/transforms.json"), transforms);
  write_text(d.file("lost/plan.json"),
             "{\"parameters\": {\"views\": \"gone.txt\", \"view_radius\": 3}}\n");
  std::filesystem::create_directories(d.file("mine"));
  write_text(d.file("mine/notes.txt"), "a user's file\n");
  write_text(d.file("noframes.json"), "{\"w\": 64, \"h\": 48, \"fl_x\": 60, \"fl_y\": 60, "
             "\"cx\": 32, \"cy\": 24, \"frames\": []}\n");
  // An output path whose parent is a regular file.
  write_text(d.file("file"), "not a folder\n");
}

std::string expand(std::string s, const TempDir& d) {
  const std::pair<const char*, std::string> keys[] = {
      {"{D}", d.path()},
      {"{S}", testing::shared_path("benchmarks")},
      {"{T}", testing::source_path("tests/data")},
      {"{P}", "--grid 8 --views 20 --time-limit 5"}};
  for (const auto& [key, value] : keys)
    for (auto p = s.find(key); p != std::string::npos; p = s.find(key, p + value.size()))
      s.replace(p, std::string(key).size(), value);
  return s;
}

// Temporary files and folders of instances/base/atomic_file.cpp: ".NAME.tmp.PID.N".
void expect_no_temporaries(const std::string& folder) {
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
       it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    EXPECT_EQ(it->path().filename().string().find(".tmp."), std::string::npos) << it->path();
}

class BadInputCatalogue : public ::testing::TestWithParam<CatalogueCase> {};

TEST_P(BadInputCatalogue, OneLineExitCodeAndNoOutput) {
  const CatalogueCase& c = GetParam();
  TempDir dir;
  write_inputs(dir);
  const auto r = testing::run_osvp(expand(c.args, dir));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.out << r.err;
  EXPECT_EQ(r.err, expand(c.message, dir) + "\n");
  if (*c.output != '\0') {
    EXPECT_FALSE(std::filesystem::exists(expand(c.output, dir)));
  }
  expect_no_temporaries(dir.path());
}

// clang-format off
const CatalogueCase kCases[] = {
    // Instances (osvp solve / convert).
    {"instance_missing", "solve {D}/nope.txt --out {D}/out.json", 1,
     "osvp: error: {D}/nope.txt: no such file", "{D}/out.json"},
    {"instance_empty", "solve {D}/empty.txt --out {D}/out.json", 1,
     "osvp: error: {D}/empty.txt: file is empty", "{D}/out.json"},
    {"instance_truncated", "solve {D}/truncated.txt --out {D}/out.json", 1,
     "osvp: error: {D}/truncated.txt:3: unexpected end of file while reading column index (truncated file?)", "{D}/out.json"},
    {"instance_wrong_magic", "solve {D}/magic.osvp --out {D}/out.json", 1,
     "osvp: error: {D}/magic.osvp:1: expected 'osvp-instance', found 'osvp-instanse'", "{D}/out.json"},
    {"instance_negative_count", "convert {D}/negative.txt {D}/out.osvp", 1,
     "osvp: error: {D}/negative.txt:1: negative rows -3", "{D}/out.osvp"},
    {"instance_huge_rows", "convert {D}/huge.txt {D}/out.osvp", 1,
     "osvp: error: {D}/huge.txt:1: header claims 1000000000000 rows, more than the rest of the file (13 bytes) can hold",
     "{D}/out.osvp"},
    {"native_index_out_of_range", "solve {D}/range.osvp --out {D}/out.json", 1,
     "osvp: error: {D}/range.osvp:7: column index 5 is out of range [0, 1]", "{D}/out.json"},
    {"native_nan_position", "solve {D}/nan.osvp --out {D}/out.json", 1,
     "osvp: error: {D}/nan.osvp:7: expected a finite number for view position, found 'nan'", "{D}/out.json"},
    {"native_huge_nonzeros", "convert {D}/huge_nonzeros.osvp {D}/out.txt", 1,
     "osvp: error: {D}/huge_nonzeros.osvp:5: header claims 1000000000000 nonzeros, more than the rest of the file (1 bytes) can hold", "{D}/out.txt"},
    {"rail_huge_rows", "convert {D}/rail9.txt {D}/out.osvp", 1,
     "osvp: error: {D}/rail9.txt:1: header claims 1000000000000 rows, more than the rest of the file (3 bytes) can hold", "{D}/out.osvp"},
    {"steiner_huge_rows", "convert {D}/data.9 {D}/out.osvp", 1,
     "osvp: error: {D}/data.9:1: header claims 1000000000000 rows, more than the rest of the file (7 bytes) can hold", "{D}/out.osvp"},
    {"mtx_huge_nonzeros", "convert {D}/huge.mtx {D}/out.osvp", 1,
     "osvp: error: {D}/huge.mtx:2: header claims 1000000000000 nonzeros, more than the rest of the file (5 bytes) can hold", "{D}/out.osvp"},
    {"mtx_wrong_banner", "convert {D}/banner.mtx {D}/out.osvp", 1,
     "osvp: error: {D}/banner.mtx:1: a coverage matrix must be a sparse Matrix Market file (\"matrix coordinate\")", "{D}/out.osvp"},
    // Meshes (osvp plan, osvp instance).
    {"mesh_missing", "plan {D}/nope.ply {P} -o {D}/plan", 1,
     "osvp: error: {D}/nope.ply: no such file", "{D}/plan"},
    {"mesh_empty", "plan {D}/empty.off {P} -o {D}/plan", 1,
     "osvp: error: {D}/empty.off:1: OFF header: missing vertex and face counts", "{D}/plan"},
    {"mesh_nan_vertex", "plan {D}/nan.off {P} -o {D}/plan", 1,
     "osvp: error: {D}/nan.off: vertex 2 has a NaN or infinite coordinate", "{D}/plan"},
    {"mesh_infinite_vertex", "instance {D}/inf.obj -o {D}/out.osvp", 1,
     "osvp: error: {D}/inf.obj: vertex 2 has a NaN or infinite coordinate", "{D}/out.osvp"},
    {"mesh_no_triangles", "plan {D}/flat.off {P} -o {D}/plan", 1,
     "osvp: error: {D}/flat.off: cannot read mesh: OFF: There are no valid faces", "{D}/plan"},
    {"mesh_zero_area_triangles", "plan {D}/degenerate.obj {P} -o {D}/plan", 1,
     "osvp: error: {D}/degenerate.obj: the mesh has no triangle of positive area", "{D}/plan"},
    {"mesh_huge_counts", "plan {D}/huge.off {P} -o {D}/plan", 1,
     "osvp: error: {D}/huge.off:2: OFF header claims 1000000000 vertices and 1000000000 faces, but only 0 data lines follow (truncated file?)", "{D}/plan"},
    {"mesh_face_index_out_of_range", "plan {D}/face.off {P} -o {D}/plan", 1,
     "osvp: error: {D}/face.off:6: OFF face: vertex index '7' is not in [0, 3)", "{D}/plan"},
    {"mesh_truncated_ply", "instance {D}/short.ply -o {D}/out.osvp", 1,
     "osvp: error: {D}/short.ply:3: header claims 8 'vertex' elements, but only 2 data lines are left for them (truncated file?)", "{D}/out.osvp"},
    // Views.
    {"views_nan", "instance {D}/tetra.off --grid 8 --views {D}/nan_views.txt -o {D}/out.osvp", 1,
     "osvp: error: {D}/nan_views.txt:2: expected a finite number for a coordinate, found 'nan'", "{D}/out.osvp"},
    {"views_zero_vector", "instance {D}/tetra.off --grid 8 --views {D}/zero_views.txt -o {D}/out.osvp", 1,
     "osvp: error: {D}/zero_views.txt:2: direction has length 0.000000, expected 1 (tolerance 0.000100)", "{D}/out.osvp"},
    // Solutions (osvp verify).
    {"solution_empty", "verify {T}/small-multicover.osvp {D}/empty.json", 1,
     "osvp: error: {D}/empty.json: file is empty", ""},
    {"solution_wrong_format", "verify {T}/small-multicover.osvp {D}/format.json", 1,
     "osvp: error: {D}/format.json: not an osvp solution (missing \"format\": \"osvp-solution\")", ""},
    {"solution_negative_column", "verify {T}/small-multicover.osvp {D}/negative.json", 1,
     "osvp: error: {D}/negative.json: column index -1 is out of range", ""},
    {"solution_column_out_of_range", "verify {T}/small-multicover.osvp {D}/beyond.json", 5,
     "osvp: verify: {D}/beyond.json: the solution selects an infeasible set: column 999 is out of range [0, 6)", ""},
    {"solution_number_overflow", "verify {T}/small-multicover.osvp {D}/overflow.json", 1,
     "osvp: error: {D}/overflow.json: invalid JSON: number overflow parsing '1e400'", ""},
    // Study files.
    {"study_unknown_key", "study {D}/unknown_key.json -o {D}/out.csv", 1,
     "osvp: error: {D}/unknown_key.json:3: colour: unknown key (known: objects, alphas, beta_modes, solvers, planners, seeds, count, time_limit, total_time_limit, move_budget, views, grid, view_radius, object_radius, visibility, filter, filter_threshold, initial_view, presolve, optimal_probes, edge_model, obstacle_radius, pattern, instance_filter, instance_demands, evaluate, image_metrics, evaluate_test_views, evaluate_width, evaluate_height, evaluate_iterations, evaluate_grid)", "{D}/out.csv"},
    {"study_bad_image_metrics", "study --objects builtin:sphere --evaluate nerf -o {D}/out.csv", 1,
     "osvp: error: --evaluate: 'nerf' is not one of none, radiance-field", "{D}/out.csv"},
    {"study_broken_json", "study {D}/broken.json -o {D}/out.csv", 1,
     "osvp: error: {D}/broken.json:2: invalid JSON: parse error: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal", "{D}/out.csv"},
    {"study_huge_grid", "study --objects builtin:sphere --alphas 1-100000 --seeds 1-100000 -o {D}/out.csv", 1,
     "osvp: error: the study grid has 1e+10 runs (objects x alphas x beta modes x solvers x planners x seeds), more than the limit 10000000",
     "{D}/out.csv"},
    // Flags and parameters.
    {"alpha_above_view_count", "plan {D}/tetra.off --filter none --alpha 50 {P} -o {D}/plan", 1,
     "osvp: error: instance tetra: alpha 50 exceeds the number of columns that cover 66 kept rows (e.g. row 0, covered by 8), so the model would be infeasible; use the 'stated' row filter (--filter stated) to drop rows covered by fewer than alpha columns",
     "{D}/plan"},
    {"filter_keeps_nothing", "plan {D}/tetra.off {P} -o {D}/plan", 1,
     "osvp: error: the row filter keeps none of the 92 voxels (filter paper, threshold 20, 20 candidate views): nothing to cover; use more views or another --filter",
     "{D}/plan"},
    // An infeasible model is a complete answer, not a failure to write: --out still gets the
    // solution file with status "infeasible" (a claim `osvp verify` re-checks), so no output
    // path is asserted absent here; stdout has the summary, stderr the one line.
    {"infeasible_beta_solve", "solve {T}/small-multicover.osvp --beta 100 --out {D}/out.json", 4,
     "osvp: solve: {T}/small-multicover.osvp: infeasible (presolve proved the model infeasible: row 0 demands 2 of its 3 columns, but 2 are excluded by conflicts with forced columns, so at most 1 can be selected)",
     ""},
    {"infeasible_beta_plan", "plan {D}/tetra.off --filter none --alpha 3 --beta 50 {P} -o {D}/plan", 1,
     "osvp: error: no feasible plan at beta 50: proved infeasible", "{D}/plan"},
    {"nan_time_limit", "solve {T}/small-multicover.osvp --time-limit nan --out {D}/out.json", 1,
     "osvp: error: --time-limit must be positive", "{D}/out.json"},
    {"grid_too_small", "plan {D}/tetra.off --views 20 --grid 1 -o {D}/plan", 1,
     "osvp: error: --grid must be in [2, 1024], got 1", "{D}/plan"},
    {"negative_view_radius", "plan {D}/tetra.off --view-radius -2 {P} -o {D}/plan", 1,
     "osvp: error: --view-radius must be positive and finite, got -2", "{D}/plan"},
    {"nan_total_time_limit", "plan {D}/tetra.off --total-time-limit nan {P} -o {D}/plan", 1,
     "osvp: error: --total-time-limit must be positive", "{D}/plan"},
    // CLI11 alone would read "-1" as 2^64 - 1 (strtoull) and plan with that seed.
    {"negative_seed", "plan {D}/tetra.off --seed -1 {P} -o {D}/plan", 2,
     "osvp: error: --seed: must be a decimal integer from 0 to 18446744073709551615, not '-1' (see --help)", "{D}/plan"},
    {"zero_move_budget", "solve {T}/small-multicover.osvp --solver local-search --move-budget 0 --out {D}/out.json", 1,
     "osvp: error: --move-budget must be at least 1", "{D}/out.json"},
    // osvp evaluate.
    {"evaluate_plan_missing", "evaluate {D}/tetra.off {D}/none -o {D}/eval", 1,
     "osvp: error: {D}/none: cannot open: No such file or directory", "{D}/eval"},
    {"evaluate_mesh_missing", "evaluate {D}/nope.ply {D}/evalplan -o {D}/eval", 1,
     "osvp: error: {D}/nope.ply: no such file", "{D}/eval"},
    {"evaluate_mesh_nan_vertex", "evaluate {D}/nan.off {D}/evalplan -o {D}/eval", 1,
     "osvp: error: {D}/nan.off: vertex 2 has a NaN or infinite coordinate", "{D}/eval"},
    {"evaluate_plan_without_frames", "evaluate {D}/tetra.off {D}/noframes.json -o {D}/eval", 1,
     "osvp: error: {D}/noframes.json: \"frames\" is empty", "{D}/eval"},
    {"evaluate_candidate_file_missing", "evaluate {D}/tetra.off {D}/lost -o {D}/eval", 1,
     "osvp: error: {D}/lost/plan.json: parameters.views: the candidate view file 'gone.txt' is not found (the test views must avoid the candidates)", "{D}/eval"},
    {"evaluate_zero_width", "evaluate {D}/tetra.off {D}/evalplan --width 0 -o {D}/eval", 1,
     "osvp: error: --width and --height must be >= 1", "{D}/eval"},
    {"evaluate_zero_test_views", "evaluate {D}/tetra.off {D}/evalplan --test-views 0 -o {D}/eval", 1,
     "osvp: error: --test-views must be >= 1", "{D}/eval"},
    {"evaluate_negative_iterations", "evaluate {D}/tetra.off {D}/evalplan --iterations -5 -o {D}/eval", 1,
     "osvp: error: --iterations must be >= 0 (0: the default)", "{D}/eval"},
    {"evaluate_bad_seed", "evaluate {D}/tetra.off {D}/evalplan --seed x -o {D}/eval", 2,
     "osvp: error: --seed: must be a decimal integer from 0 to 18446744073709551615, not 'x' (see --help)", "{D}/eval"},
    {"evaluate_output_is_a_file", "evaluate {D}/tetra.off {D}/evalplan -o {D}/file", 1,
     "osvp: error: {D}/file: the output must be a directory; a file of that name exists", ""},
    {"evaluate_output_not_ours", "evaluate {D}/tetra.off {D}/evalplan --test-views 2 -o {D}/mine", 1,
     "osvp: error: {D}/mine: holds 'notes.txt', which osvp evaluate did not write: give an empty or new -o DIR", ""},
    // Output paths.
    {"output_parent_is_a_file", "solve {T}/small-multicover.osvp --out {D}/file/out.json", 1,
     "osvp: error: {D}/file/out.json: cannot write: Not a directory", "{D}/file/out.json"},
    {"plan_unwritable_directory", "plan {D}/tetra.off --filter none --alpha 2 {P} -o /proc/osvp-catalogue/plan", 1,
     "osvp: error: /proc/osvp-catalogue/plan: cannot create parent directory: No such file or directory", "/proc/osvp-catalogue/plan"},
    {"convert_output_is_a_directory", "convert {T}/small-multicover.osvp {D}", 1,
     "osvp: error: {D}: cannot tell the output format from the extension '' (use .osvp, .txt, .mps, .lp or .mtx, or --format)", ""},
    {"study_unwritable_output", "study --objects {T}/small-multicover.osvp -o /proc/osvp-catalogue.csv", 1,
     "osvp: error: /proc/osvp-catalogue.csv: cannot write: No such file or directory", "/proc/osvp-catalogue.csv"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputCatalogue, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<CatalogueCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace osvp
