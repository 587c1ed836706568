#include "solvers/independence_bound.hpp"

#include <algorithm>
#include <bit>

namespace osvp {
namespace {

bool any(const std::vector<std::uint64_t>& bits) {
  return std::any_of(bits.begin(), bits.end(), [](std::uint64_t w) { return w != 0; });
}

std::int32_t count(const std::vector<std::uint64_t>& bits) {
  std::int32_t c = 0;
  for (std::uint64_t w : bits) c += std::popcount(w);
  return c;
}

std::int32_t count_and(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  std::int32_t c = 0;
  for (std::size_t k = 0; k < a.size(); ++k) c += std::popcount(a[k] & b[k]);
  return c;
}

std::int32_t first(const std::vector<std::uint64_t>& bits) {
  for (std::size_t k = 0; k < bits.size(); ++k)
    if (bits[k] != 0) return static_cast<std::int32_t>(64 * k) + std::countr_zero(bits[k]);
  return -1;
}

void clear(std::vector<std::uint64_t>& bits, std::int32_t j) {
  bits[static_cast<std::size_t>(j) / 64] &= ~(std::uint64_t{1} << (j % 64));
}

void set(std::vector<std::uint64_t>& bits, std::int32_t j) {
  bits[static_cast<std::size_t>(j) / 64] |= std::uint64_t{1} << (j % 64);
}

bool test(const std::vector<std::uint64_t>& bits, std::int32_t j) {
  return (bits[static_cast<std::size_t>(j) / 64] >> (j % 64)) & 1U;
}

}  // namespace

ConflictIndependence::ConflictIndependence(const Instance& model)
    : n_(model.num_columns()), words_((static_cast<std::size_t>(model.num_columns()) + 63) / 64) {
  adjacent_.assign(static_cast<std::size_t>(n_), Bits(words_, 0));
  for (const auto& [a, b] : model.conflicts) {
    set(adjacent_[static_cast<std::size_t>(a.value())], b.value());
    set(adjacent_[static_cast<std::size_t>(b.value())], a.value());
  }
}

std::int32_t ConflictIndependence::clique_cover_bound(const Bits& candidates,
                                                      std::int32_t enough) const {
  // Greedy: each clique starts at the first remaining vertex and takes, in index order, every
  // remaining vertex adjacent to all of the clique so far.
  Bits rest = candidates;
  std::int32_t cliques = 0;
  Bits grow(words_);
  while (cliques < enough && any(rest)) {
    const std::int32_t u = first(rest);
    clear(rest, u);
    for (std::size_t k = 0; k < words_; ++k) grow[k] = rest[k] & adjacent_[u][k];
    while (any(grow)) {
      const std::int32_t w = first(grow);
      clear(rest, w);
      for (std::size_t k = 0; k < words_; ++k) grow[k] &= adjacent_[w][k];
    }
    ++cliques;
  }
  return cliques;
}

bool ConflictIndependence::search(const Bits& candidates, std::int32_t size,
                                  std::int32_t target) const {
  if (size >= target) return true;
  if (++nodes_ > budget_) {
    out_of_budget_ = true;
    return false;
  }
  const std::int32_t need = target - size;
  if (count(candidates) < need || clique_cover_bound(candidates, need) < need) return false;
  // A vertex of least degree among the candidates: every maximal independent set holds it or
  // one of its neighbours.
  std::int32_t v = -1, least = n_ + 1;
  for (std::size_t k = 0; k < words_; ++k) {
    for (std::uint64_t w = candidates[k]; w != 0; w &= w - 1) {
      const auto j = static_cast<std::int32_t>(64 * k) + std::countr_zero(w);
      const std::int32_t d = count_and(adjacent_[static_cast<std::size_t>(j)], candidates);
      if (d < least) {
        least = d;
        v = j;
      }
    }
  }
  Bits rest = candidates;
  Bits branch = adjacent_[static_cast<std::size_t>(v)];
  for (std::size_t k = 0; k < words_; ++k) branch[k] &= candidates[k];
  set(branch, v);
  Bits child(words_);
  while (any(branch)) {
    // v first, then its neighbours; each tried vertex leaves the later branches.
    const std::int32_t u = test(branch, v) ? v : first(branch);
    clear(branch, u);
    for (std::size_t k = 0; k < words_; ++k)
      child[k] = rest[k] & ~adjacent_[static_cast<std::size_t>(u)][k];
    clear(child, u);
    if (search(child, size + 1, target)) return true;
    if (out_of_budget_) return false;
    clear(rest, u);
  }
  return false;
}

std::optional<bool> ConflictIndependence::holds_independent_set(
    std::span<const ColumnIndex> columns, std::int32_t target, std::int64_t node_budget) const {
  Bits candidates(words_, 0);
  for (ColumnIndex j : columns) set(candidates, j.value());
  budget_ = nodes_ + node_budget;
  out_of_budget_ = false;
  const bool found = search(candidates, 0, target);
  if (out_of_budget_) return std::nullopt;
  return found;
}

IndependenceCheck check_row_independence(const Instance& model, std::int64_t node_budget_per_row) {
  IndependenceCheck out;
  if (model.conflicts.empty()) return out;
  const ConflictIndependence graph(model);
  const auto n = static_cast<std::size_t>(model.num_columns());
  std::vector<char> fixed(n, 0), out_of_play(n, 0), touched(n, 0);
  for (ColumnIndex j : model.fixed_columns) fixed[static_cast<std::size_t>(j.value())] = 1;
  for (const auto& [a, b] : model.conflicts) {
    if (fixed[static_cast<std::size_t>(a.value())])
      out_of_play[static_cast<std::size_t>(b.value())] = 1;
    if (fixed[static_cast<std::size_t>(b.value())])
      out_of_play[static_cast<std::size_t>(a.value())] = 1;
    touched[static_cast<std::size_t>(a.value())] = touched[static_cast<std::size_t>(b.value())] = 1;
  }
  std::vector<ColumnIndex> free_columns;
  for (RowIndex i : index_range<RowIndex>(model.num_rows())) {
    std::int32_t need = model.demand[i];
    free_columns.clear();
    bool any_conflict = false;
    for (ColumnIndex j : model.matrix.columns_of(i)) {
      const auto k = static_cast<std::size_t>(j.value());
      if (fixed[k]) {
        --need;
      } else if (!out_of_play[k]) {
        free_columns.push_back(j);
        any_conflict = any_conflict || touched[k];
      }
    }
    if (need <= 0) continue;
    if (static_cast<std::int32_t>(free_columns.size()) < need) {
      out.infeasible_row = i;
      break;
    }
    if (!any_conflict || free_columns.size() > static_cast<std::size_t>(kMaxIndependenceColumns))
      continue;
    ++out.rows_checked;
    const std::optional<bool> holds =
        graph.holds_independent_set(free_columns, need, node_budget_per_row);
    if (!holds) {
      ++out.rows_undecided;
    } else if (!*holds) {
      out.infeasible_row = i;
      break;
    }
  }
  out.nodes = graph.nodes();
  return out;
}

}  // namespace osvp
