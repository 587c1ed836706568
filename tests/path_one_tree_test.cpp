// analysis/path/path_one_tree: the 1-tree bound against brute force and an independent Kruskal,
// and its propagation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "analysis/path/open_path.hpp"
#include "analysis/path/path_costs.hpp"
#include "analysis/path/path_one_tree.hpp"
#include "instances/base/random.hpp"
#include "tests/path_test_support.hpp"

namespace osvp {
namespace {

using Eigen::Vector3d;

TEST(PathOneTree, BoundIsValidForAnyMultipliers) {
  // L(pi) <= the optimum for arbitrary pi, not only at the ascent's end.
  Random random(5);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Points points = random_hemisphere(8, seed);
    const PathGeometry g = geometry(EdgeModel::kProtocol);
    const PathCosts c = PathCosts::from_points(points, g);
    const double optimum = brute_force_open_path(points, 2, g);
    const EdgeStates states(8, 2);
    for (int k = 0; k < 50; ++k) {
      std::vector<double> pi(8);
      for (double& p : pi) p = 4 * random.uniform() - 2;
      const OneTree tree = lightest_one_tree(c, states, pi);
      ASSERT_TRUE(tree.feasible);
      EXPECT_LE(tree.value, optimum + 1e-12);
      if (tree.is_tour()) {
        EXPECT_NEAR(tree.value, optimum, 1e-9);
      }
    }
  }
}

// Kruskal with the included edges first: an implementation independent of OneTreeBuilder's Prim.
double kruskal_one_tree_value(const PathCosts& c, const EdgeStates& s,
                              const std::vector<double>& pi, bool& feasible) {
  const std::int32_t n = c.size();
  struct E {
    int cls;
    double w;
    std::int32_t i, j;
  };
  std::vector<E> edges;
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j)
      if (s(i, j) != EdgeState::kExcluded)
        edges.push_back({s(i, j) == EdgeState::kIncluded ? 0 : 1, c(i, j) + pi[i] + pi[j], i, j});
  std::sort(edges.begin(), edges.end(),
            [](const E& a, const E& b) { return a.cls != b.cls ? a.cls < b.cls : a.w < b.w; });
  std::vector<std::int32_t> root(n), degree(n + 1, 0);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](std::int32_t v) {
    while (root[v] != v) v = root[v];
    return v;
  };
  double value = 0;
  std::int32_t used = 0;
  for (const E& e : edges) {
    const std::int32_t a = find(e.i), b = find(e.j);
    if (a == b) continue;
    root[a] = b;
    value += c(e.i, e.j);
    ++degree[e.i];
    ++degree[e.j];
    ++used;
  }
  feasible = used == n - 1;
  // The dummy: (dummy, start) and its included second edge, else the free one of least pi.
  std::int32_t second = -1;
  for (std::int32_t j = 0; j < n; ++j)
    if (j != s.start() && s(s.dummy(), j) == EdgeState::kIncluded) second = j;
  for (std::int32_t j = 0; j < n && second < 0; ++j) {
    if (j == s.start() || s(s.dummy(), j) != EdgeState::kFree) continue;
    std::int32_t best = j;
    for (std::int32_t k = j; k < n; ++k)
      if (k != s.start() && s(s.dummy(), k) == EdgeState::kFree && pi[k] < pi[best]) best = k;
    second = best;
  }
  if (second < 0) feasible = false;
  if (!feasible) return 0;
  ++degree[s.start()];
  ++degree[second];
  for (std::int32_t i = 0; i < n; ++i) value += pi[i] * (degree[i] - 2);
  return value;
}

TEST(PathOneTree, PrimWithFixedEdgesMatchesKruskal) {
  Random random(17);
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const std::int32_t n = 5 + static_cast<std::int32_t>(seed % 8);
    const PathCosts c =
        PathCosts::from_points(random_hemisphere(n, seed), geometry(EdgeModel::kProtocol));
    EdgeStates s(n, 0);
    for (int k = 0; k < n; ++k) {  // random fixings, kept only while consistent
      EdgeStates trial = s;
      const auto i = static_cast<std::int32_t>(random.below(n + 1));
      const auto j = static_cast<std::int32_t>(random.below(n + 1));
      if (i == j || (i == n && j == 0) || (j == n && i == 0)) continue;
      trial.set(i, j, random.uniform() < 0.4 ? EdgeState::kIncluded : EdgeState::kExcluded);
      if (trial.propagate()) s = trial;
    }
    std::vector<double> pi(n);
    for (double& p : pi) p = random.uniform() - 0.5;
    bool feasible = false;
    const double expected = kruskal_one_tree_value(c, s, pi, feasible);
    const OneTree tree = lightest_one_tree(c, s, pi);
    ASSERT_EQ(tree.feasible, feasible) << "seed " << seed;
    if (!feasible) continue;
    ++compared;
    EXPECT_NEAR(tree.value, expected, 1e-12) << "seed " << seed;
    for (std::int32_t v = 0; v < n; ++v)  // every included edge is in the tree
      for (std::int32_t u = 0; u < n; ++u)
        if (s(v, u) == EdgeState::kIncluded) {
          EXPECT_TRUE(tree.parent[v] == u || tree.parent[u] == v);
        }
  }
  EXPECT_GT(compared, 100);
}

TEST(PathOneTree, PropagationFindsForcedEdgesAndSubtours) {
  EdgeStates s(4, 0);  // views 0..3, dummy 4, (4, 0) included
  s.set(1, 2, EdgeState::kIncluded);
  s.set(2, 3, EdgeState::kIncluded);
  ASSERT_TRUE(s.propagate());
  EXPECT_EQ(s(1, 3), EdgeState::kExcluded);  // would close the subtour 1-2-3
  EXPECT_EQ(s(2, 0), EdgeState::kExcluded);  // 2 is saturated
  EXPECT_EQ(s(2, 4), EdgeState::kExcluded);
  EdgeStates t(4, 0);
  t.set(1, 2, EdgeState::kIncluded);
  t.set(2, 3, EdgeState::kIncluded);
  t.set(1, 3, EdgeState::kIncluded);
  EXPECT_FALSE(t.propagate());  // a subtour
  EdgeStates u(3, 0);
  u.set(0, 1, EdgeState::kExcluded);
  u.set(0, 2, EdgeState::kExcluded);
  EXPECT_FALSE(u.propagate());  // view 0 keeps one allowed edge
}

}  // namespace
}  // namespace osvp
