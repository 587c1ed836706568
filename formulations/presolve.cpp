#include "formulations/presolve.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "formulations/formulation.hpp"
#include "instances/base/number_format.hpp"
#include "instances/conflict_graph.hpp"

namespace osvp {
namespace {

enum class ColumnState : std::uint8_t { kFree, kIn, kOut };

std::string row_name(RowIndex i) {
  return "row " + std::to_string(i.value());
}
std::string column_name(ColumnIndex j) {
  return "column " + std::to_string(j.value());
}

// Fixed columns, forced columns and satisfied rows, propagated on a work list to the fixpoint.
class Forcing {
 public:
  explicit Forcing(const Instance& model)
      : model_(model),
        state_(static_cast<std::size_t>(model.num_columns()), ColumnState::kFree),
        forced_by_row_(static_cast<std::size_t>(model.num_columns()), -1),
        forced_out_by_(static_cast<std::size_t>(model.num_columns()), ColumnIndex(-1)),
        in_count_(static_cast<std::size_t>(model.num_rows()), 0),
        free_count_(static_cast<std::size_t>(model.num_rows()), 0),
        satisfied_(static_cast<std::size_t>(model.num_rows()), 0),
        queued_(static_cast<std::size_t>(model.num_rows()), 0) {
    build_conflict_adjacency(model_, start_, adjacent_);
    for (RowIndex i : index_range<RowIndex>(model.num_rows()))
      free_count_[i] = model.matrix.row_size(i);
  }

  // Returns false, with reason(), when the model is infeasible.
  bool run() {
    for (ColumnIndex j : model_.fixed_columns)
      if (!force_in(j, -1)) return false;
    for (RowIndex i : index_range<RowIndex>(model_.num_rows())) enqueue(i);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const RowIndex i = queue_[head];
      queued_[i] = 0;
      if (!check_row(i)) return false;
    }
    return true;
  }

  [[nodiscard]] const std::string& reason() const { return reason_; }
  [[nodiscard]] ColumnState state(ColumnIndex j) const { return state_[j]; }
  [[nodiscard]] bool satisfied(RowIndex i) const { return satisfied_[i] != 0; }
  [[nodiscard]] std::int32_t remaining_demand(RowIndex i) const {
    return model_.demand[i] - in_count_[i];
  }
  [[nodiscard]] std::int32_t satisfied_rows() const { return satisfied_rows_; }
  [[nodiscard]] std::int32_t forced_by_rows() const { return forced_by_rows_; }

 private:
  std::span<const ColumnIndex> neighbors(ColumnIndex j) const {
    const auto k = static_cast<std::size_t>(j.value());
    return {adjacent_.data() + start_[k], adjacent_.data() + start_[k + 1]};
  }

  std::string why_in(ColumnIndex j) const {
    const std::int32_t row = forced_by_row_[j];
    return row < 0 ? "fixed" : "needed by " + row_name(RowIndex(row));
  }

  void enqueue(RowIndex i) {
    if (queued_[i] || satisfied_[i]) return;
    queued_[i] = 1;
    queue_.push_back(i);
  }

  bool force_in(ColumnIndex j, std::int32_t by_row) {
    if (state_[j] == ColumnState::kIn) return true;
    if (state_[j] == ColumnState::kOut) {
      const ColumnIndex other = forced_out_by_[j];
      reason_ = column_name(j) + " (" +
                (by_row < 0 ? std::string("fixed") : "needed by " + row_name(RowIndex(by_row))) +
                ") conflicts with " + column_name(other) + " (" + why_in(other) + ")";
      return false;
    }
    state_[j] = ColumnState::kIn;
    forced_by_row_[j] = by_row;
    if (by_row >= 0) ++forced_by_rows_;
    for (RowIndex i : model_.matrix.rows_of(j)) {
      ++in_count_[i];
      --free_count_[i];
      enqueue(i);
    }
    for (ColumnIndex k : neighbors(j)) {
      if (state_[k] == ColumnState::kIn) {
        reason_ = column_name(j) + " (" + why_in(j) + ") conflicts with " + column_name(k) + " (" +
                  why_in(k) + ")";
        return false;
      }
      if (state_[k] == ColumnState::kFree) force_out(k, j);
    }
    return true;
  }

  void force_out(ColumnIndex k, ColumnIndex because) {
    state_[k] = ColumnState::kOut;
    forced_out_by_[k] = because;
    for (RowIndex i : model_.matrix.rows_of(k)) {
      --free_count_[i];
      enqueue(i);
    }
  }

