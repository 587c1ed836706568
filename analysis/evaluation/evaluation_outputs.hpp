// What `osvp evaluate` writes, into one directory that appears complete or not at all:
//   evaluation.json    per test view and mean PSNR / SSIM / MSE, every setting (image size and
//                      intrinsics, test views and their phase, field options, seed, lighting),
//                      the mesh's appearance, the field's report, the time of each phase and
//                      the versions;
//   contact_sheet.png  a few test views, one per row: ground truth | rendering | error, where
//                      the error tile maps e = mean over channels of |truth - rendering| (values
//                      in [0, 1]) through black (0) -> red -> yellow -> white (e >= 0.25), so a
//                      person sees where the reconstruction fails.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/capture/ray_caster.hpp"
#include "analysis/evaluation/reconstruction_evaluation.hpp"

namespace osvp {

// The inputs recorded beside the result.
struct EvaluationRecord {
  std::string mesh;             // as given
  std::string plan_file;        // transforms.json read
  std::string plan_json;        // plan.json beside it ("" if absent)
  std::string candidate_views;  // "tammes:N", a file or "" (unknown)
  std::size_t mesh_triangles = 0;
  std::string appearance;  // how the ground truth was coloured
  EvaluationSettings settings;
};

// The error e above at which the heat map saturates (white).
inline constexpr float kHeatMapFullScale = 0.25f;

nlohmann::ordered_json evaluation_to_json(const EvaluationResult& result,
                                          const EvaluationRecord& record);
// Rows of the kept images: truth | rendering | heat map, 4-pixel white gaps. Throws InputError
// when nothing was kept.
RgbaImage contact_sheet(const EvaluationResult& result);
// The heat-map colour of an error e (clamped to [0, kHeatMapFullScale]).
Eigen::Vector3f heat_colour(float e);

// Throws InputError if `directory` exists and holds anything but an earlier evaluation's two
// files (so replacing it removes nothing osvp did not write). Called before the work starts and
// again by write_evaluation_outputs.
void check_evaluation_directory(const std::string& directory);
// Writes both files into `directory` as a whole (write_directory_atomically).
void write_evaluation_outputs(const std::string& directory, const EvaluationResult& result,
                              const EvaluationRecord& record);

}  // namespace osvp
