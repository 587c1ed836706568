#include "formulations/formulation.hpp"

#include <cmath>

#include "formulations/distance_constraints.hpp"
#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"

namespace osvp {
namespace {

std::string instance_label(const Instance& raw) {
  return "instance " + (raw.name.empty() ? std::string("(unnamed)") : raw.name);
}

void check_options(const Instance& raw, const FormulationOptions& options) {
  const std::string who = instance_label(raw) + ": ";
  if (options.alpha && *options.alpha < 1)
    throw InputError(who + "alpha must be at least 1 (got " + std::to_string(*options.alpha) + ")");
  if (options.filter_threshold < 0) throw InputError(who + "the row filter threshold must be >= 0");
  if (!std::isfinite(options.beta) || options.beta < 0)
    throw InputError(who + "beta must be a finite number >= 0");
  if (options.beta > 0 && raw.view_positions.empty())
    throw InputError(who + "beta " + format_double(options.beta) +
                     " needs view positions, and this instance has none");
  if (options.start_view && options.initial_position)
    throw InputError(who + "give either a start view or an initial position, not both");
  if (options.start_view &&
      (options.start_view->value() < 0 || options.start_view->value() >= raw.num_columns()))
    throw InputError(who + "start view " + std::to_string(options.start_view->value()) +
                     " is out of range [0, " + std::to_string(raw.num_columns()) + ")");
  if (options.initial_position && raw.view_positions.empty())
    throw InputError(who + "an initial position needs view positions, and this instance has none");
  if (options.initial_position && !options.initial_position->allFinite())
    throw InputError(who + "the initial position is not finite");
}

bool passes_filter(std::int32_t length, std::int32_t demand, const FormulationOptions& options) {
  switch (options.row_filter) {
    case RowFilter::kNone:
      return true;
    case RowFilter::kPaperCompatible:
      return length > options.filter_threshold;
    case RowFilter::kStated:
      return length >= demand;
  }
  return true;
}

std::vector<RowIndex> select_rows(const Instance& raw, const FormulationOptions& options) {
  std::vector<RowIndex> kept;
  std::int32_t too_short = 0;
  std::optional<RowIndex> example;
  for (RowIndex i : index_range<RowIndex>(raw.num_rows())) {
    if (raw.demand[i] == 0) continue;
    const std::int32_t length = raw.matrix.row_size(i);
    const std::int32_t demand = options.alpha.value_or(raw.demand[i]);
    if (!passes_filter(length, demand, options)) continue;
    if (demand > length) {
      ++too_short;
      if (!example) example = i;
    }
    kept.push_back(i);
  }
  if (too_short > 0) {
    const std::string what =
        options.alpha ? "alpha " + std::to_string(*options.alpha) : std::string("the demand");
    throw InputError(instance_label(raw) + ": " + what +
                     " exceeds the number of columns that cover " + std::to_string(too_short) +
                     " kept rows (e.g. row " + std::to_string(example->value()) + ", covered by " +
                     std::to_string(raw.matrix.row_size(*example)) +
                     "), so the model would be infeasible; use the 'stated' row filter "
                     "(--filter stated) to drop rows covered by fewer than alpha columns");
  }
  return kept;
}

std::optional<ColumnIndex> choose_start_view(const Instance& raw,
                                             const FormulationOptions& options) {
  if (options.start_view) return options.start_view;
  if (options.initial_position)
    return nearest_candidate(raw.view_positions, *options.initial_position);
  return std::nullopt;
}

void record_provenance(Instance& model, const Instance& raw, const FormulatedModel& f) {
  const FormulationOptions& o = f.options;
  model.set_provenance("formulation.alpha", o.alpha ? std::to_string(*o.alpha) : "file");
  model.set_provenance("formulation.row_filter", row_filter_name(o.row_filter));
  if (o.row_filter == RowFilter::kPaperCompatible)
    model.set_provenance("formulation.filter_threshold", std::to_string(o.filter_threshold));
  if (f.start_view)
    model.set_provenance("formulation.start_view", std::to_string(f.start_view->value()));
  if (o.initial_position) {
    const Eigen::Vector3d& p = *o.initial_position;
    model.set_provenance(
        "formulation.initial_position",
        format_double(p.x()) + " " + format_double(p.y()) + " " + format_double(p.z()));
  }
  model.set_provenance("formulation.beta", format_double(o.beta));
  model.set_provenance("formulation.raw_rows", std::to_string(raw.num_rows()));
  std::vector<std::int32_t> kept;
  kept.reserve(f.kept_rows.size());
  for (RowIndex i : f.kept_rows) kept.push_back(i.value());
  model.set_provenance("formulation.kept_rows", format_index_ranges(kept));
}

Instance build_model(const Instance& raw, const FormulatedModel& f) {
  Instance model;
  model.name = raw.name;
  std::vector<std::vector<ColumnIndex>> rows;
  rows.reserve(f.kept_rows.size());
  for (RowIndex i : f.kept_rows) {
    const auto cols = raw.matrix.columns_of(i);
    rows.emplace_back(cols.begin(), cols.end());
    model.demand.push_back(f.options.alpha.value_or(raw.demand[i]));
    if (!raw.element_positions.empty())
      model.element_positions.push_back(raw.element_positions[static_cast<std::size_t>(i.value())]);
  }
  model.matrix = CoverageMatrix::from_rows(raw.num_columns(), rows);
  model.cost = raw.cost;
  model.fixed_columns = raw.fixed_columns;
  if (f.start_view) model.fixed_columns.push_back(*f.start_view);
  model.conflicts = raw.conflicts;
  if (f.options.beta > 0) {
    const auto distance = distance_conflicts(raw.view_positions, f.options.beta);
    model.conflicts.insert(model.conflicts.end(), distance.begin(), distance.end());
  }
  model.view_positions = raw.view_positions;
  model.view_orientations = raw.view_orientations;
  model.provenance = raw.provenance;
  record_provenance(model, raw, f);
  normalize_and_validate(model);
  return model;
}

}  // namespace

std::string row_filter_name(RowFilter filter) {
  return std::string(name_of(kRowFilterNames, filter));
}

std::optional<RowFilter> row_filter_from_name(const std::string& name) {
  return value_of(kRowFilterNames, name);
}

ColumnIndex nearest_candidate(const std::vector<Eigen::Vector3d>& positions,
                              const Eigen::Vector3d& point) {
  ColumnIndex best(0);
  double best_distance = (positions.front() - point).norm();
  for (std::size_t k = 1; k < positions.size(); ++k) {
    const double d = (positions[k] - point).norm();
    if (d < best_distance) {  // strict: ties keep the lower index
      best_distance = d;
      best = ColumnIndex(static_cast<std::int32_t>(k));
    }
  }
  return best;
}

std::string format_index_ranges(const std::vector<std::int32_t>& sorted_indices) {
  std::string out;
  for (std::size_t k = 0; k < sorted_indices.size();) {
    std::size_t end = k;
    while (end + 1 < sorted_indices.size() && sorted_indices[end + 1] == sorted_indices[end] + 1)
      ++end;
    if (!out.empty()) out += ',';
    out += std::to_string(sorted_indices[k]);
    if (end > k) out += '-' + std::to_string(sorted_indices[end]);
    k = end + 1;
  }
  return out;
}

FormulatedModel formulate(const Instance& raw, const FormulationOptions& options) {
  check_options(raw, options);
  FormulatedModel f;
  f.options = options;
  f.kept_rows = select_rows(raw, options);
  f.start_view = choose_start_view(raw, options);
  f.model = build_model(raw, f);
  return f;
}

}  // namespace osvp