  bool check_row(RowIndex i) {
    if (satisfied_[i]) return true;
    const std::int32_t need = remaining_demand(i);
    if (need <= 0) {
      satisfied_[i] = 1;
      ++satisfied_rows_;
      return true;
    }
    if (need > free_count_[i]) {
      reason_ = unsatisfiable_row(i);
      return false;
    }
    if (need == free_count_[i]) {
      for (ColumnIndex j : model_.matrix.columns_of(i))
        if (state_[j] == ColumnState::kFree && !force_in(j, i.value())) return false;
    }
    return true;
  }

  std::string unsatisfiable_row(RowIndex i) const {
    std::int32_t out = 0;
    for (ColumnIndex j : model_.matrix.columns_of(i)) out += state_[j] == ColumnState::kOut;
    return row_name(i) + " demands " + std::to_string(model_.demand[i]) + " of its " +
           std::to_string(model_.matrix.row_size(i)) + " columns, but " + std::to_string(out) +
           " are excluded by conflicts with forced columns, so at most " +
           std::to_string(in_count_[i] + free_count_[i]) + " can be selected";
  }

  const Instance& model_;
  ColumnVector<ColumnState> state_;
  ColumnVector<std::int32_t> forced_by_row_;  // -1: fixed in the model
  ColumnVector<ColumnIndex> forced_out_by_;
  RowVector<std::int32_t> in_count_;
  RowVector<std::int32_t> free_count_;
  RowVector<std::uint8_t> satisfied_;
  RowVector<std::uint8_t> queued_;
  std::vector<RowIndex> queue_;
  std::vector<std::int64_t> start_;
  std::vector<ColumnIndex> adjacent_;
  std::string reason_;
  std::int32_t satisfied_rows_ = 0;
  std::int32_t forced_by_rows_ = 0;
};

// "cols(a) contains cols(b)" for the rows of one matrix: bitsets when they are small, 64-bit
// signatures with a sorted merge otherwise.
class SubsetTester {
 public:
  explicit SubsetTester(const CoverageMatrix& rows) : rows_(rows) {
    const auto m = static_cast<std::size_t>(rows.num_rows());
    if (rows.num_columns() <= kMaxBitsetColumns) {
      words_ = (static_cast<std::size_t>(rows.num_columns()) + 63) / 64;
      bits_.assign(m * words_, 0);
    }
    signature_.assign(m, 0);
    for (RowIndex i : index_range<RowIndex>(rows.num_rows())) {
      const auto r = static_cast<std::size_t>(i.value());
      for (ColumnIndex j : rows.columns_of(i)) {
        const auto c = static_cast<std::uint64_t>(j.value());
        signature_[r] |= std::uint64_t{1} << ((c * 0x9E3779B97F4A7C15ULL) >> 58);
        if (words_ > 0) bits_[r * words_ + c / 64] |= std::uint64_t{1} << (c % 64);
      }
    }
  }

  [[nodiscard]] bool includes(RowIndex a, RowIndex b) const {
    const auto ra = static_cast<std::size_t>(a.value()), rb = static_cast<std::size_t>(b.value());
    if ((signature_[rb] & ~signature_[ra]) != 0) return false;
    if (words_ > 0) {
      for (std::size_t w = 0; w < words_; ++w)
        if ((bits_[rb * words_ + w] & ~bits_[ra * words_ + w]) != 0) return false;
      return true;
    }
    const auto ca = rows_.columns_of(a), cb = rows_.columns_of(b);
    return std::includes(ca.begin(), ca.end(), cb.begin(), cb.end());
  }

 private:
  static constexpr std::int32_t kMaxBitsetColumns = 1024;
  const CoverageMatrix& rows_;
  std::size_t words_ = 0;
  std::vector<std::uint64_t> bits_;
  std::vector<std::uint64_t> signature_;
};

// The rows left after forcing: free columns and remaining demand, by model row.
struct ResidualRows {
  std::vector<RowIndex> origin;
  std::vector<std::vector<ColumnIndex>> columns;
  std::vector<std::int32_t> demand;
};

ResidualRows residual_rows(const Instance& model, const Forcing& forcing) {
  ResidualRows r;
  for (RowIndex i : index_range<RowIndex>(model.num_rows())) {
    if (forcing.satisfied(i)) continue;
    std::vector<ColumnIndex> free;
    for (ColumnIndex j : model.matrix.columns_of(i))
      if (forcing.state(j) == ColumnState::kFree) free.push_back(j);
    r.origin.push_back(i);
    r.columns.push_back(std::move(free));
    r.demand.push_back(forcing.remaining_demand(i));
  }
  return r;
}

// Marks all but one row of every group with equal column sets (the kept one has the largest
// demand, ties: lowest index). Returns the number removed.
std::int32_t remove_duplicates(const ResidualRows& r, std::vector<std::uint8_t>& removed) {
  std::vector<std::size_t> order(r.origin.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (r.columns[a] != r.columns[b]) return r.columns[a] < r.columns[b];
    if (r.demand[a] != r.demand[b]) return r.demand[a] > r.demand[b];
    return a < b;
  });
  std::int32_t count = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (r.columns[order[k]] == r.columns[order[k - 1]]) {
      removed[order[k]] = 1;
      ++count;
    }
  }
  return count;
}

