// Symmetries of a model: permutations of the columns that map it onto itself, found by
// individualization and refinement (the scheme of McKay's nauty, without canonical labelling).
//
// An automorphism of the model is a permutation g of the columns such that every row, as the
// set {g(j) : j in row} with its demand, is again a row (as a multiset of rows), every conflict
// pair maps to a conflict pair, and g keeps costs, fixed columns and a caller's column colours.
// Its group acts on the solutions: x is feasible with cost C iff g(x) is. Steiner triple
// covering (stn27 ... stn243, the affine geometries AG(m, 3)) has groups of order beyond 10^9;
// branch-and-bound without symmetry handling explores every image of every subtree, which is
// why stn81 was out of reach (6.5 M nodes in 30 minutes without a proof).
//
// Method. The model is the coloured graph with a vertex per column and per row (column colour:
// cost, fixed, caller's colour; row colour: demand), incidence and conflict edges. Colour
// refinement splits cells by the multiset of neighbour colours until stable; a label-independent
// 64-bit multiset hash stands for the multiset, so a hash collision can only leave a partition
// coarser, never wrong. The first path individualizes the first vertex of the first non-singleton
// column cell until every column is a singleton (its leaf). For each level, deepest first, every
// vertex w of that level's cell not yet in the orbit of the first path's vertex (under the
// generators found so far, which all fix the path above) is individualized instead and the
// subtree searched, level by level in the same cells, for a leaf whose column correspondence
// with the first leaf is an automorphism; every candidate is verified against the model, so
// each generator is exact. A work budget (refinements) bounds the search; when it runs out the
// generators found so far still generate a subgroup, which is all orbital branching needs.
//
// Cost: on a model without symmetry the first refinement already separates every column (no
// search at all); the refinement is linear in the nonzeros per round.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "instances/instance.hpp"

namespace osvp {

struct SymmetryOptions {
  std::int64_t max_refinements = 20000;  // work budget of one generator search
  double time_limit_seconds = 2.0;
  const std::atomic<bool>* interrupt = nullptr;  // Ctrl-C stops the search like its limit
};

struct SymmetryGroup {
  // Generators: generators[g][j] is the image of column j.
  std::vector<std::vector<std::int32_t>> generators;
  // orbit[j]: the smallest column of j's orbit under the generated group.
  std::vector<std::int32_t> orbit;
  bool complete = true;  // false: the budget ran out (a subgroup)
  std::int64_t refinements = 0;
};

// The automorphisms of `model` that also keep `column_colours` (empty: all alike).
SymmetryGroup find_column_symmetries(const Instance& model,
                                     std::span<const std::int32_t> column_colours,
                                     const SymmetryOptions& options = {});

// True when `image` (image[j] of column j) is an automorphism of the model keeping the colours.
bool is_column_automorphism(const Instance& model, std::span<const std::int32_t> column_colours,
                            std::span<const std::int32_t> image);

}  // namespace osvp
