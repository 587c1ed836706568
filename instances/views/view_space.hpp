// The candidate view space: directions on the upper hemisphere, cameras at a fixed radius.
//
// The protocol's 144 candidates are a Tammes-type point set (maximal minimum separation) on the
// hemisphere z >= 0, at radius 3 object units. A set is either read from a file in the authors'
// format (one unit vector "x y z" per line) or generated for any N by solving the hemisphere
// Tammes problem:
//   maximize t  subject to  |p_i - p_j|^2 >= t (i < j),  |p_i| = 1,  z_i >= 0,
// which is the same as maximizing the minimum angular separation. The solver (solve_tammes)
// starts from a deterministic spiral, spreads the points by minimizing a Riesz energy of
// increasing exponent (NLopt L-BFGS), then maximizes t directly with NLopt SLSQP over the pairs
// that are near the minimum (the others cannot become active within one round). Every step is
// deterministic, so the same N always gives the same bits.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace osvp {

class TextReader;

struct ViewSpace {
  std::vector<Eigen::Vector3d> directions;  // unit vectors, z >= 0
  double radius = 3;                        // object units
  std::string source;                       // the file, or "tammes:N"
  [[nodiscard]] std::int32_t size() const { return static_cast<std::int32_t>(directions.size()); }
  [[nodiscard]] std::vector<Eigen::Vector3d> positions() const;
};

// Reads unit vectors, one "x y z" per line (blank lines and '#' comments allowed). Each must be
// finite, of unit length within `tolerance` (the authors' files have six decimals) and have
// z >= 0; they are then normalized. Throws InputError with file and line.
std::vector<Eigen::Vector3d> read_view_directions(const std::string& path, double tolerance = 1e-4);
// The same from an open reader (tests and the fuzz target read from memory).
std::vector<Eigen::Vector3d> read_view_directions(TextReader& reader, double tolerance = 1e-4);

// Smallest angle between two of the directions, in degrees (180 for fewer than two).
double min_angular_separation_degrees(const std::vector<Eigen::Vector3d>& directions);

struct TammesOptions {
  int rounds = 10;                   // exponents s = 8, 16, 32, ..., 8 * 2^(rounds - 1)
  int evaluations_per_round = 3000;  // L-BFGS evaluation limit of one round
  int starts = 2;                    // the spiral, then seeded random starts; the best is kept
};

struct TammesResult {
  std::vector<Eigen::Vector3d> directions;
  double min_separation_degrees = 0;
  std::int64_t evaluations = 0;
};

// Each evaluation is quadratic in n in the early rounds, so n is limited.
constexpr int kMaxTammesViews = 1000;

// Throws InputError if n < 1 or n > kMaxTammesViews. n = 1 gives the zenith.
TammesResult solve_tammes(int n, const TammesOptions& options = {});

// osvp's own precomputed sets: solve_tammes(n) with the default TammesOptions, for the view counts
// the defaults, the tests and the documentation use (tammes_table.inc), so that a fresh machine
// does not spend seconds solving the 144-view set. Each is bit-identical to a fresh solve (a test
// re-solves every one). Regenerate with `build/release/instances/osvp_tammes_table >
// instances/views/tammes_table.inc` after any change to solve_tammes.
struct ShippedTammesSet {
  int n = 0;
  double min_separation_degrees = 0;
  std::vector<Eigen::Vector3d> directions;
};
// The counts of the shipped sets, ascending.
std::vector<int> shipped_tammes_counts();
// The shipped set of n directions, or nullptr if n is not one of shipped_tammes_counts().
const ShippedTammesSet* shipped_tammes_set(int n);

// The first start of solve_tammes: area-uniform in z, golden-angle azimuths starting at `phase`.
std::vector<Eigen::Vector3d> hemisphere_spiral(int n, double phase = 0);

}  // namespace osvp