// Marks rows implied by a row with a strictly smaller column set and at least their demand.
// Strict inclusion is a strict partial order, so every marked row keeps an unmarked dominator.
std::int32_t remove_dominated(const ResidualRows& r, std::int32_t num_columns,
                              std::vector<std::uint8_t>& removed) {
  std::vector<std::size_t> alive;
  std::vector<std::vector<ColumnIndex>> rows;
  for (std::size_t k = 0; k < r.origin.size(); ++k) {
    if (removed[k]) continue;
    alive.push_back(k);
    rows.push_back(r.columns[k]);
  }
  const CoverageMatrix matrix = CoverageMatrix::from_rows(num_columns, rows);
  const SubsetTester tester(matrix);
  std::vector<std::uint8_t> dominated(alive.size(), 0);
  for (RowIndex b : index_range<RowIndex>(matrix.num_rows())) {
    const auto cols = matrix.columns_of(b);
    if (cols.empty()) continue;
    const ColumnIndex rarest =
        *std::min_element(cols.begin(), cols.end(), [&](ColumnIndex x, ColumnIndex y) {
          return matrix.column_size(x) < matrix.column_size(y);
        });
    const std::int32_t demand_b = r.demand[alive[static_cast<std::size_t>(b.value())]];
    for (RowIndex a : matrix.rows_of(rarest)) {
      const auto ka = static_cast<std::size_t>(a.value());
      if (dominated[ka] || matrix.row_size(a) <= matrix.row_size(b)) continue;
      if (r.demand[alive[ka]] > demand_b) continue;
      if (tester.includes(a, b)) dominated[ka] = 1;
    }
  }
  std::int32_t count = 0;
  for (std::size_t k = 0; k < alive.size(); ++k) {
    if (dominated[k]) {
      removed[alive[k]] = 1;
      ++count;
    }
  }
  return count;
}

template <class T>
std::vector<T> select_entries(const std::vector<T>& values,
                              const std::vector<std::int32_t>& indices) {
  std::vector<T> out;
  if (values.empty()) return out;
  out.reserve(indices.size());
  for (std::int32_t k : indices) out.push_back(values[static_cast<std::size_t>(k)]);
  return out;
}

std::vector<std::int32_t> values_of(const std::vector<ColumnIndex>& v) {
  std::vector<std::int32_t> out;
  for (ColumnIndex j : v) out.push_back(j.value());
  return out;
}

std::vector<std::int32_t> values_of(const std::vector<RowIndex>& v) {
  std::vector<std::int32_t> out;
  for (RowIndex i : v) out.push_back(i.value());
  return out;
}

