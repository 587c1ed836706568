#include "solvers/symmetry.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

#include "instances/base/deadline.hpp"

namespace osvp {
namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finalizer: a label-independent hash
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::int32_t colour_of(std::span<const std::int32_t> colours, std::int32_t j) {
  return colours.empty() ? 0 : colours[static_cast<std::size_t>(j)];
}

// The model as a coloured graph: vertices 0..n-1 are columns, n..n+m-1 rows.
struct ModelGraph {
  std::int32_t n = 0, vertices = 0;
  std::vector<std::int64_t> start;
  std::vector<std::int32_t> adjacent;
  std::vector<std::int32_t> initial;  // canonical initial colours

  ModelGraph(const Instance& model, std::span<const std::int32_t> column_colours) {
    n = model.num_columns();
    const std::int32_t m = model.num_rows();
    vertices = n + m;
    std::vector<std::vector<std::int32_t>> conflict(static_cast<std::size_t>(n));
    for (const auto& [a, b] : model.conflicts) {
      conflict[static_cast<std::size_t>(a.value())].push_back(b.value());
      conflict[static_cast<std::size_t>(b.value())].push_back(a.value());
    }
    start.assign(static_cast<std::size_t>(vertices) + 1, 0);
    for (ColumnIndex j : index_range<ColumnIndex>(n)) {
      const std::size_t k = static_cast<std::size_t>(j.value());
      start[k + 1] =
          start[k] + static_cast<std::int64_t>(model.matrix.rows_of(j).size() + conflict[k].size());
      for (RowIndex i : model.matrix.rows_of(j)) adjacent.push_back(n + i.value());
      for (std::int32_t b : conflict[k]) adjacent.push_back(b);
    }
    for (RowIndex i : index_range<RowIndex>(m)) {
      const std::size_t k = static_cast<std::size_t>(n + i.value());
      start[k + 1] = start[k] + model.matrix.row_size(i);
      for (ColumnIndex j : model.matrix.columns_of(i)) adjacent.push_back(j.value());
    }
    // Initial colours: the rank of (kind, caller's colour, cost, fixed) or (kind, demand).
    using Key = std::tuple<int, std::int64_t, double, int>;
    std::vector<Key> keys(static_cast<std::size_t>(vertices));
    for (ColumnIndex j : index_range<ColumnIndex>(n))
      keys[static_cast<std::size_t>(j.value())] =
          Key{0, colour_of(column_colours, j.value()), model.cost[j], model.is_fixed(j) ? 1 : 0};
    for (RowIndex i : index_range<RowIndex>(m))
      keys[static_cast<std::size_t>(n + i.value())] = Key{1, model.demand[i], 0.0, 0};
    std::vector<Key> distinct = keys;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    initial.resize(static_cast<std::size_t>(vertices));
    for (std::size_t v = 0; v < keys.size(); ++v)
      initial[v] = static_cast<std::int32_t>(
          std::lower_bound(distinct.begin(), distinct.end(), keys[v]) - distinct.begin());
  }
};

// A partition of the vertices by colour 0..count-1 (canonical: the same colour ids whatever
// the vertex labels).
struct Partition {
  std::vector<std::int32_t> colour;
  std::int32_t count = 0;
};

class Refiner {
 public:
  Refiner(const ModelGraph& g, const Deadline& clock) : g_(g), clock_(clock) {}

  // Splits cells by the hashed multiset of neighbour colours until the partition is stable.
  // When the clock runs out it stops early and sets aborted(): the partition is then not
  // stable, so nothing may be compared with it any more.
  void refine(Partition& p) {
    ++refinements_;
    const auto vertices = static_cast<std::size_t>(g_.vertices);
    signature_.resize(vertices);
    order_.resize(vertices);
    for (;;) {
      for (std::size_t v = 0; v < vertices; ++v) {
        std::uint64_t acc = 0;
        for (std::int64_t e = g_.start[v]; e < g_.start[v + 1]; ++e)
          acc +=
              mix(static_cast<std::uint64_t>(p.colour[static_cast<std::size_t>(g_.adjacent[e])]));
        signature_[v] = {p.colour[v], acc};
      }
      std::iota(order_.begin(), order_.end(), 0);
      std::sort(order_.begin(), order_.end(), [&](std::int32_t a, std::int32_t b) {
        return signature_[static_cast<std::size_t>(a)] < signature_[static_cast<std::size_t>(b)];
      });
      std::int32_t count = 0;
      for (std::size_t k = 0; k < vertices; ++k) {
        const auto v = static_cast<std::size_t>(order_[k]);
        if (k > 0 && signature_[v] != signature_[static_cast<std::size_t>(order_[k - 1])]) ++count;
        p.colour[v] = count;
      }
      ++count;
      if (count == p.count) return;
      p.count = count;
      if (clock_.expired()) {
        aborted_ = true;
        return;
      }
    }
  }

