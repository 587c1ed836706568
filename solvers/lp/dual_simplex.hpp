// A bounded dual simplex for the LP relaxations of covering models, built for branch-and-bound.
//
//   minimize c^T x   subject to   L_i <= (G x)_i <= U_i (rows),   l_j <= x_j <= u_j (columns)
//
// Why a dual simplex: after a bound change (a branch, a fixing) the optimal basis stays dual
// feasible, so a node re-optimizes from its parent's basis in a few pivots, and the dual
// objective only rises, so a node can stop as soon as its bound reaches the incumbent (cutoff).
//
// Why a kernel basis: with one logical r_i = G_i x per row, a basis holds k basic structurals
// and M - k basic logicals. Ordering the rows whose logical is nonbasic (the k tight rows) first,
//   B = [[K, 0], [G_{loose,S}, -I]],  K = G_{tight,S}  (k x k),
// so every solve needs only K^{-1}, k <= min(rows, columns): 144 for view planning whatever the
// number of voxel rows, 81 for Steiner 81, the number of rows for OR-Library. K^{-1} is kept
// dense and explicit, updated in O(k^2) per pivot (bordering when k grows or shrinks,
// Sherman-Morrison when a row or a column of K is replaced), and refactored with Eigen's LU
// every `refactor_interval` pivots.
//
// Pricing is dual steepest edge (exact weights after each refactor, Forrest-Goldfarb updates in
// between); the ratio test flips boxed variables (bound-flipping ratio test) and picks large
// pivots among near-ties (Harris); costs get a tiny seeded perturbation against dual degeneracy.
//
// Why bounds are "safe": a floating-point LP optimum is not a proof. For ANY row multipliers y
// (projected to their valid signs) the Lagrangian value
//   LB(y) = sum_i y_i [y_i > 0 ? L_i : U_i] + sum_j min(l_j (c_j - y^T G_j), u_j (c_j - y^T G_j))
// is a valid lower bound with the true costs; safe_lower_bound() evaluates it, so perturbation,
// cost shifting and round-off only cost tightness, never validity. Infeasibility is likewise
// accepted only when a Farkas ray is verified the same way.
//
// One iteration of solve(): pricing (choose_leaving), the pivot row (compute_pivot_row), the
// ratio test (ratio_test, harris_choice), the entering column (ftran_column) checked against the
// row (pivot_agrees), the update (pivot: duals, DSE weights, bound flips, x_B, kernel), and a
// refactorization every refactor_interval pivots. Cost per iteration: O(k^2 + n + m + the
// nonzeros of the tight rows and of the basic columns). Invariants between iterations: the basis is
// dual feasible (up to the tolerance), column_slot_ / row_slot_ are the inverses of basic_columns_
// / tight_rows_, and kinv_ holds K^{-1} for them. Indices are typed by their space (lp_index.hpp).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "instances/base/deadline.hpp"
#include "solvers/lp/breakpoint_queue.hpp"
#include "solvers/lp/lp_index.hpp"
#include "solvers/lp/lp_status.hpp"
#include "solvers/lp/sparse_lp.hpp"

namespace osvp {

struct LpSolveLimits {
  std::int64_t max_iterations = std::numeric_limits<std::int64_t>::max();
  double cutoff = kLpInfinity;  // stop once safe_lower_bound() >= cutoff
  const Deadline* deadline = nullptr;
};

class DualSimplex {
 public:
  explicit DualSimplex(SparseLp lp, std::uint64_t seed = 1);

  [[nodiscard]] std::int32_t num_columns() const { return n_; }
  [[nodiscard]] std::int32_t num_rows() const { return m_; }

  // Bound changes keep the basis; the next solve() re-optimizes from it.
  void set_column_bounds(ColumnIndex j, double lower, double upper);
  [[nodiscard]] double column_lower(ColumnIndex j) const { return lower_[structural(j)]; }
  [[nodiscard]] double column_upper(ColumnIndex j) const { return upper_[structural(j)]; }

  LpStatus solve(const LpSolveLimits& limits = {});

  // Appends rows (lazy constraints: `rows` has num_columns() columns, its costs and column
  // bounds are ignored). Each new row's logical enters the basis, so the basis stays dual
  // feasible and the next solve() re-optimizes from it (primal infeasible where a new row is
  // violated). Snapshots saved before the call cannot be restored after it. Cost: O(nonzeros)
  // to rebuild the column form, plus O(k * new nonzeros) for the new rows' DSE weights.
  void add_rows(const SparseLp& rows);