// The reduced instance over the kept rows and the free columns that still cover one of them.
void build_reduced(const Instance& model, const ResidualRows& r,
                   const std::vector<std::uint8_t>& removed, PresolveResult& result) {
  const std::int32_t n = model.num_columns();
  ColumnVector<std::int32_t> used(static_cast<std::size_t>(n), 0);
  for (std::size_t k = 0; k < r.origin.size(); ++k)
    if (!removed[k])
      for (ColumnIndex j : r.columns[k]) used[j] = 1;
  ColumnVector<std::int32_t> new_index(static_cast<std::size_t>(n), -1);
  for (ColumnIndex j : index_range<ColumnIndex>(n)) {
    if (!used[j]) continue;
    new_index[j] = static_cast<std::int32_t>(result.column_origin.size());
    result.column_origin.push_back(j);
  }
  Instance& reduced = result.reduced;
  reduced.name = model.name;
  std::vector<std::vector<ColumnIndex>> rows;
  for (std::size_t k = 0; k < r.origin.size(); ++k) {
    if (removed[k]) continue;
    std::vector<ColumnIndex> cols;
    for (ColumnIndex j : r.columns[k]) cols.emplace_back(new_index[j]);
    rows.push_back(std::move(cols));
    reduced.demand.push_back(r.demand[k]);
    result.row_origin.push_back(r.origin[k]);
  }
  reduced.matrix =
      CoverageMatrix::from_rows(static_cast<std::int32_t>(result.column_origin.size()), rows);
  for (ColumnIndex j : result.column_origin) reduced.cost.push_back(model.cost[j]);
  for (const auto& p : model.conflicts)
    if (new_index[p.first] >= 0 && new_index[p.second] >= 0)
      reduced.conflicts.push_back(
          {ColumnIndex(new_index[p.first]), ColumnIndex(new_index[p.second])});
  std::vector<std::int32_t> cols = values_of(result.column_origin),
                            kept_rows = values_of(result.row_origin);
  reduced.view_positions = select_entries(model.view_positions, cols);
  reduced.view_orientations = select_entries(model.view_orientations, cols);
  reduced.element_positions = select_entries(model.element_positions, kept_rows);
  reduced.provenance = model.provenance;
  reduced.set_provenance("presolve.objective_offset", format_double(result.objective_offset));
  reduced.set_provenance("presolve.forced_in", format_index_ranges(values_of(result.forced_in)));
  reduced.set_provenance("presolve.column_origin", format_index_ranges(cols));
  reduced.set_provenance("presolve.row_origin", format_index_ranges(kept_rows));
  normalize_and_validate(reduced);
}

}  // namespace

std::string PresolveReductions::summary() const {
  std::vector<std::string> parts;
  auto add = [&](std::int32_t count, const std::string& what) {
    if (count > 0) parts.push_back(std::to_string(count) + " " + what);
  };
  if (removed_rows() > 0) {
    std::vector<std::string> kinds;
    if (satisfied_rows > 0) kinds.push_back(std::to_string(satisfied_rows) + " satisfied");
    if (duplicate_rows > 0) kinds.push_back(std::to_string(duplicate_rows) + " duplicate");
    if (dominated_rows > 0) kinds.push_back(std::to_string(dominated_rows) + " dominated");
    std::string joined;
    for (const auto& k : kinds) joined += (joined.empty() ? "" : ", ") + k;
    parts.push_back(std::to_string(removed_rows()) + " rows removed (" + joined + ")");
  }
  add(fixed_columns, "fixed columns");
  add(forced_in, "columns forced in");
  add(forced_out, "columns forced out");
  add(empty_columns, "empty columns");
  add(removed_conflicts, "conflicts removed");
  if (parts.empty()) return "no reductions";
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

std::vector<ColumnIndex> PresolveResult::postsolve_columns(
    std::span<const ColumnIndex> reduced_columns) const {
  std::vector<ColumnIndex> out(forced_in.begin(), forced_in.end());
  for (ColumnIndex k : reduced_columns)
    out.push_back(column_origin[static_cast<std::size_t>(k.value())]);
  std::sort(out.begin(), out.end());
  return out;
}

PresolveResult presolve(const Instance& model) {
  const auto t0 = std::chrono::steady_clock::now();
  PresolveResult result;
  Forcing forcing(model);
  if (!forcing.run()) {
    result.infeasible = true;
    result.reason = "presolve proved the model infeasible: " + forcing.reason();
  } else {
    for (ColumnIndex j : index_range<ColumnIndex>(model.num_columns())) {
      if (forcing.state(j) == ColumnState::kIn) {
        result.forced_in.push_back(j);
        result.objective_offset += model.cost[j];
      } else if (forcing.state(j) == ColumnState::kOut) {
        result.forced_out.push_back(j);
      }
    }
    PresolveReductions& red = result.reductions;
    red.satisfied_rows = forcing.satisfied_rows();
    red.fixed_columns = static_cast<std::int32_t>(model.fixed_columns.size());
    red.forced_in = forcing.forced_by_rows();
    red.forced_out = static_cast<std::int32_t>(result.forced_out.size());
    const ResidualRows rows = residual_rows(model, forcing);
    std::vector<std::uint8_t> removed(rows.origin.size(), 0);
    red.duplicate_rows = remove_duplicates(rows, removed);
    red.dominated_rows = remove_dominated(rows, model.num_columns(), removed);
    build_reduced(model, rows, removed, result);
    red.empty_columns =
        model.num_columns() -
        static_cast<std::int32_t>(result.forced_in.size() + result.forced_out.size() +
                                  result.column_origin.size());
    red.removed_conflicts =
        static_cast<std::int32_t>(model.conflicts.size() - result.reduced.conflicts.size());
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace osvp
