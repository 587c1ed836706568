#include "solvers/lp/dual_simplex.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "instances/base/random.hpp"

namespace osvp {
namespace {

// SparseLp's arrays are plain vectors; `entry(v, i)` reads the one of index i.
template <class T, class Index>
const T& entry(const std::vector<T>& v, Index i) {
  return v[static_cast<std::size_t>(i.value())];
}

void append_columns(const std::vector<std::int32_t>& from, std::vector<ColumnIndex>& to) {
  to.reserve(to.size() + from.size());
  for (std::int32_t j : from) to.emplace_back(j);
}

// The k x k block of a matrix stored by lines of `from_stride` into one of `to_stride`.
void copy_square(const std::vector<double>& from, std::size_t from_stride, std::vector<double>& to,
                 std::size_t to_stride, std::size_t k) {
  for (std::size_t c = 0; c < k; ++c)
    std::copy(from.begin() + static_cast<std::ptrdiff_t>(c * from_stride),
              from.begin() + static_cast<std::ptrdiff_t>(c * from_stride + k),
              to.begin() + static_cast<std::ptrdiff_t>(c * to_stride));
}

}  // namespace

DualSimplex::DualSimplex(SparseLp lp, std::uint64_t seed)
    : n_(lp.num_columns),
      m_(lp.num_rows()),
      row_start_(std::move(lp.row_start)),
      row_vals_(std::move(lp.row_values)) {
  append_columns(lp.row_columns, row_cols_);
  build_column_form();
  column_slot_.assign(static_cast<std::size_t>(n_), kNoKernelColumn);
  size_for_rows();
  Random rng(seed);
  for (ColumnIndex j : columns()) {
    const LpVariable v = structural(j);
    const double c = entry(lp.cost, j);
    true_cost_[v] = c;
    // Tiny seeded perturbation against dual degeneracy (unit costs tie everywhere).
    cost_[v] = c + 1e-9 * (1.0 + std::abs(c)) * (0.5 + 0.5 * rng.uniform());
    lower_[v] = entry(lp.column_lower, j);
    upper_[v] = entry(lp.column_upper, j);
  }
  for (LpRow i : rows()) {
    lower_[logical(i)] = entry(lp.row_lower, i);
    upper_[logical(i)] = entry(lp.row_upper, i);
  }
  reset_to_slack_basis();
}

SparseLine<ColumnIndex> DualSimplex::row_entries(LpRow i) const {
  const auto begin = static_cast<std::size_t>(entry(row_start_, i));
  const auto end = static_cast<std::size_t>(row_start_[static_cast<std::size_t>(i.value()) + 1]);
  return {row_cols_.data() + begin, row_vals_.data() + begin, end - begin};
}

SparseLine<LpRow> DualSimplex::column_entries(ColumnIndex j) const {
  const auto begin = static_cast<std::size_t>(entry(col_start_, j));
  const auto end = static_cast<std::size_t>(col_start_[static_cast<std::size_t>(j.value()) + 1]);
  return {col_rows_.data() + begin, col_vals_.data() + begin, end - begin};
}

void DualSimplex::build_column_form() {
  const auto n = static_cast<std::size_t>(n_);
  col_start_.assign(n + 1, 0);
  for (ColumnIndex j : row_cols_) ++col_start_[static_cast<std::size_t>(j.value()) + 1];
  for (std::size_t j = 0; j < n; ++j) col_start_[j + 1] += col_start_[j];
  col_rows_.resize(row_cols_.size());
  col_vals_.resize(row_cols_.size());
  std::vector<std::int64_t> next(col_start_.begin(), col_start_.end() - 1);
  for (LpRow i : rows()) {
    const SparseLine<ColumnIndex> row = row_entries(i);
    for (std::size_t e = 0; e < row.size; ++e) {
      const auto at =
          static_cast<std::size_t>(next[static_cast<std::size_t>(row.index[e].value())]++);
      col_rows_[at] = i;
      col_vals_[at] = row.value[e];
    }
  }
}

void DualSimplex::size_for_rows() {
  const auto n = static_cast<std::size_t>(n_);
  const auto m = static_cast<std::size_t>(m_);
  // Kernel capacity min(n, m) grows with the rows: K^{-1} is laid out again with the new stride.
  const std::size_t cap = std::min(n, m);
  if (cap > cap_) {
    std::vector<double> wider(cap * cap, 0.0);
    copy_square(kinv_, cap_, wider, cap, static_cast<std::size_t>(kernel_size()));
    kinv_ = std::move(wider);
    cap_ = cap;
    rho_.resize(cap_, 0.0);
  }
  // New logicals are basic (reset_to_slack_basis sets the structurals' status).
  for (LpVariableVector<double>* v : {&true_cost_, &cost_, &lower_, &upper_, &x_, &d_, &alpha_,
                                      &column_, &work_variables_, &work_tau_})
    v->resize(n + m, 0.0);
  weight_.resize(n + m, 1.0);
  status_.resize(n + m, kBasic);
  row_slot_.resize(m, kNoKernelRow);
  for (LpRowVector<double>* v : {&y_, &work_rows_, &work_flips_, &work_rho_rows_})
    v->resize(m, 0.0);
}

bool DualSimplex::add_row_times_kinv(LpRow i, IndexedSpan<KernelRow, double> out) const {
  // Row i of B^{-1} for a loose logical is (G_{i,S} K^{-1}, -e_i).
  bool any = false;
  const SparseLine<ColumnIndex> row = row_entries(i);
  for (std::size_t e = 0; e < row.size; ++e) {
    const KernelColumn c = column_slot_[row.index[e]];
    if (c == kNoKernelColumn) continue;
    any = true;
    const double g = row.value[e];
    const IndexedSpan<KernelRow, const double> line = kinv_line(c);
    for (KernelRow r : row_slots()) out[r] += g * line[r];
  }
  return any;
}

double DualSimplex::loose_row_weight(LpRow i, IndexedVector<KernelRow, double>& w) const {
  w.assign(static_cast<std::size_t>(kernel_size()), 0.0);
  const bool any = add_row_times_kinv(i, IndexedSpan<KernelRow, double>(w.raw().data()));
  double s = 1.0;
  if (any)
    for (double v : w) s += v * v;
  return s;
}

void DualSimplex::add_rows(const SparseLp& rows) {
  const std::int32_t added = rows.num_rows();
  if (added == 0) return;
  const std::int32_t old_m = m_;
  const std::int64_t offset = row_start_.back();
  for (std::size_t i = 1; i < rows.row_start.size(); ++i)
    row_start_.push_back(offset + rows.row_start[i]);
  append_columns(rows.row_columns, row_cols_);
  row_vals_.insert(row_vals_.end(), rows.row_values.begin(), rows.row_values.end());
  m_ += added;
  build_column_form();
  size_for_rows();
  // The new logicals are basic: their values are the rows' activities, their DSE weights those
  // of loose rows.
  IndexedVector<KernelRow, double> w;
  for (const LpRow added_row : index_range<LpRow>(added)) {
    const LpRow i(old_m + added_row.value());
    const LpVariable v = logical(i);
    lower_[v] = entry(rows.row_lower, added_row);
    upper_[v] = entry(rows.row_upper, added_row);
    double activity = 0;
    const SparseLine<ColumnIndex> row = row_entries(i);
    for (std::size_t e = 0; e < row.size; ++e)
      activity += row.value[e] * x_[structural(row.index[e])];
    x_[v] = activity;
    weight_[v] = loose_row_weight(i, w);
  }
}

void DualSimplex::reset_to_slack_basis() {
  basic_columns_.raw().clear();
  tight_rows_.raw().clear();
  std::fill(column_slot_.begin(), column_slot_.end(), kNoKernelColumn);
  std::fill(row_slot_.begin(), row_slot_.end(), kNoKernelRow);
  for (ColumnIndex j : columns()) {
    const LpVariable v = structural(j);
    status_[v] = cost_[v] >= 0 ? kAtLower : kAtUpper;
    d_[v] = cost_[v];
  }
  for (LpRow i : rows()) {
    status_[logical(i)] = kBasic;
    weight_[logical(i)] = 1.0;
  }
  std::fill(y_.begin(), y_.end(), 0.0);
  compute_primal();
  since_refactor_ = 0;
  weights_exact_ = true;  // the slack basis's rows of B^{-1} are unit vectors
}

void DualSimplex::set_column_bounds(ColumnIndex j, double lower, double upper) {
  const LpVariable v = structural(j);
  lower_[v] = lower;
  upper_[v] = upper;
  if (status_[v] != kBasic) {
    if (lower == upper) status_[v] = kAtLower;
    x_[v] = status_[v] == kAtLower ? lower : upper;
  }
}

bool DualSimplex::invert_kernel() {
  const auto k = static_cast<Eigen::Index>(kernel_size());
  Eigen::MatrixXd kernel = Eigen::MatrixXd::Zero(k, k);
  for (KernelRow r : row_slots()) {
    const SparseLine<ColumnIndex> row = row_entries(tight_rows_[r]);
    for (std::size_t e = 0; e < row.size; ++e) {
      const KernelColumn c = column_slot_[row.index[e]];
      if (c != kNoKernelColumn) kernel(r.value(), c.value()) = row.value[e];
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(kernel);
  if (!(lu.rcond() > 1e-13)) return false;
  const Eigen::MatrixXd inverse = lu.inverse();
  if (!inverse.allFinite()) return false;
  for (KernelColumn c : column_slots())
    for (KernelRow r : row_slots()) kinv(c, r) = inverse(c.value(), r.value());
  return true;
}

bool DualSimplex::refactor(bool exact_weights) {
  since_refactor_ = 0;
  if (kernel_size() > 0 && !invert_kernel()) return false;
  compute_primal();
  compute_duals();
  if (exact_weights) compute_dse_weights();
  return true;
}

void DualSimplex::refactor_or_reset() {
  if (!refactor(false)) reset_to_slack_basis();
}

void DualSimplex::compute_primal() {
  for (LpVariable v : variables())
    if (status_[v] != kBasic) x_[v] = status_[v] == kAtLower ? lower_[v] : upper_[v];
  IndexedVector<KernelRow, double>& rhs = work_kernel_rows_;
  rhs.assign(static_cast<std::size_t>(kernel_size()), 0.0);
  for (KernelRow r : row_slots()) {
    const LpRow i = tight_rows_[r];
    double s = x_[logical(i)];
    const SparseLine<ColumnIndex> row = row_entries(i);
    for (std::size_t e = 0; e < row.size; ++e) {
      const LpVariable j = structural(row.index[e]);
      if (status_[j] != kBasic) s -= row.value[e] * x_[j];
    }
    rhs[r] = s;
  }
  for (KernelColumn c : column_slots()) {
    double s = 0;
    const IndexedSpan<KernelRow, const double> line = kinv_line(c);
    for (KernelRow r : row_slots()) s += line[r] * rhs[r];
    x_[structural(basic_columns_[c])] = s;
  }
  for (LpRow i : rows()) {
    if (is_tight(i)) continue;
    double s = 0;
    const SparseLine<ColumnIndex> row = row_entries(i);
    for (std::size_t e = 0; e < row.size; ++e) s += row.value[e] * x_[structural(row.index[e])];
    x_[logical(i)] = s;
  }
}

void DualSimplex::compute_duals() {
  std::fill(y_.begin(), y_.end(), 0.0);
  for (KernelRow r : row_slots()) {
    double s = 0;
    for (KernelColumn c : column_slots()) s += cost_[structural(basic_columns_[c])] * kinv(c, r);
    y_[tight_rows_[r]] = s;
  }
  for (ColumnIndex j : columns()) {
    const LpVariable v = structural(j);
    if (status_[v] == kBasic) {
      d_[v] = 0;
      continue;
    }
    d_[v] = reduced_cost(j, cost_[v], y_);
  }
  for (LpRow i : rows()) {
    const LpVariable v = logical(i);
    d_[v] = status_[v] == kBasic ? 0.0 : y_[i];
  }
}

void DualSimplex::compute_dse_weights() {
  for (KernelColumn c : column_slots()) {
    double s = 0;
    const IndexedSpan<KernelRow, const double> line = kinv_line(c);
    for (KernelRow r : row_slots()) s += line[r] * line[r];
    weight_[structural(basic_columns_[c])] = s;
  }
  IndexedVector<KernelRow, double> w;
  for (LpRow i : rows())
    if (!is_tight(i)) weight_[logical(i)] = loose_row_weight(i, w);
}

void DualSimplex::make_dual_feasible() {
  bool flipped = false;
  for (LpVariable v : variables()) {
    if (status_[v] == kBasic || lower_[v] == upper_[v]) continue;
    if (status_[v] == kAtLower && d_[v] < -dual_tolerance_) {
      if (std::isfinite(upper_[v])) {
        status_[v] = kAtUpper;
        flipped = true;
      } else {
        d_[v] = 0;  // round-off on a one-sided logical; safe_lower_bound() does not rely on it
      }
    } else if (status_[v] == kAtUpper && d_[v] > dual_tolerance_) {
      if (std::isfinite(lower_[v])) {
        status_[v] = kAtLower;
        flipped = true;
      } else {
        d_[v] = 0;
      }
    }
  }
  if (flipped) compute_primal();
}

// Pricing: dual steepest edge, the basic variable of largest infeasibility^2 / weight.
LpVariable DualSimplex::choose_leaving(double& infeasibility) const {
  LpVariable best = kNoLpVariable;
  double best_score = 0;
  auto consider = [&](LpVariable v) {
    double inf = 0;
    if (x_[v] < lower_[v] - primal_tolerance_) {
      inf = lower_[v] - x_[v];
    } else if (x_[v] > upper_[v] + primal_tolerance_) {
      inf = x_[v] - upper_[v];
    } else {
      return;
    }
    const double score = inf * inf / std::max(weight_[v], 1e-12);
    if (score > best_score) {
      best_score = score;
      best = v;
      infeasibility = inf;
    }
  };
  for (ColumnIndex j : basic_columns_) consider(structural(j));
  for (LpRow i : rows())
    if (!is_tight(i)) consider(logical(i));
  return best;
}

DualSimplex::Leaving DualSimplex::leaving_move(LpVariable p, double infeasibility) const {
  Leaving leaving;
  leaving.variable = p;
  leaving.to_lower = x_[p] < lower_[p];
  leaving.sign = leaving.to_lower ? 1.0 : -1.0;
  leaving.target = leaving.to_lower ? lower_[p] : upper_[p];
  leaving.infeasibility = infeasibility;
  return leaving;
}

void DualSimplex::compute_pivot_row(LpVariable leaving) {
  std::fill(rho_.begin(), rho_.begin() + kernel_size(), 0.0);
  rho_extra_row_ = kNoLpRow;
  if (is_structural(leaving)) {
    const IndexedSpan<KernelRow, const double> line = kinv_line(column_slot_[column_of(leaving)]);
    for (KernelRow r : row_slots()) rho_[r] = line[r];
  } else {
    rho_extra_row_ = row_of_logical(leaving);
    add_row_times_kinv(rho_extra_row_, IndexedSpan<KernelRow, double>(rho_.raw().data()));
  }
  // Dense accumulation: clearing n + m doubles is cheaper than tracking touched entries.
  std::fill(alpha_.begin(), alpha_.end(), 0.0);
  const IndexedSpan<LpVariable, double> alpha(alpha_.raw().data());
  for (KernelRow r : row_slots()) {
    const double w = rho_[r];
    if (w == 0.0) continue;
    const LpRow i = tight_rows_[r];
    const SparseLine<ColumnIndex> row = row_entries(i);
    for (std::size_t e = 0; e < row.size; ++e) alpha[structural(row.index[e])] += w * row.value[e];
    alpha[logical(i)] = -w;
  }
  if (rho_extra_row_ != kNoLpRow) {
    const SparseLine<ColumnIndex> row = row_entries(rho_extra_row_);
    for (std::size_t e = 0; e < row.size; ++e) alpha[structural(row.index[e])] -= row.value[e];
  }
}

// out = B^{-1} b for a vector b over rows; out is indexed by basic variable.
// The tight-row part of b is gathered first so that a sparse b (one column of G, a few bound
// flips) costs O(k * nonzeros) instead of O(k^2).
void DualSimplex::ftran_rows(const LpRowVector<double>& b, LpVariableVector<double>& out) {
  IndexedVector<KernelColumn, double>& ws = work_kernel_columns_;
  ws.assign(static_cast<std::size_t>(kernel_size()), 0.0);
  support_.clear();
  for (KernelRow r : row_slots()) {
    const double v = b[tight_rows_[r]];
    if (v != 0.0) support_.push_back({r, v});
  }
  if (support_.size() * 3 < static_cast<std::size_t>(kernel_size())) {
    for (KernelColumn c : column_slots()) {
      const IndexedSpan<KernelRow, const double> line = kinv_line(c);
      double s = 0;
      for (const auto& [r, v] : support_) s += line[r] * v;
      ws[c] = s;
    }
  } else {
    // b on the tight rows gathered once, so that each line is a plain dot product.
    tight_values_.resize(static_cast<std::size_t>(kernel_size()));
    for (KernelRow r : row_slots())
      tight_values_[static_cast<std::size_t>(r.value())] = b[tight_rows_[r]];
    const double* bt = tight_values_.data();
    const auto k = static_cast<std::size_t>(kernel_size());
    for (KernelColumn c : column_slots()) {
      const double* line = kinv_line(c).data();
      double s = 0;
      for (std::size_t r = 0; r < k; ++r) s += line[r] * bt[r];
      ws[c] = s;
    }
  }
  for (KernelColumn c : column_slots()) out[structural(basic_columns_[c])] = ws[c];
  const IndexedSpan<LpRow, double> out_logicals = logicals(out);  // the hottest loop: no n + i
  // Only the logicals of rows that are not tight are written. The loops below run over every row
  // and entry without asking (a branch per entry costs more than the writes), and the tight
  // rows' entries, which the caller may hold, are put back after them.
  tight_logicals_.clear();
  for (KernelRow r : row_slots()) tight_logicals_.push_back(out_logicals[tight_rows_[r]]);
  for (LpRow i : rows()) out_logicals[i] = -b[i];
  for (KernelColumn c : column_slots()) {
    const double w = ws[c];
    if (w == 0.0) continue;
    const SparseLine<LpRow> column = column_entries(basic_columns_[c]);
    for (std::size_t e = 0; e < column.size; ++e)
      out_logicals[column.index[e]] += column.value[e] * w;
  }
  for (KernelRow r : row_slots())
    out_logicals[tight_rows_[r]] = tight_logicals_[static_cast<std::size_t>(r.value())];
}

void DualSimplex::ftran_column(LpVariable entering) {
  LpRowVector<double>& b = work_rows_;
  if (is_structural(entering)) {
    const SparseLine<LpRow> column = column_entries(column_of(entering));
    for (std::size_t e = 0; e < column.size; ++e) b[column.index[e]] = column.value[e];
    ftran_rows(b, column_);
    for (std::size_t e = 0; e < column.size; ++e) b[column.index[e]] = 0.0;
  } else {
    b[row_of_logical(entering)] = -1.0;
    ftran_rows(b, column_);
    b[row_of_logical(entering)] = 0.0;
  }
}

void DualSimplex::apply_bound_flips(const std::vector<LpVariable>& flipped) {
  if (flipped.empty()) return;
  LpRowVector<double>& b = work_flips_;
  std::fill(b.begin(), b.end(), 0.0);
  for (LpVariable v : flipped) {
    const double old = x_[v];
    status_[v] = status_[v] == kAtLower ? kAtUpper : kAtLower;
    x_[v] = status_[v] == kAtLower ? lower_[v] : upper_[v];
    const double delta = x_[v] - old;
    if (is_structural(v)) {
      const SparseLine<LpRow> column = column_entries(column_of(v));
      for (std::size_t e = 0; e < column.size; ++e) b[column.index[e]] += column.value[e] * delta;
    } else {
      b[row_of_logical(v)] -= delta;
    }
  }
  LpVariableVector<double>& change = work_variables_;
  ftran_rows(b, change);
  for (ColumnIndex j : basic_columns_) x_[structural(j)] -= change[structural(j)];
  for (LpRow i : rows())
    if (!is_tight(i)) x_[logical(i)] -= change[logical(i)];
}

void DualSimplex::kernel_grow(LpRow row, ColumnIndex column) {
  const std::int32_t k = kernel_size();
  // u = K^{-1} b (b = column's entries in tight rows) is column_ on the basic structurals;
  // v = c^T K^{-1} (c = row's entries in basic columns) is rho_ (the leaving logical's row).
  IndexedVector<KernelColumn, double> u(static_cast<std::size_t>(k));
  IndexedVector<KernelRow, double> v(static_cast<std::size_t>(k));
  for (KernelColumn c : column_slots()) u[c] = column_[structural(basic_columns_[c])];
  for (KernelRow r : row_slots()) v[r] = rho_[r];
  const SparseLine<ColumnIndex> entries = row_entries(row);
  double delta = 0;
  for (std::size_t e = 0; e < entries.size; ++e)
    if (entries.index[e] == column) delta = entries.value[e];
  double cu = 0;
  for (std::size_t e = 0; e < entries.size; ++e) {
    const KernelColumn c = column_slot_[entries.index[e]];
    if (c != kNoKernelColumn) cu += entries.value[e] * u[c];
  }
  const double s = delta - cu;
  const KernelColumn new_column(k);
  const KernelRow new_row(k);
  for (KernelColumn c : column_slots()) {
    const IndexedSpan<KernelRow, double> line = kinv_line(c);
    const double f = u[c] / s;
    for (KernelRow r : row_slots()) line[r] += f * v[r];
    line[new_row] = -f;
  }
  const IndexedSpan<KernelRow, double> last = kinv_line(new_column);
  for (KernelRow r : row_slots()) last[r] = -v[r] / s;
  last[new_row] = 1.0 / s;
  basic_columns_.push_back(column);
  tight_rows_.push_back(row);
  column_slot_[column] = new_column;
  row_slot_[row] = new_row;
}

void DualSimplex::kernel_shrink(LpRow row, ColumnIndex column) {
  const std::int32_t k = kernel_size();
  const KernelRow r1 = row_slot_[row];
  const KernelColumn c1 = column_slot_[column];
  const double h = kinv(c1, r1);
  const IndexedSpan<KernelRow, const double> pivot = kinv_line(c1);
  for (KernelColumn c : column_slots()) {
    if (c == c1) continue;
    const IndexedSpan<KernelRow, double> line = kinv_line(c);
    const double f = line[r1] / h;
    if (f == 0.0) continue;
    for (KernelRow r : row_slots()) line[r] -= f * pivot[r];
  }
  // Move the last column slot into c1 and the last row slot into r1.
  const KernelColumn last_column(k - 1);
  const KernelRow last_row(k - 1);
  if (c1 != last_column) {
    const double* from = kinv_line(last_column).data();
    std::copy(from, from + k, kinv_line(c1).data());
    basic_columns_[c1] = basic_columns_[last_column];
    column_slot_[basic_columns_[c1]] = c1;
  }
  if (r1 != last_row) {
    for (KernelColumn c : index_range<KernelColumn>(k - 1)) kinv(c, r1) = kinv(c, last_row);
    tight_rows_[r1] = tight_rows_[last_row];
    row_slot_[tight_rows_[r1]] = r1;
  }
  basic_columns_.raw().pop_back();
  tight_rows_.raw().pop_back();
  column_slot_[column] = kNoKernelColumn;
  row_slot_[row] = kNoKernelRow;
}

void DualSimplex::kernel_replace_column(ColumnIndex old_column, ColumnIndex new_column) {
  const KernelColumn cs = column_slot_[old_column];
  IndexedVector<KernelColumn, double> u(static_cast<std::size_t>(kernel_size()));
  for (KernelColumn c : column_slots()) u[c] = column_[structural(basic_columns_[c])];
  const IndexedSpan<KernelRow, double> pivot = kinv_line(cs);
  const double inv = 1.0 / u[cs];
  for (KernelRow r : row_slots()) pivot[r] *= inv;
  for (KernelColumn c : column_slots()) {
    if (c == cs || u[c] == 0.0) continue;
    const IndexedSpan<KernelRow, double> line = kinv_line(c);
    const double f = u[c];
    for (KernelRow r : row_slots()) line[r] -= f * pivot[r];
  }
  basic_columns_[cs] = new_column;
  column_slot_[old_column] = kNoKernelColumn;
  column_slot_[new_column] = cs;
}

void DualSimplex::kernel_replace_row(LpRow old_row, LpRow new_row) {
  const KernelRow rs = row_slot_[old_row];
  // v = g_new^T K^{-1} is rho_ (the leaving logical is new_row's).
  const double vr = rho_[rs];
  // Slots below and above rs in two plain loops (the same operation per entry as one loop that
  // skips rs, without a branch in it).
  const auto slot = static_cast<std::size_t>(rs.value());
  const auto k = static_cast<std::size_t>(kernel_size());
  const double* rho = rho_.raw().data();
  for (KernelColumn c : column_slots()) {
    double* line = kinv_line(c).data();
    const double f = line[slot] / vr;
    if (f == 0.0) continue;
    for (std::size_t r = 0; r < slot; ++r) line[r] -= f * rho[r];
    for (std::size_t r = slot + 1; r < k; ++r) line[r] -= f * rho[r];
    line[slot] = f;
  }
  tight_rows_[rs] = new_row;
  row_slot_[old_row] = kNoKernelRow;
  row_slot_[new_row] = rs;
}

void DualSimplex::update_kernel(LpVariable leaving, LpVariable entering) {
  const bool leaving_structural = is_structural(leaving);
  const bool entering_structural = is_structural(entering);
  if (entering_structural && !leaving_structural) {
    kernel_grow(row_of_logical(leaving), column_of(entering));
  } else if (!entering_structural && leaving_structural) {
    kernel_shrink(row_of_logical(entering), column_of(leaving));
  } else if (entering_structural) {
    kernel_replace_column(column_of(leaving), column_of(entering));
  } else {
    kernel_replace_row(row_of_logical(entering), row_of_logical(leaving));
  }
}

double DualSimplex::projected_dual(LpRow i, double y) const {
  if (!std::isfinite(lower_[logical(i)])) y = std::min(y, 0.0);
  if (!std::isfinite(upper_[logical(i)])) y = std::max(y, 0.0);
  return y;
}

double DualSimplex::reduced_cost(ColumnIndex j, double cost, const LpRowVector<double>& y) const {
  double dj = cost;
  const SparseLine<LpRow> column = column_entries(j);
  for (std::size_t e = 0; e < column.size; ++e) dj -= y[column.index[e]] * column.value[e];
  return dj;
}

double DualSimplex::lagrangian_value(const LpRowVector<double>& y, bool costs) const {
  // sum_i y_i b_i(y) + sum_j min over [l_j, u_j] of (c_j - y^T G_j) x_j, y sign-projected.
  LpRowVector<double> proj(static_cast<std::size_t>(m_));
  double value = 0;
  for (LpRow i : rows()) {
    const double w = projected_dual(i, y[i]);
    proj[i] = w;
    if (w > 0) value += w * lower_[logical(i)];
    if (w < 0) value += w * upper_[logical(i)];
  }
  for (ColumnIndex j : columns()) {
    const LpVariable v = structural(j);
    const double dj = reduced_cost(j, costs ? true_cost_[v] : 0.0, proj);
    value += std::min(lower_[v] * dj, upper_[v] * dj);
  }
  return value;
}

double DualSimplex::safe_lower_bound() const {
  return lagrangian_value(y_, true);
}

std::vector<double> DualSimplex::row_duals() const {
  std::vector<double> y(y_.raw());
  for (LpRow i : rows()) y[static_cast<std::size_t>(i.value())] = projected_dual(i, y_[i]);
  return y;
}

std::vector<double> DualSimplex::safe_reduced_costs() const {
  const LpRowVector<double> y(row_duals());
  std::vector<double> d(static_cast<std::size_t>(n_));
  for (ColumnIndex j : columns())
    d[static_cast<std::size_t>(j.value())] = reduced_cost(j, true_cost_[structural(j)], y);
  return d;
}

bool DualSimplex::ray_proves_infeasibility(double sign) const {
  // The dual moves along w = -sign * rho_full without bound; infeasibility is proved when the
  // cost-free Lagrangian value of w is positive by a clear margin.
  LpRowVector<double> w(static_cast<std::size_t>(m_), 0.0);
  for (KernelRow r : row_slots()) w[tight_rows_[r]] = -sign * rho_[r];
  if (rho_extra_row_ != kNoLpRow) w[rho_extra_row_] = sign;
  double scale = 0;
  for (double v : w) scale += std::abs(v);
  const double value = lagrangian_value(w, false);
  return value > 1e-9 * std::max(1.0, scale);
}

double DualSimplex::primal_objective() const {
  double s = 0;
  for (ColumnIndex j : columns()) s += true_cost_[structural(j)] * x_[structural(j)];
  return s;
}

// Phase and status handling: a first solve (or one after add_rows) starts from exact DSE
// weights; a solve after bound changes only recomputes x_B, unless a refactor is due.
void DualSimplex::prepare_solve() {
  if (!weights_exact_) {
    if (!refactor(true)) reset_to_slack_basis();
    weights_exact_ = true;
  } else if (since_refactor_ >= refactor_interval_) {
    refactor_or_reset();
  } else {
    compute_primal();  // bounds may have changed since the last solve
  }
  make_dual_feasible();
}

std::optional<LpStatus> DualSimplex::limit_reached(const LpSolveLimits& limits,
                                                   std::int64_t iterations) const {
  if (iterations >= limits.max_iterations) return LpStatus::kIterationLimit;
  if (limits.deadline != nullptr && limits.deadline->expired()) return LpStatus::kTimeLimit;
  // The safe bound costs O(nonzeros): every 8th iteration.
  if (std::isfinite(limits.cutoff) && (iterations & 7) == 7 && safe_lower_bound() >= limits.cutoff)
    return LpStatus::kCutoff;
  return std::nullopt;
}

bool DualSimplex::restart_after_trouble(int& trouble) {
  if (++trouble > 3) return false;
  refactor_or_reset();
  make_dual_feasible();
  return true;
}

void DualSimplex::collect_breakpoints(double sign) {
  breakpoints_.clear();
  for (LpVariable v : variables()) {
    if (alpha_[v] == 0.0 || status_[v] == kBasic || lower_[v] == upper_[v]) continue;
    const double a = sign * alpha_[v];
    if (status_[v] == kAtLower && a < -pivot_tolerance_) {
      breakpoints_.push(std::max(d_[v], 0.0) / -a, v);
    } else if (status_[v] == kAtUpper && a > pivot_tolerance_) {
      breakpoints_.push(std::max(-d_[v], 0.0) / a, v);
    }
  }
  breakpoints_.start();
}

// Bound-flipping ratio test: boxed variables are flipped past their breakpoints while the dual
// slope stays positive; then Harris picks the entering variable.
DualSimplex::Entering DualSimplex::ratio_test(const Leaving& leaving) {
  collect_breakpoints(leaving.sign);
  flipped_.clear();
  double slope = leaving.infeasibility;
  for (std::size_t at = 0; breakpoints_.have(at); ++at) {
    const LpVariable v = breakpoints_[at].variable;
    const double width = upper_[v] - lower_[v];
    const double drop = std::abs(alpha_[v]) * width;
    if (!(std::isfinite(width) && slope - drop > primal_tolerance_)) return harris_choice(at);
    slope -= drop;
    flipped_.push_back(v);
  }
  return {};
}

// Harris: among the breakpoints from `first` whose ratio is within the dual tolerance, the
// largest pivot. Breakpoints with ratios below the chosen one end dual infeasible by at most the
// tolerance; they are not flipped, so the primal step keeps its direction.
DualSimplex::Entering DualSimplex::harris_choice(std::size_t first) {
  double bound = kLpInfinity;
  for (std::size_t t = first; breakpoints_.have(t); ++t) {
    const double a = std::abs(alpha_[breakpoints_[t].variable]);
    bound = std::min(bound, breakpoints_[t].ratio + dual_tolerance_ / a);
    if (breakpoints_[t].ratio > bound) break;
  }
  Entering entering;
  double best = 0;
  for (std::size_t t = first; t < breakpoints_.num_ordered() && breakpoints_[t].ratio <= bound;
       ++t) {
    const double a = std::abs(alpha_[breakpoints_[t].variable]);
    if (a > best) {
      best = a;
      entering.variable = breakpoints_[t].variable;
      entering.step = breakpoints_[t].ratio;
    }
  }
  return entering;
}

// The pivot element from the column (B^{-1} a_q)_p must match the row's alpha_q and be large.
bool DualSimplex::pivot_agrees(const Leaving& leaving, const Entering& entering) const {
  const double fp = column_[leaving.variable];
  const double aq = alpha_[entering.variable];
  return !(std::abs(fp - aq) > 1e-7 * (1.0 + std::abs(fp)) || std::abs(fp) < pivot_tolerance_);
}

// Dual step: d_j += theta_d * alpha_j on the nonbasics, y moves along the leaving row.
void DualSimplex::update_duals(double theta_d) {
  for (LpVariable v : variables())
    if (status_[v] != kBasic) d_[v] += theta_d * alpha_[v];
  for (KernelRow r : row_slots()) y_[tight_rows_[r]] -= theta_d * rho_[r];
  if (rho_extra_row_ != kNoLpRow) y_[rho_extra_row_] += theta_d;
}

double DualSimplex::compute_tau() {
  LpRowVector<double>& rho_rows = work_rho_rows_;
  std::fill(rho_rows.begin(), rho_rows.end(), 0.0);
  double rho_norm = 0;
  for (KernelRow r : row_slots()) {
    rho_rows[tight_rows_[r]] = rho_[r];
    rho_norm += rho_[r] * rho_[r];
  }
  if (rho_extra_row_ != kNoLpRow) {
    rho_rows[rho_extra_row_] = -1.0;
    rho_norm += 1.0;
  }
  ftran_rows(rho_rows, work_tau_);
  return rho_norm;
}

// x_B -= theta_p * B^{-1} a_q and the Forrest-Goldfarb update of the DSE weights.
void DualSimplex::update_basic_values(LpVariable leaving, double pivot, double theta_p,
                                      double rho_norm) {
  const LpVariableVector<double>& tau = work_tau_;
  auto update = [&](LpVariable b) {
    if (b == leaving) return;
    const double f = column_[b];
    if (f == 0.0) return;
    x_[b] -= theta_p * f;
    const double ratio = f / pivot;
    weight_[b] = std::max(weight_[b] - 2.0 * ratio * tau[b] + ratio * ratio * rho_norm,
                          1e-6 + ratio * ratio);
  };
  for (ColumnIndex j : basic_columns_) update(structural(j));
  for (LpRow i : rows())
    if (!is_tight(i)) update(logical(i));
}

void DualSimplex::pivot(const Leaving& leaving, const Entering& entering) {
  const LpVariable p = leaving.variable;
  const LpVariable q = entering.variable;
  const double fp = column_[p];
  // The leaving variable gets reduced cost s * step.
  const double theta_d = leaving.sign * entering.step;
  update_duals(theta_d);
  const double rho_norm = compute_tau();  // before the basis changes
  // Primal: bound flips, then the step of the entering variable.
  apply_bound_flips(flipped_);
  const double theta_p = (x_[p] - leaving.target) / fp;
  update_basic_values(p, fp, theta_p, rho_norm);
  x_[q] += theta_p;
  weight_[q] = std::max(rho_norm / (fp * fp), 1e-6);
  x_[p] = leaving.target;
  d_[p] = theta_d;
  d_[q] = 0.0;
  status_[p] = leaving.to_lower ? kAtLower : kAtUpper;
  if (lower_[p] == upper_[p]) status_[p] = kAtLower;
  status_[q] = kBasic;
  update_kernel(p, q);
}

LpStatus DualSimplex::solve(const LpSolveLimits& limits) {
  prepare_solve();
  std::int64_t iterations = 0;
  int trouble = 0;
  bool confirmed = false;
  for (;;) {
    if (const std::optional<LpStatus> stop = limit_reached(limits, iterations)) return *stop;
    double infeasibility = 0;
    const LpVariable p = choose_leaving(infeasibility);
    if (p == kNoLpVariable) {
      if (since_refactor_ > 0 && !confirmed) {  // recompute x_B: no drift from the updates
        compute_primal();
        confirmed = true;
        if (choose_leaving(infeasibility) != kNoLpVariable) continue;
      }
      return LpStatus::kOptimal;
    }
    confirmed = false;
    const Leaving leaving = leaving_move(p, infeasibility);
    compute_pivot_row(p);
    const Entering entering = ratio_test(leaving);
    if (entering.variable == kNoLpVariable) {
      if (ray_proves_infeasibility(leaving.sign)) return LpStatus::kInfeasible;
      if (!restart_after_trouble(trouble)) return LpStatus::kNumericalTrouble;
      continue;
    }
    ftran_column(entering.variable);
    if (!pivot_agrees(leaving, entering)) {
      if (!restart_after_trouble(trouble)) return LpStatus::kNumericalTrouble;
      continue;
    }
    pivot(leaving, entering);
    ++iterations;
    ++total_iterations_;
    if (++since_refactor_ >= refactor_interval_) {
      refactor_or_reset();
      make_dual_feasible();
    }
  }
}

// The state a Snapshot keeps besides K^{-1}, as (snapshot field, simplex member) pairs: the
// one list that save() and restore() both walk.
template <class SnapshotRef, class SimplexRef, class Assign>
void DualSimplex::for_each_saved_field(SnapshotRef& s, SimplexRef& lp, Assign assign) {
  assign(s.status, lp.status_);
  assign(s.x, lp.x_);
  assign(s.d, lp.d_);
  assign(s.weight, lp.weight_);
  assign(s.cost, lp.cost_);
  assign(s.lower, lp.lower_);
  assign(s.upper, lp.upper_);
  assign(s.y, lp.y_);
  assign(s.basic_columns, lp.basic_columns_);
  assign(s.tight_rows, lp.tight_rows_);
  assign(s.column_slot, lp.column_slot_);
  assign(s.row_slot, lp.row_slot_);
  assign(s.since_refactor, lp.since_refactor_);
}

void DualSimplex::save(Snapshot& s) const {
  for_each_saved_field(s, *this, [](auto& saved, const auto& member) { saved = member; });
  const auto k = static_cast<std::size_t>(kernel_size());
  s.kinv.resize(k * k);
  copy_square(kinv_, cap_, s.kinv, k, k);
}

void DualSimplex::restore(const Snapshot& s) {
  if (s.status.size() != status_.size())
    throw std::logic_error("internal: dual simplex snapshot from before add_rows restored");
  for_each_saved_field(s, *this, [](const auto& saved, auto& member) { member = saved; });
  const auto k = static_cast<std::size_t>(kernel_size());
  copy_square(s.kinv, k, kinv_, cap_, k);
}

}  // namespace osvp