  // Primal values of the structurals (meaningful after kOptimal), by column.
  [[nodiscard]] std::span<const double> x() const {
    return {x_.raw().data(), static_cast<std::size_t>(n_)};
  }
  // Objective c^T x with the true costs at the current basic solution.
  [[nodiscard]] double primal_objective() const;
  // Valid lower bound on min c^T x over the current bounds, from the current duals (see header).
  [[nodiscard]] double safe_lower_bound() const;
  // Reduced costs c_j - y^T G_j of the structurals for the projected duals of safe_lower_bound():
  // x_j = 1 (resp. 0) raises that bound by at least max(0, d_j) (resp. max(0, -d_j)).
  [[nodiscard]] std::vector<double> safe_reduced_costs() const;
  [[nodiscard]] std::vector<double> row_duals() const;  // y, projected to valid signs, by row

  [[nodiscard]] std::int64_t iterations() const { return total_iterations_; }
  [[nodiscard]] std::int32_t kernel_size() const { return basic_columns_.size(); }

  // Snapshot of the basis, values and duals, to explore a branch and come back (strong branching).
  struct Snapshot;
  void save(Snapshot& snapshot) const;  // reuses the snapshot's storage
  void restore(const Snapshot& snapshot);

 private:
  enum : std::uint8_t { kBasic, kAtLower, kAtUpper };

  // The leaving variable of a pivot and the bound it violates (and moves to).
  struct Leaving {
    LpVariable variable;
    bool to_lower = false;  // below its lower bound
    double sign = 0;        // +1 to lower, -1 to upper: the direction of the dual ray
    double target = 0;      // the violated bound
    double infeasibility = 0;
  };
  // The ratio test's choice: the entering variable (kNoLpVariable if none) and the dual step.
  struct Entering {
    LpVariable variable = kNoLpVariable;
    double step = 0;
  };

  // Index spaces (lp_index.hpp).
  static LpVariable structural(ColumnIndex j) { return LpVariable(j.value()); }
  LpVariable logical(LpRow i) const { return LpVariable(n_ + i.value()); }
  bool is_structural(LpVariable v) const { return v.value() < n_; }
  static ColumnIndex column_of(LpVariable v) { return ColumnIndex(v.value()); }
  LpRow row_of_logical(LpVariable v) const { return LpRow(v.value() - n_); }
  bool is_tight(LpRow i) const { return row_slot_[i] != kNoKernelRow; }
  IndexRange<ColumnIndex> columns() const { return index_range<ColumnIndex>(n_); }
  IndexRange<LpRow> rows() const { return index_range<LpRow>(m_); }
  IndexRange<LpVariable> variables() const { return index_range<LpVariable>(n_ + m_); }
  IndexRange<KernelColumn> column_slots() const { return index_range<KernelColumn>(kernel_size()); }
  IndexRange<KernelRow> row_slots() const { return index_range<KernelRow>(kernel_size()); }
  // The logicals' part of a per-variable vector, by row (entry n + i).
  IndexedSpan<LpRow, double> logicals(LpVariableVector<double>& v) const {
    return IndexedSpan<LpRow, double>(v.raw().data() + n_);
  }
  SparseLine<ColumnIndex> row_entries(LpRow i) const;
  SparseLine<LpRow> column_entries(ColumnIndex j) const;
  IndexedSpan<KernelRow, double> kinv_line(KernelColumn c) {
    return IndexedSpan<KernelRow, double>(kinv_.data() +
                                          static_cast<std::size_t>(c.value()) * cap_);
  }
  IndexedSpan<KernelRow, const double> kinv_line(KernelColumn c) const {
    return IndexedSpan<KernelRow, const double>(kinv_.data() +
                                                static_cast<std::size_t>(c.value()) * cap_);
  }

  // Set-up and the matrix.
  void build_column_form();  // col_* from row_* (m_ rows)
  void size_for_rows();      // every per-variable and per-row array to n_ + m_ and m_
  // out[r] += (G_{i,S} K^{-1})[r] for every row slot r; false if row i has no basic structural.
  bool add_row_times_kinv(LpRow i, IndexedSpan<KernelRow, double> out) const;
  // DSE weight of the loose logical of row i (w: scratch).
  double loose_row_weight(LpRow i, IndexedVector<KernelRow, double>& w) const;
  void reset_to_slack_basis();

  // Refactorization: K^{-1} from scratch, then x, y, d (and the exact DSE weights).
  bool refactor(bool exact_weights);  // false if K is singular
  bool invert_kernel();               // false if K is singular
  void refactor_or_reset();           // refactor(false), or the slack basis if K is singular
  void compute_primal();
  void compute_duals();
  void compute_dse_weights();
  void make_dual_feasible();

