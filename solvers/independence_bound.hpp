// Row independence bounds: how many columns of one row a selection without conflicts can hold.
//
// Model: rows i with column sets J_i and demands d_i, a conflict graph G on the columns
// (x_a + x_b <= 1 for every edge). Every feasible selection X is an independent set of G, so
// |X cap J_i| <= alpha(G[J_i]), the independence number of the row's induced conflict graph.
// A row with alpha(G[J_i]) < d_i therefore proves the model infeasible; it is a proof, found by
// exact combinatorial search, never a floating-point opinion.
//
// Why it is worth having beside the LP: the LP with clique rows bounds |X cap J_i| by a
// fractional clique cover of G[J_i], which exceeds alpha on odd holes (a 5-cycle: 2.5 against
// 2). Neighbouring views on a hemisphere form exactly such rings, so at the beta just above the
// largest feasible one a single voxel often already forbids its alpha views, and this check
// proves in microseconds what branch-and-bound proves in hundreds of LP solves.
//
// Method: per row, a branch-and-bound for an independent set of size `target` on bitsets:
// branching on the closed neighbourhood of a vertex of least degree (every maximal independent
// set holds that vertex or one of its neighbours), pruned by a greedy clique cover of the
// candidates (an independent set takes at most one vertex per clique). It stops as soon as it
// holds `target` vertices. Cost: O(|J_i| * words) per search node; rows of view planning (at
// most 144 columns, demands <= 7) take microseconds each. Rows with more than
// kMaxIndependenceColumns columns are skipped (no claim is made for them).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "instances/instance.hpp"

namespace osvp {

inline constexpr std::int32_t kMaxIndependenceColumns = 512;

// The conflict graph of a model as adjacency bitsets, and independent-set searches inside it.
class ConflictIndependence {
 public:
  explicit ConflictIndependence(const Instance& model);

  // True when `columns` (distinct) contain an independent set of `target` columns; a search that
  // exceeds `node_budget` nodes returns nullopt (undecided).
  [[nodiscard]] std::optional<bool> holds_independent_set(std::span<const ColumnIndex> columns,
                                                          std::int32_t target,
                                                          std::int64_t node_budget) const;

  [[nodiscard]] std::int64_t nodes() const { return nodes_; }

 private:
  using Bits = std::vector<std::uint64_t>;
  bool search(const Bits& candidates, std::int32_t size, std::int32_t target) const;
  std::int32_t clique_cover_bound(const Bits& candidates, std::int32_t enough) const;

  std::int32_t n_ = 0;
  std::size_t words_ = 0;
  std::vector<Bits> adjacent_;  // adjacent_[j]: j's conflict neighbours
  mutable std::int64_t nodes_ = 0, budget_ = 0;
  mutable bool out_of_budget_ = false;
};

struct IndependenceCheck {
  std::optional<RowIndex> infeasible_row;  // a row whose columns hold no d_i independent ones
  std::int32_t rows_checked = 0;           // rows searched (others were skipped or trivial)
  std::int32_t rows_undecided = 0;         // searches that ran out of their node budget
  std::int64_t nodes = 0;
};

// Searches every row with conflicts among its columns; stops at the first infeasible row.
// Fixed columns of the model count as already in every selection (their conflict neighbours
// are out, and they count towards each of their rows' demands).
IndependenceCheck check_row_independence(const Instance& model,
                                         std::int64_t node_budget_per_row = 20000);

}  // namespace osvp