  void individualize(Partition& p, std::int32_t vertex) {
    p.colour[static_cast<std::size_t>(vertex)] = p.count++;
    refine(p);
  }

  [[nodiscard]] std::int64_t refinements() const { return refinements_; }
  [[nodiscard]] bool aborted() const { return aborted_; }

 private:
  const ModelGraph& g_;
  const Deadline& clock_;
  bool aborted_ = false;
  std::vector<std::pair<std::int32_t, std::uint64_t>> signature_;
  std::vector<std::int32_t> order_;
  std::int64_t refinements_ = 0;
};

// Checks candidate permutations exactly against the model.
class AutomorphismCheck {
 public:
  AutomorphismCheck(const Instance& model, std::span<const std::int32_t> colours)
      : model_(model), colours_(colours.begin(), colours.end()) {
    rows_ = rows_under(nullptr);
    conflicts_ = conflicts_under(nullptr);
  }

  [[nodiscard]] bool operator()(std::span<const std::int32_t> image) const {
    const std::int32_t n = model_.num_columns();
    if (static_cast<std::int32_t>(image.size()) != n) return false;
    std::vector<char> hit(static_cast<std::size_t>(n), 0);
    for (ColumnIndex j : index_range<ColumnIndex>(n)) {
      const std::int32_t g = image[static_cast<std::size_t>(j.value())];
      if (g < 0 || g >= n || hit[static_cast<std::size_t>(g)]) return false;
      hit[static_cast<std::size_t>(g)] = 1;
      const ColumnIndex gj(g);
      if (model_.cost[gj] != model_.cost[j] || model_.is_fixed(gj) != model_.is_fixed(j) ||
          colour_of(colours_, g) != colour_of(colours_, j.value()))
        return false;
    }
    return rows_under(image.data()) == rows_ && conflicts_under(image.data()) == conflicts_;
  }

 private:
  using Row = std::pair<std::int32_t, std::vector<std::int32_t>>;  // demand, sorted columns

  [[nodiscard]] std::vector<Row> rows_under(const std::int32_t* image) const {
    std::vector<Row> rows;
    rows.reserve(static_cast<std::size_t>(model_.num_rows()));
    for (RowIndex i : index_range<RowIndex>(model_.num_rows())) {
      Row r{model_.demand[i], {}};
      for (ColumnIndex j : model_.matrix.columns_of(i))
        r.second.push_back(image ? image[j.value()] : j.value());
      std::sort(r.second.begin(), r.second.end());
      rows.push_back(std::move(r));
    }
    std::sort(rows.begin(), rows.end());
    return rows;
  }
  [[nodiscard]] std::vector<std::pair<std::int32_t, std::int32_t>> conflicts_under(
      const std::int32_t* image) const {
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (const auto& [a, b] : model_.conflicts) {
      std::int32_t x = image ? image[a.value()] : a.value();
      std::int32_t y = image ? image[b.value()] : b.value();
      pairs.emplace_back(std::min(x, y), std::max(x, y));
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  }

  const Instance& model_;
  std::vector<std::int32_t> colours_;
  std::vector<Row> rows_;
  std::vector<std::pair<std::int32_t, std::int32_t>> conflicts_;
};

class UnionFind {
 public:
  explicit UnionFind(std::int32_t n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::int32_t find(std::int32_t x) {
    while (parent_[static_cast<std::size_t>(x)] != x) {
      auto& p = parent_[static_cast<std::size_t>(x)];
      p = parent_[static_cast<std::size_t>(p)];
      x = p;
    }
    return x;
  }
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

 private:
  std::vector<std::int32_t> parent_;
};

class GeneratorSearch {
 public:
  GeneratorSearch(const Instance& model, std::span<const std::int32_t> colours,
                  const SymmetryOptions& options)
      : options_(options),
        clock_(options.time_limit_seconds, options.interrupt),
        graph_(model, colours),
        refiner_(graph_, clock_),
        check_(model, colours),
        orbits_(graph_.n) {}

  SymmetryGroup run() {
    Partition p{graph_.initial, 0};
    p.count = graph_.initial.empty()
                  ? 0
                  : *std::max_element(graph_.initial.begin(), graph_.initial.end()) + 1;
    refiner_.refine(p);
    // The first path. Without it no leaf can be compared: out of budget, no generators.
    for (;;) {
      if (out_of_budget()) return result();
      const std::int32_t cell = first_column_cell(p);
      if (cell < 0) break;
      levels_.push_back(Level{p, cell, first_column_of(p, cell), cell_sizes(p)});
      refiner_.individualize(p, levels_.back().vertex);
    }
    leaf_sizes_ = cell_sizes(p);
    column_of_leaf_colour_.assign(static_cast<std::size_t>(p.count), -1);
    for (std::int32_t j = 0; j < graph_.n; ++j)
      column_of_leaf_colour_[static_cast<std::size_t>(p.colour[static_cast<std::size_t>(j)])] = j;
    for (std::size_t l = levels_.size(); l-- > 0 && !out_of_budget();) {
      const Level& level = levels_[l];
      for (std::int32_t w = 0; w < graph_.n && !out_of_budget(); ++w) {
        if (w == level.vertex || level.partition.colour[static_cast<std::size_t>(w)] != level.cell)
          continue;
        if (orbits_.find(w) == orbits_.find(level.vertex)) continue;
        Partition q = level.partition;
        refiner_.individualize(q, w);
        if (!out_of_budget()) descend(q, l);
      }
    }
    return result();
  }

