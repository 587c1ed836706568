// A synthetic stand-in for view-planning instances, for testing solvers before the visibility
// stage exists: the same shape as the real ones (the paper's protocol)
// without meshes.
//
// Columns are views on the upper hemisphere of radius 3 (a Fibonacci spiral, close to the Tammes
// sets of the protocol), rows are surface points of the unit sphere; view v sees point p when p
// faces v within `cap_degrees` (dot(p, v/|v|) > cos cap) and a seeded coin says it is not
// occluded. As in the protocol a row is kept only when more than `min_views` views see it and
// demands alpha; views v, w conflict when d(v, w) <= beta * d_min(v) or <= beta * d_min(w)
// (d_min: distance to the nearest other view); the view nearest to (3, 0, 0.5) is fixed; unit
// costs. Header-only so that tests and benchmarks share it.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "instances/base/random.hpp"
#include "instances/instance.hpp"

namespace osvp::testing {

struct StandInSpec {
  std::uint64_t seed = 1;
  std::int32_t views = 144;
  std::int32_t points = 3000;
  double cap_degrees = 65.0;
  double occlusion = 0.3;       // probability that a facing point is hidden from a view
  std::int32_t min_views = 20;  // keep rows seen by more than this many views
  std::int32_t alpha = 3;
  double beta = 1.5;
};

inline std::vector<Eigen::Vector3d> hemisphere_views(std::int32_t n) {
  std::vector<Eigen::Vector3d> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::int32_t k = 0; k < n; ++k) {
    const double z = 1.0 - (k + 0.5) / n;  // heights in (0, 1): the upper hemisphere
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * k;
    out.emplace_back(3.0 * r * std::cos(phi), 3.0 * r * std::sin(phi), 3.0 * z);
  }
  return out;
}

inline Instance view_planning_stand_in(const StandInSpec& spec) {
  Random rng(spec.seed);
  const std::vector<Eigen::Vector3d> views = hemisphere_views(spec.views);
  const double cos_cap = std::cos(spec.cap_degrees * M_PI / 180.0);
  std::vector<std::vector<ColumnIndex>> rows;
  std::vector<Eigen::Vector3d> positions;
  for (std::int32_t k = 0; k < spec.points; ++k) {
    // Uniform on the sphere from two uniforms.
    const double z = 2.0 * rng.uniform() - 1.0, phi = 2.0 * M_PI * rng.uniform();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Eigen::Vector3d p(r * std::cos(phi), r * std::sin(phi), z);
    std::vector<ColumnIndex> row;
    for (std::int32_t v = 0; v < spec.views; ++v) {
      const bool facing = p.dot(views[static_cast<std::size_t>(v)].normalized()) > cos_cap;
      if (facing && rng.uniform() >= spec.occlusion) row.emplace_back(v);
    }
    if (static_cast<std::int32_t>(row.size()) > spec.min_views) {
      rows.push_back(std::move(row));
      positions.push_back(p);
    }
  }
  char name[64];
  std::snprintf(name, sizeof name, "stand-in-s%llu-a%d-b%.2f",
                static_cast<unsigned long long>(spec.seed), spec.alpha, spec.beta);
  Instance in = make_unicost_instance(name, CoverageMatrix::from_rows(spec.views, rows));
  for (auto& d : in.demand) d = spec.alpha;
  std::vector<double> d_min(static_cast<std::size_t>(spec.views),
                            std::numeric_limits<double>::infinity());
  for (std::size_t a = 0; a < views.size(); ++a)
    for (std::size_t b = 0; b < views.size(); ++b)
      if (a != b) d_min[a] = std::min(d_min[a], (views[a] - views[b]).norm());
  for (std::size_t a = 0; a < views.size(); ++a)
    for (std::size_t b = a + 1; b < views.size(); ++b) {
      const double d = (views[a] - views[b]).norm();
      if (d <= spec.beta * d_min[a] || d <= spec.beta * d_min[b])
        in.conflicts.push_back(
            {ColumnIndex(static_cast<std::int32_t>(a)), ColumnIndex(static_cast<std::int32_t>(b))});
    }
  std::size_t start = 0;
  for (std::size_t v = 1; v < views.size(); ++v)
    if ((views[v] - Eigen::Vector3d(3, 0, 0.5)).norm() <
        (views[start] - Eigen::Vector3d(3, 0, 0.5)).norm())
      start = v;
  in.fixed_columns.emplace_back(static_cast<std::int32_t>(start));
  in.view_positions = views;
  in.element_positions = positions;
  normalize_and_validate(in);
  return in;
}

}  // namespace osvp::testing
