// The Held-Karp (1-tree Lagrangian) lower bound for the open path with a fixed start.
//
// Open path -> tour: add a dummy node D = n joined to every view at cost 0. The open paths that
// start at s (and end anywhere) are exactly the Hamiltonian cycles of the n + 1 nodes that use
// the edge (D, s): s ... end D s, of the same length. The edge (D, s) is fixed in from the start.
//
// 1-tree (Held and Karp 1970, 1971), with D as the special node: a spanning tree of the n views
// plus two edges at D, (D, s) and one more. Every tour is a 1-tree, so the lightest 1-tree is a
// lower bound; with node penalties pi_i (multipliers of the degree-2 constraints, pi_D = 0) and
// weights w(i, j) = c(i, j) + pi_i + pi_j,
//     L(pi) = min over 1-trees T of w(T) - 2 sum_i pi_i = c(T*) + sum_i pi_i (deg_T*(i) - 2)
// bounds every tour for EVERY pi (tours have all degrees 2), so the bound is valid whether or
// not the ascent converged; only its strength depends on it. Subgradient ascent moves pi along
// deg - 2 with Polyak steps lambda (UB - L) / |g|^2, lambda halved when L stalls. Its limit, the
// Held-Karp bound, equals the subtour-elimination LP (with x(D, s) = 1): within ~1% of the
// optimum on most of these view sets, up to 2.6% measured on 60 of the 144 reference views (the
// free end and near-equal distances leave the LP room). If the lightest 1-tree at some pi has
// every degree 2 it
// is a tour, and L(pi) = its length: that tour is optimal for the (sub)problem.
//
// Branch-and-bound fixes edges included or excluded (EdgeStates); the 1-tree is then the
// lightest one containing every included and no excluded edge (OneTreeBuilder), still a
// relaxation of the subproblem's tours. Nothing here needs the triangle inequality.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "analysis/path/path_costs.hpp"
#include "instances/base/deadline.hpp"

namespace osvp {

enum class EdgeState : std::int8_t { kFree, kIncluded, kExcluded };

// Edge states of the (n + 1)-node graph, node n being the dummy.
class EdgeStates {
 public:
  EdgeStates(std::int32_t views, std::int32_t start);  // all free except (dummy, start) included
  [[nodiscard]] std::int32_t nodes() const { return nodes_; }
  [[nodiscard]] std::int32_t dummy() const { return nodes_ - 1; }
  [[nodiscard]] std::int32_t start() const { return start_; }
  [[nodiscard]] EdgeState operator()(std::int32_t i, std::int32_t j) const {
    return state_[static_cast<std::size_t>(i) * nodes_ + j];
  }
  [[nodiscard]] const EdgeState* row(std::int32_t i) const {
    return &state_[static_cast<std::size_t>(i) * nodes_];
  }
  void set(std::int32_t i, std::int32_t j, EdgeState s) {
    state_[static_cast<std::size_t>(i) * nodes_ + j] = s;
    state_[static_cast<std::size_t>(j) * nodes_ + i] = s;
  }
  // Consequences of the included edges, to a fixed point: a node with two included edges loses
  // its other edges; a node with only two allowed edges keeps both; the edge closing a path of
  // included edges into a cycle shorter than n + 1 nodes is excluded. False when the subproblem
  // has no tour (a node with more than two included or fewer than two allowed edges, a subtour).
  bool propagate();

 private:
  std::int32_t nodes_;
  std::int32_t start_;
  std::vector<EdgeState> state_;
};

struct OneTree {
  bool feasible = false;  // false: no 1-tree respects the edge states
  double value = -std::numeric_limits<double>::infinity();  // L(pi)
  std::vector<std::int32_t> parent;   // tree parent of each view, -1 for the root (the start)
  std::int32_t dummy_neighbour = -1;  // the dummy's second neighbour (the first is the start)
  std::vector<std::int32_t> degree;   // of every node, dummy included
  [[nodiscard]] bool is_tour() const;
};

// Lightest 1-trees of one subproblem for changing pi. The edge states are folded once into
// adjacency lists (free edges with their costs; included edges apart; excluded ones left out),
// so each 1-tree is a Prim loop over the allowed edges without branching on states: O(m + n f)
// with f the frontier size, small once reduced-cost fixing has excluded most edges (~5-10
// allowed per view below the root). Included edges are attached as soon as one end is in the
// tree, which is Prim on the graph with the included paths contracted: exactly the lightest tree
// that contains them (they form disjoint paths: EdgeStates::propagate), for any pi.
class OneTreeBuilder {
 public:
  OneTreeBuilder(const PathCosts& costs, const EdgeStates& states);
  const OneTree& build(const std::vector<double>& pi);  // valid until the next build

 private:
  static constexpr std::int32_t kUnseen = -2, kInTree = -1;
  void attach(std::int32_t v, std::int32_t parent);
  void grow(const std::vector<double>& pi);

  const PathCosts& costs_;
  std::int32_t n_;
  std::int32_t start_;
  std::vector<std::int32_t> first_;           // free edges of view i: [first_[i], first_[i + 1])
  std::vector<std::int32_t> neighbour_;       // their other ends
  std::vector<double> weight_;                // and costs
  std::vector<std::int32_t> included_first_;  // included edges of view i likewise
  std::vector<std::int32_t> included_;
  std::int32_t dummy_included_ = -1;
  std::vector<std::int32_t> dummy_candidates_;
  // Prim's state.
  std::vector<std::int32_t> frontier_;
  std::vector<double> frontier_key_;
  std::vector<std::int32_t> frontier_parent_;
  std::vector<std::int32_t> slot_;  // index in frontier_, or kUnseen / kInTree
  std::vector<std::int32_t> pending_;
  std::int32_t frontier_size_ = 0;
  std::int32_t attached_ = 0;
  double cost_ = 0;
  OneTree tree_;
};

OneTree lightest_one_tree(const PathCosts& costs, const EdgeStates& states,
                          const std::vector<double>& pi);

// The open path (from the start) of a 1-tree that is a tour.
std::vector<std::int32_t> tour_to_path(const OneTree& tree, std::int32_t start);

struct AscentSettings {
  std::int32_t max_iterations = 100;
  std::int32_t stall_limit = 10;  // iterations without a better bound before lambda halves
  double initial_lambda = 1.0;
  double min_lambda = 1e-4;
};

enum class AscentOutcome { kInfeasible, kAboveLevel, kTour, kOpen };

struct Ascent {
  AscentOutcome outcome = AscentOutcome::kOpen;
  double bound = -std::numeric_limits<double>::infinity();  // best L(pi) seen
  std::vector<double> pi;                                   // where it was attained
  OneTree tree;                                             // the 1-tree there
  std::int32_t iterations = 0;
};

// Raises L(pi) from `pi`. Stops when the bound reaches `level` (kAboveLevel), a 1-tree is a
// tour (kTour: `tree` is it and `bound` its length), no 1-tree exists (kInfeasible), or the
// iterations, lambda or the deadline run out (kOpen). `upper_bound` sets the Polyak step.
Ascent held_karp_ascent(const PathCosts& costs, const EdgeStates& states, std::vector<double> pi,
                        double upper_bound, double level, const AscentSettings& settings,
                        const Deadline& deadline);

}  // namespace osvp
