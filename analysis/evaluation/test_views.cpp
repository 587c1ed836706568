#include "analysis/evaluation/test_views.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"
#include "instances/views/view_space.hpp"

namespace osvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees_between_unit(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 of |a x b| and a . b is accurate also for nearly equal directions (acos is not).
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / kPi;
}

std::vector<Eigen::Vector3d> unit_vectors(const std::vector<Eigen::Vector3d>& v) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(v.size());
  for (const auto& d : v)
    if (d.norm() > 0) out.push_back(d.normalized());
  return out;
}

void check_options(const TestViewOptions& o) {
  if (o.count < 1) throw InputError::for_field("test_views", "must be >= 1");
  if (!(std::isfinite(o.radius) && o.radius > 0))
    throw InputError("test view radius must be positive and finite, not " +
                     format_double(o.radius));
  if (!(std::isfinite(o.min_separation_degrees) && o.min_separation_degrees >= 0))
    throw InputError("test view separation must be >= 0 degrees");
  if (!(o.phase_step_degrees > 0 && o.phase_step_degrees <= 360))
    throw InputError("test view phase step must be in (0, 360] degrees");
}

}  // namespace

CameraPose TestViews::pose(std::int32_t i) const {
  return look_at(position(i));
}

double min_angle_between_degrees(const std::vector<Eigen::Vector3d>& a,
                                 const std::vector<Eigen::Vector3d>& b) {
  const std::vector<Eigen::Vector3d> ua = unit_vectors(a), ub = unit_vectors(b);
  // The nearest pair by the largest dot product (the angle falls as the dot rises), then its
  // angle once, accurately.
  double best_dot = -2;
  const Eigen::Vector3d *p = nullptr, *q = nullptr;
  for (const auto& x : ua)
    for (const auto& y : ub)
      if (const double d = x.dot(y); d > best_dot) {
        best_dot = d;
        p = &x;
        q = &y;
      }
  return p == nullptr ? 180 : degrees_between_unit(*p, *q);
}

TestViews make_test_views(const TestViewOptions& options,
                          const std::vector<Eigen::Vector3d>& avoided_directions) {
  check_options(options);
  const std::vector<Eigen::Vector3d> avoided = unit_vectors(avoided_directions);
  const auto steps = static_cast<std::int32_t>(std::ceil(360 / options.phase_step_degrees));
  TestViews out;
  out.radius = options.radius;
  for (std::int32_t k = 0; k < steps; ++k) {
    const double phase = k * options.phase_step_degrees;
    std::vector<Eigen::Vector3d> directions = hemisphere_spiral(options.count, phase * kPi / 180);
    const double angle = min_angle_between_degrees(directions, avoided);
    if (angle >= options.min_separation_degrees) {
      out.directions = std::move(directions);
      out.phase_degrees = phase;
      out.phases_tried = k + 1;
      out.min_angle_to_avoided_degrees = angle;
      return out;
    }
  }
  throw InputError(
      "no rotation of " + std::to_string(options.count) + " test views keeps them " +
      format_double(options.min_separation_degrees) + " degrees from all " +
      std::to_string(avoided.size()) +
      " candidate and planned views: ask for fewer test views or a smaller separation");
}

}  // namespace osvp