 private:
  // The generators found so far: each one verified, so they generate a subgroup even when the
  // search stopped early.
  SymmetryGroup result() {
    SymmetryGroup group;
    group.generators = std::move(generators_);
    group.complete = !out_of_budget();
    group.refinements = refiner_.refinements();
    group.orbit.resize(static_cast<std::size_t>(graph_.n));
    for (std::int32_t j = 0; j < graph_.n; ++j)
      group.orbit[static_cast<std::size_t>(j)] = orbits_.find(j);
    return group;
  }

  struct Level {
    Partition partition;  // before this level's individualization
    std::int32_t cell = -1;
    std::int32_t vertex = -1;
    std::vector<std::int32_t> sizes;  // cell sizes of `partition`
  };

  [[nodiscard]] bool out_of_budget() const {
    return refiner_.aborted() || refiner_.refinements() >= options_.max_refinements ||
           clock_.expired();
  }

  // The smallest colour of a column cell with more than one column, or -1.
  [[nodiscard]] std::int32_t first_column_cell(const Partition& p) const {
    std::vector<std::int32_t> count(static_cast<std::size_t>(p.count), 0);
    for (std::int32_t j = 0; j < graph_.n; ++j)
      ++count[static_cast<std::size_t>(p.colour[static_cast<std::size_t>(j)])];
    for (std::int32_t c = 0; c < p.count; ++c)
      if (count[static_cast<std::size_t>(c)] > 1) return c;
    return -1;
  }
  [[nodiscard]] std::int32_t first_column_of(const Partition& p, std::int32_t cell) const {
    for (std::int32_t j = 0; j < graph_.n; ++j)
      if (p.colour[static_cast<std::size_t>(j)] == cell) return j;
    return -1;
  }
  [[nodiscard]] static std::vector<std::int32_t> cell_sizes(const Partition& p) {
    std::vector<std::int32_t> sizes(static_cast<std::size_t>(p.count), 0);
    for (std::int32_t c : p.colour) ++sizes[static_cast<std::size_t>(c)];
    return sizes;
  }

  // q: the partition after individualizing at level l. Searches below it for a leaf that maps
  // the first leaf by an automorphism; records it and returns true.
  bool descend(const Partition& q, std::size_t l) {
    const bool at_leaf = l + 1 == levels_.size();
    if (cell_sizes(q) != (at_leaf ? leaf_sizes_ : levels_[l + 1].sizes)) return false;
    if (at_leaf) return try_leaf(q);
    const std::int32_t cell = levels_[l + 1].cell;
    for (std::int32_t u = 0; u < graph_.n && !out_of_budget(); ++u) {
      if (q.colour[static_cast<std::size_t>(u)] != cell) continue;
      Partition r = q;
      refiner_.individualize(r, u);
      if (out_of_budget()) return false;
      if (descend(r, l + 1)) return true;
    }
    return false;
  }

  bool try_leaf(const Partition& q) {
    std::vector<std::int32_t> image(static_cast<std::size_t>(graph_.n), -1);
    for (std::int32_t j = 0; j < graph_.n; ++j) {
      const std::int32_t first =
          column_of_leaf_colour_[static_cast<std::size_t>(q.colour[static_cast<std::size_t>(j)])];
      if (first < 0) return false;
      image[static_cast<std::size_t>(first)] = j;
    }
    if (!check_(image)) return false;
    for (std::int32_t j = 0; j < graph_.n; ++j)
      orbits_.unite(j, image[static_cast<std::size_t>(j)]);
    generators_.push_back(std::move(image));
    return true;
  }

  SymmetryOptions options_;
  Deadline clock_;
  ModelGraph graph_;
  Refiner refiner_;
  AutomorphismCheck check_;
  UnionFind orbits_;
  std::vector<Level> levels_;
  std::vector<std::int32_t> leaf_sizes_, column_of_leaf_colour_;
  std::vector<std::vector<std::int32_t>> generators_;
};

}  // namespace

SymmetryGroup find_column_symmetries(const Instance& model,
                                     std::span<const std::int32_t> column_colours,
                                     const SymmetryOptions& options) {
  GeneratorSearch search(model, column_colours, options);
  return search.run();
}

bool is_column_automorphism(const Instance& model, std::span<const std::int32_t> column_colours,
                            std::span<const std::int32_t> image) {
  return AutomorphismCheck(model, column_colours)(image);
}

}  // namespace osvp