  // The steps of solve(): status handling, pricing, ratio test, update.
  void prepare_solve();
  std::optional<LpStatus> limit_reached(const LpSolveLimits& limits, std::int64_t iterations) const;
  bool restart_after_trouble(int& trouble);  // false after the third restart
  LpVariable choose_leaving(double& infeasibility) const;
  Leaving leaving_move(LpVariable p, double infeasibility) const;
  void compute_pivot_row(LpVariable leaving);
  void collect_breakpoints(double sign);
  Entering ratio_test(const Leaving& leaving);
  Entering harris_choice(std::size_t first);
  bool pivot_agrees(const Leaving& leaving, const Entering& entering) const;
  void pivot(const Leaving& leaving, const Entering& entering);
  void update_duals(double theta_d);
  double compute_tau();  // work_tau_ = B^{-1} rho_full; returns |rho_full|^2
  void update_basic_values(LpVariable leaving, double pivot, double theta_p, double rho_norm);

  // Solves with B and the kernel updates.
  void ftran_column(LpVariable entering);
  void ftran_rows(const LpRowVector<double>& b, LpVariableVector<double>& out);
  void apply_bound_flips(const std::vector<LpVariable>& flipped);
  void update_kernel(LpVariable leaving, LpVariable entering);
  void kernel_grow(LpRow row, ColumnIndex column);
  void kernel_shrink(LpRow row, ColumnIndex column);
  void kernel_replace_column(ColumnIndex old_column, ColumnIndex new_column);
  void kernel_replace_row(LpRow old_row, LpRow new_row);

  // Bounds and certificates.
  double projected_dual(LpRow i, double y) const;  // y_i clipped to the sign row i allows
  double reduced_cost(ColumnIndex j, double cost, const LpRowVector<double>& y) const;
  bool ray_proves_infeasibility(double sign) const;
  double lagrangian_value(const LpRowVector<double>& y, bool costs) const;
  template <class SnapshotRef, class SimplexRef, class Assign>
  static void for_each_saved_field(SnapshotRef& s, SimplexRef& lp, Assign assign);
  double& kinv(KernelColumn c, KernelRow r) { return kinv_line(c)[r]; }
  double kinv(KernelColumn c, KernelRow r) const { return kinv_line(c)[r]; }

  std::int32_t n_ = 0;
  std::int32_t m_ = 0;
  std::size_t cap_ = 0;
  // Matrix in both orientations (offsets into the entry arrays are plain integers).
  std::vector<std::int64_t> row_start_, col_start_;
  std::vector<ColumnIndex> row_cols_;
  std::vector<LpRow> col_rows_;
  std::vector<double> row_vals_, col_vals_;
  // Per variable (n structurals, then m logicals).
  LpVariableVector<double> true_cost_, cost_, lower_, upper_, x_, d_, weight_;
  LpVariableVector<std::uint8_t> status_;
  // Kernel: basic structurals (column slots), tight rows (row slots), K^{-1}[col slot][row slot]
  // with stride cap_.
  IndexedVector<KernelColumn, ColumnIndex> basic_columns_;
  IndexedVector<KernelRow, LpRow> tight_rows_;
  ColumnVector<KernelColumn> column_slot_;
  LpRowVector<KernelRow> row_slot_;
  std::vector<double> kinv_;
  LpRowVector<double> y_;  // row duals (nonzero only on tight rows)
  // Work vectors of the current pivot.
  IndexedVector<KernelRow, double> rho_;  // per row slot
  LpRow rho_extra_row_ = kNoLpRow;        // the leaving logical's row, coefficient -1
  LpVariableVector<double> alpha_;        // pivot row over all variables (only nonbasic valid)
  LpVariableVector<double> column_;       // B^{-1} a_q over all variables (only basic valid)
  LpRowVector<double> work_rows_, work_flips_, work_rho_rows_;
  LpVariableVector<double> work_variables_, work_tau_;
  IndexedVector<KernelRow, double> work_kernel_rows_;
  IndexedVector<KernelColumn, double> work_kernel_columns_;
  std::vector<std::pair<KernelRow, double>> support_;
  std::vector<double> tight_values_;    // ftran_rows: b on the tight rows, by kernel row
  std::vector<double> tight_logicals_;  // ftran_rows: the tight rows' entries of `out`, kept
  BreakpointQueue breakpoints_;
  std::vector<LpVariable> flipped_;
  std::int64_t total_iterations_ = 0;
  std::int32_t since_refactor_ = 0;
  bool weights_exact_ = false;
  std::int32_t refactor_interval_ = 100;
  double primal_tolerance_ = 1e-9;
  double dual_tolerance_ = 1e-9;
  double pivot_tolerance_ = 1e-7;
};

struct DualSimplex::Snapshot {
  LpVariableVector<std::uint8_t> status;
  LpVariableVector<double> x, d, weight, cost, lower, upper;
  std::vector<double> kinv;  // k x k, stride k
  LpRowVector<double> y;
  IndexedVector<KernelColumn, ColumnIndex> basic_columns;
  IndexedVector<KernelRow, LpRow> tight_rows;
  ColumnVector<KernelColumn> column_slot;
  LpRowVector<KernelRow> row_slot;
  std::int32_t since_refactor = 0;
};

}  // namespace osvp
