// A formulation: from a raw instance plus planning parameters to the model the back ends solve.
//
// Raw instances come from the visibility stage (rows = surface voxels with demand 1, or demand 0
// for voxels that no view sees; columns = candidate views with view_positions) or from a
// benchmark file (OR-Library: demand 1, no geometry). The formulated model is another Instance,
// so one model type serves both worlds:
//
//   minimize    sum_j cost_j x_j
//   subject to  sum_{j in row i} x_j >= alpha      for every kept row i       (multi-view coverage)
//               x_start = 1                         (start view, if any)
//               x_v + x_w <= 1                      for every pair closer than beta (distance)
//               plus the raw instance's own fixed columns and conflicts.
//
// Row selection, in this order:
//   1. Rows with demand 0 in the raw instance are dropped: they ask for no coverage (a voxel no
//      view sees), so they constrain nothing whatever alpha is.
//   2. The row filter decides on the raw row length (the number of views that see the voxel):
//      kNone keeps every row; kPaperCompatible keeps a row only if more than `filter_threshold`
//      views see it (the reference code's num_of_min_filter = 20); kStated drops rows seen by
//      fewer than alpha views (the rule the paper states; with the file's demands, by fewer than
//      the row's own demand, which validation already excludes).
//   3. Each kept row demands alpha (or keeps its file demand when alpha is not given).
// A kept row that demands more than its length would make the model infeasible for a trivial
// reason. formulate() refuses such a request with an InputError naming how many rows are
// affected and suggesting the stated filter, instead of silently dropping them: dropping rows
// changes what "covered alpha times" means for the object, so it must be the user's choice.
//
// Start view: a candidate index, or an initial camera position whose nearest candidate (by
// Euclidean distance, ties to the lower index, as in the reference) is used; it becomes a fixed
// column. Distance constraints (beta > 0) need view positions; they are described in
// distance_constraints.hpp. Every parameter is recorded in the model's provenance, and the model
// keeps the element positions of its kept rows and all view geometry, so results map back to
// voxels and views.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "instances/base/enum_names.hpp"
#include "instances/instance.hpp"

namespace osvp {

enum class RowFilter {
  kNone,             // keep every row that demands coverage
  kPaperCompatible,  // keep a row only if seen by more than filter_threshold columns
  kStated,           // drop rows seen by fewer than alpha columns
};

inline constexpr EnumNames<RowFilter, 3> kRowFilterNames{{{RowFilter::kPaperCompatible, "paper"},
                                                          {RowFilter::kStated, "stated"},
                                                          {RowFilter::kNone, "none"}}};

std::string row_filter_name(RowFilter filter);
std::optional<RowFilter> row_filter_from_name(const std::string& name);

struct FormulationOptions {
  std::optional<std::int32_t> alpha;  // nullopt: keep the file's demands
  RowFilter row_filter = RowFilter::kNone;
  std::int32_t filter_threshold = 20;
  std::optional<ColumnIndex> start_view;            // forced x = 1
  std::optional<Eigen::Vector3d> initial_position;  // start view = nearest candidate
  double beta = 0;                                  // distance constraints; 0 = none
};

struct FormulatedModel {
  Instance model;
  std::vector<RowIndex> kept_rows;  // model row k came from raw row kept_rows[k]
  std::optional<ColumnIndex> start_view;
  FormulationOptions options;
};

// Throws InputError for parameters that do not apply (alpha < 1, negative or non-finite beta,
// beta or an initial position without view positions, a start view out of range, both a start
// view and an initial position) and for rows whose demand would exceed their length.
FormulatedModel formulate(const Instance& raw, const FormulationOptions& options);

// The candidate nearest to `point` (ties: lower index); `positions` must not be empty.
ColumnIndex nearest_candidate(const std::vector<Eigen::Vector3d>& positions,
                              const Eigen::Vector3d& point);

// Compact text of a sorted index list for provenance values: "0-5,7,9-12" ("" when empty).
std::string format_index_ranges(const std::vector<std::int32_t>& sorted_indices);

}  // namespace osvp
