#include "instances/views/view_space.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "instances/base/text_reader.hpp"

namespace osvp {
namespace {

constexpr double kPi = std::numbers::pi;

double min_chord_squared(const std::vector<Eigen::Vector3d>& p) {
  double best = 4;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      best = std::min(best, (p[i] - p[j]).squaredNorm());
  return best;
}

double chord_squared_to_degrees(double chord_squared) {
  return 2 * std::asin(std::min(1.0, 0.5 * std::sqrt(chord_squared))) * 180 / kPi;
}

// ---- Spreading phase: p_i = q_i / |q_i| with q_z >= 0; minimize the soft minimum
//   F_s(q) = (1/s) log sum_{pairs} (d0 / |p_i - p_j|)^s,
// a smooth upper bound of max log(d0 / d_ij) that tends to it as s grows (log of a Riesz
// energy; the log and the shift by the largest term keep it finite for any s). d0 is the minimum
// distance at the start of a round. For large s only near pairs matter: pairs farther than
// kFarFactor * d0 contribute less than kFarFactor^-s and are left out of the round.

constexpr double kFarFactor = 2.0;

struct SpreadProblem {
  int n;
  double exponent;  // s
  double log_d0;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::int64_t* evaluations;
};

double soft_min_objective(unsigned, const double* q, double* gradient, void* data) {
  auto& e = *static_cast<SpreadProblem*>(data);
  ++*e.evaluations;
  const auto n = static_cast<std::size_t>(e.n);
  std::vector<Eigen::Vector3d> p(n), dp(n, Eigen::Vector3d::Zero());
  std::vector<double> norms(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d v(q[3 * i], q[3 * i + 1], q[3 * i + 2]);
    norms[i] = v.norm();
    p[i] = v / norms[i];
  }
  // u_k = s (log d0 - log d_k); F = (1/s) (u_max + log sum exp(u_k - u_max)).
  std::vector<double> u(e.pairs.size());
  double u_max = -HUGE_VAL;
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const auto [i, j] = e.pairs[k];
    u[k] = e.exponent * (e.log_d0 - 0.5 * std::log((p[i] - p[j]).squaredNorm()));
    u_max = std::max(u_max, u[k]);
  }
  double sum = 0;
  for (double& uk : u) {
    uk = std::exp(uk - u_max);
    sum += uk;
  }
  if (gradient != nullptr) {
    for (std::size_t k = 0; k < e.pairs.size(); ++k) {
      const auto [i, j] = e.pairs[k];
      const Eigen::Vector3d diff = p[i] - p[j];
      // d/dp_i of (1/s) u_k = -diff / |diff|^2, weighted by the softmax weight of pair k.
      const Eigen::Vector3d g = (-u[k] / sum / diff.squaredNorm()) * diff;
      dp[i] += g;
      dp[j] -= g;
    }
    for (std::size_t i = 0; i < n; ++i) {
      // Chain rule through the normalization: dp/dq = (I - p p^T) / |q|.
      const Eigen::Vector3d g = (dp[i] - p[i] * p[i].dot(dp[i])) / norms[i];
      for (int a = 0; a < 3; ++a) gradient[3 * i + static_cast<std::size_t>(a)] = g[a];
    }
  }
  return (u_max + std::log(sum)) / e.exponent;
}

std::vector<std::pair<std::size_t, std::size_t>> near_pairs(const std::vector<Eigen::Vector3d>& p,
                                                            double limit_sq) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if ((p[i] - p[j]).squaredNorm() <= limit_sq) pairs.emplace_back(i, j);
  return pairs;
}

// One L-BFGS run at exponent s; returns the new points (on the hemisphere).
std::vector<Eigen::Vector3d> spread_round(const std::vector<Eigen::Vector3d>& points,
                                          double exponent, const TammesOptions& options,
                                          std::int64_t& evaluations) {
  const double d0_sq = min_chord_squared(points);
  SpreadProblem problem{static_cast<int>(points.size()), exponent, 0.5 * std::log(d0_sq),
                        near_pairs(points, exponent < 32 ? 4.0 : kFarFactor * kFarFactor * d0_sq),
                        &evaluations};
  std::vector<double> q(3 * points.size()), lower(q.size(), -HUGE_VAL);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int a = 0; a < 3; ++a) q[3 * i + static_cast<std::size_t>(a)] = points[i][a];
    lower[3 * i + 2] = 0;
  }
  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(q.size()));
  opt.set_min_objective(soft_min_objective, &problem);
  opt.set_lower_bounds(lower);
  opt.set_maxeval(options.evaluations_per_round);
  opt.set_ftol_rel(1e-15);
  opt.set_xtol_rel(1e-12);
  double value = 0;
  try {
    opt.optimize(q, value);
  } catch (const std::exception&) {
    // L-BFGS reports round-off limits (common near convergence) by exception; q holds its last
    // iterate, which the caller keeps only if it is better.
  }
  std::vector<Eigen::Vector3d> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out[i] = Eigen::Vector3d(q[3 * i], q[3 * i + 1], q[3 * i + 2]).normalized();
    out[i].z() = std::max(0.0, out[i].z());
    out[i].normalize();
  }
  return out;
}

// Rounds of increasing s, each starting from the best points so far.
void spread_by_soft_min(std::vector<Eigen::Vector3d>& points, const TammesOptions& options,
                        std::int64_t& evaluations) {
  double exponent = 8;
  double best = min_chord_squared(points);
  for (int round = 0; round < options.rounds; ++round, exponent *= 2) {
    std::vector<Eigen::Vector3d> candidate = spread_round(points, exponent, options, evaluations);
    const double value = min_chord_squared(candidate);
    // Early rounds spread the points (the minimum may dip); later ones must improve it.
    if (value > best || exponent < 64) {
      points = std::move(candidate);
      best = value;
    }
  }
}

// Start 0 is the spiral; the others are seeded uniform random points (rotating the spiral would
// not help: every step is equivariant under rotations about z).
std::vector<Eigen::Vector3d> tammes_start(int n, int start) {
  if (start == 0) return hemisphere_spiral(n);
  Random random(static_cast<std::uint64_t>(start));
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double z = random.uniform();
    const double phi = 2 * kPi * random.uniform();
    const double r = std::sqrt(1 - z * z);
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> ViewSpace::positions() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(directions.size());
  for (const auto& d : directions) out.push_back(radius * d);
  return out;
}

std::vector<Eigen::Vector3d> read_view_directions(const std::string& path, double tolerance) {
  TextReader reader(path);
  return read_view_directions(reader, tolerance);
}

std::vector<Eigen::Vector3d> read_view_directions(TextReader& reader, double tolerance) {
  std::vector<Eigen::Vector3d> out;
  while (true) {
    reader.skip_comments();
    if (reader.at_end()) break;
    Eigen::Vector3d v;
    v[0] = reader.finite_double("a coordinate");
    const std::int64_t line = reader.line();
    for (int a = 1; a < 3; ++a) {
      v[a] = reader.finite_double("a coordinate");
      if (reader.line() != line)
        throw InputError(reader.name(), line, "expected three coordinates on the line");
    }
    if (!reader.token_on_line().empty()) reader.fail("expected three coordinates on the line");
    const double norm = v.norm();
    if (std::abs(norm - 1) > tolerance)
      reader.fail("direction has length " + std::to_string(norm) + ", expected 1 (tolerance " +
                  std::to_string(tolerance) + ")");
    if (v.z() < 0)
      reader.fail("direction has z = " + std::to_string(v.z()) +
                  " < 0 (not on the upper hemisphere)");
    out.push_back(v / norm);
  }
  if (out.empty()) throw InputError(reader.name(), 0, "no view directions");
  return out;
}

double min_angular_separation_degrees(const std::vector<Eigen::Vector3d>& directions) {
  if (directions.size() < 2) return 180;
  double best_cos = -1;
  for (std::size_t i = 0; i < directions.size(); ++i)
    for (std::size_t j = i + 1; j < directions.size(); ++j)
      best_cos = std::max(best_cos, directions[i].normalized().dot(directions[j].normalized()));
  return std::acos(std::clamp(best_cos, -1.0, 1.0)) * 180 / kPi;
}

std::vector<Eigen::Vector3d> hemisphere_spiral(int n, double phase) {
  const double golden_angle = kPi * (3 - std::sqrt(5.0));
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (i + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const double phi = phase + golden_angle * i;
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return out;
}

TammesResult solve_tammes(int n, const TammesOptions& options) {
  if (n < 1 || n > kMaxTammesViews)
    throw InputError("the number of views must be in [1, " + std::to_string(kMaxTammesViews) +
                     "], got " + std::to_string(n));
  TammesResult best;
  if (n == 1) {
    best.directions = {Eigen::Vector3d::UnitZ()};
    best.min_separation_degrees = 180;
    return best;
  }
  best.min_separation_degrees = -1;
  for (int start = 0; start < std::max(1, options.starts); ++start) {
    std::vector<Eigen::Vector3d> points = tammes_start(n, start);
    spread_by_soft_min(points, options, best.evaluations);
    const double degrees = n < 2 ? 180 : chord_squared_to_degrees(min_chord_squared(points));
    if (degrees > best.min_separation_degrees) {
      best.min_separation_degrees = degrees;
      best.directions = std::move(points);
    }
  }
  best.min_separation_degrees = min_angular_separation_degrees(best.directions);
  return best;
}

namespace {

struct TammesTableEntry {
  int n;
  double min_separation_degrees;
  std::vector<double> xyz;  // x y z of every direction, in hexadecimal floating point
};

const std::vector<ShippedTammesSet>& shipped_tammes_sets() {
  static const std::vector<ShippedTammesSet> sets = [] {
    const std::vector<TammesTableEntry> table = {
#include "instances/views/tammes_table.inc"
    };
    std::vector<ShippedTammesSet> out;
    for (const auto& e : table) {
      ShippedTammesSet s;
      s.n = e.n;
      s.min_separation_degrees = e.min_separation_degrees;
      for (std::size_t k = 0; k + 2 < e.xyz.size(); k += 3)
        s.directions.emplace_back(e.xyz[k], e.xyz[k + 1], e.xyz[k + 2]);
      out.push_back(std::move(s));
    }
    return out;
  }();
  return sets;
}

}  // namespace

std::vector<int> shipped_tammes_counts() {
  std::vector<int> counts;
  for (const auto& s : shipped_tammes_sets()) counts.push_back(s.n);
  return counts;
}

const ShippedTammesSet* shipped_tammes_set(int n) {
  for (const auto& s : shipped_tammes_sets())
    if (s.n == n) return &s;
  return nullptr;
}

}  // namespace osvp
