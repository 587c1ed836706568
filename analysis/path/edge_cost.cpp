#include "analysis/path/edge_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>

#include "instances/base/error.hpp"
#include "instances/base/number_format.hpp"

namespace osvp {
namespace {

constexpr double kInsideTolerance = 1e-9;  // relative: points this close to the sphere are on it
constexpr double kDegenerateFrame = 1e-9;  // relative: below this the turning plane is not unique
constexpr double kMaxWaypoints = 1e7;      // guards memory against a tiny step

std::string format_point(const Eigen::Vector3d& p) {
  return "(" + format_double(p.x()) + ", " + format_double(p.y()) + ", " + format_double(p.z()) +
         ")";
}

// A unit vector orthogonal to `axis` (unit) that points up (+z) as much as possible, else +x:
// the deterministic turning direction when a, b and the centre are collinear.
Eigen::Vector3d upward_normal(const Eigen::Vector3d& axis) {
  for (const Eigen::Vector3d& up :
       {Eigen::Vector3d::UnitZ().eval(), Eigen::Vector3d::UnitX().eval()}) {
    const Eigen::Vector3d w = up - up.dot(axis) * axis;
    if (w.norm() > 1e-6) return w.normalized();
  }
  return Eigen::Vector3d::UnitY();  // unreachable: axis cannot be parallel to both z and x
}

// Unit vector along the part of `v` orthogonal to the unit vector `axis`, or the upward normal
// when v is (numerically) parallel to the axis.
Eigen::Vector3d orthogonal_direction(const Eigen::Vector3d& axis, const Eigen::Vector3d& v) {
  const Eigen::Vector3d w = v - v.dot(axis) * axis;
  if (w.norm() > kDegenerateFrame * v.norm()) return w.normalized();
  return upward_normal(axis);
}

EdgeRoute straight_route(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const PathGeometry& g) {
  EdgeRoute route;
  route.a = a;
  route.b = b;
  route.enter = b;
  route.leave = b;
  route.centre = g.centre;
  route.radius = g.obstacle_radius;
  route.first_length = (b - a).norm();
  return route;
}

// Entry and exit points of the segment on the sphere, the shorter arc between them.
EdgeRoute protocol_route(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const PathGeometry& g,
                         double t_closest, double distance_squared) {
  const double r = g.obstacle_radius;
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  const double half_chord = std::sqrt(std::max(0.0, r * r - distance_squared));
  const double t_enter = std::max(0.0, t_closest - half_chord / length);
  const double t_leave = std::min(1.0, t_closest + half_chord / length);
  EdgeRoute route = straight_route(a, b, g);
  route.wraps = true;
  route.enter = a + t_enter * d;
  route.leave = a + t_leave * d;
  route.first_length = t_enter * length;
  route.last_length = (1.0 - t_leave) * length;
  route.arc_angle = 2.0 * std::asin(std::min(1.0, half_chord / r));
  route.arc_length = r * route.arc_angle;
  route.arc_axis_1 = (route.enter - g.centre).normalized();
  route.arc_axis_2 = orthogonal_direction(route.arc_axis_1, route.leave - g.centre);
  return route;
}

// Tangent segments and the arc between the tangent points, in the plane through c, a and b.
EdgeRoute shortest_route(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const PathGeometry& g) {
  const double r = g.obstacle_radius;
  const Eigen::Vector3d u = a - g.centre;
  const Eigen::Vector3d v = b - g.centre;
  const double ra = u.norm();
  const double rb = v.norm();
  const double theta = std::atan2(u.cross(v).norm(), u.dot(v));
  const double alpha_a = std::acos(std::min(1.0, r / ra));
  const double alpha_b = std::acos(std::min(1.0, r / rb));
  const Eigen::Vector3d e1 = u / ra;
  const Eigen::Vector3d e2 = orthogonal_direction(e1, v);
  EdgeRoute route = straight_route(a, b, g);
  route.wraps = true;
  route.arc_axis_1 = std::cos(alpha_a) * e1 + std::sin(alpha_a) * e2;
  route.arc_axis_2 = -std::sin(alpha_a) * e1 + std::cos(alpha_a) * e2;
  route.enter = g.centre + r * route.arc_axis_1;
  const double phi_leave = theta - alpha_b;
  route.leave = g.centre + r * (std::cos(phi_leave) * e1 + std::sin(phi_leave) * e2);
  route.first_length = std::sqrt(std::max(0.0, ra * ra - r * r));
  route.last_length = std::sqrt(std::max(0.0, rb * rb - r * r));
  route.arc_angle = std::max(0.0, theta - alpha_a - alpha_b);
  route.arc_length = r * route.arc_angle;
  return route;
}

}  // namespace

const char* edge_model_name(EdgeModel model) {
  return name_of(kEdgeModelNames, model).data();  // the table holds string literals
}

void validate_geometry(const PathGeometry& g) {
  if (!g.centre.allFinite())
    throw InputError("path: the obstacle centre " + format_point(g.centre) + " is not finite");
  if (!std::isfinite(g.obstacle_radius) || g.obstacle_radius < 0)
    throw InputError("path: the obstacle radius " + format_double(g.obstacle_radius) +
                     " must be finite and >= 0");
}

void validate_point(const Eigen::Vector3d& p, const PathGeometry& g, const std::string& what) {
  if (!p.allFinite()) throw InputError("path: " + what + " " + format_point(p) + " is not finite");
  const double distance = (p - g.centre).norm();
  if (distance < g.obstacle_radius * (1.0 - kInsideTolerance))
    throw InputError("path: " + what + " " + format_point(p) + " is inside the obstacle sphere (" +
                     format_double(distance) + " from the centre, radius " +
                     format_double(g.obstacle_radius) + ")");
}

EdgeRoute edge_route(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const PathGeometry& g) {
  validate_geometry(g);
  validate_point(a, g, "point a");
  validate_point(b, g, "point b");
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  if (dd == 0) return straight_route(a, b, g);
  const Eigen::Vector3d u = a - g.centre;
  const double t_closest = -u.dot(d) / dd;
  const double distance_squared = u.cross(d).squaredNorm() / dd;
  const double r = g.obstacle_radius;
  const bool enters = t_closest > 0 && t_closest < 1 && distance_squared < r * r;
  if (!enters) return straight_route(a, b, g);
  return g.model == EdgeModel::kProtocol ? protocol_route(a, b, g, t_closest, distance_squared)
                                         : shortest_route(a, b, g);
}

double edge_length(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const PathGeometry& g) {
  return edge_route(a, b, g).length();
}

Eigen::Vector3d point_on_route(const EdgeRoute& route, double s) {
  if (s <= 0) return route.a;
  if (s < route.first_length) return route.a + (route.enter - route.a) * (s / route.first_length);
  s -= route.first_length;
  if (route.wraps && s < route.arc_length) {
    const double phi = s / route.radius;
    return route.centre +
           route.radius * (std::cos(phi) * route.arc_axis_1 + std::sin(phi) * route.arc_axis_2);
  }
  s -= route.arc_length;
  if (s >= route.last_length) return route.b;
  return route.leave + (route.b - route.leave) * (s / route.last_length);
}

std::vector<Eigen::Vector3d> edge_waypoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                            const PathGeometry& g, double step) {
  if (!std::isfinite(step) || step <= 0)
    throw InputError("path: the waypoint step " + format_double(step) + " must be > 0");
  const EdgeRoute route = edge_route(a, b, g);
  const double length = route.length();
  const double pieces_real = std::ceil(length / step);
  if (pieces_real > kMaxWaypoints)
    throw InputError("path: the waypoint step " + format_double(step) + " gives more than " +
                     format_double(kMaxWaypoints) + " waypoints on one edge");
  const auto pieces = std::max<std::int64_t>(1, static_cast<std::int64_t>(pieces_real));
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(pieces) + 1);
  points.push_back(a);
  for (std::int64_t i = 1; i < pieces; ++i)
    points.push_back(
        point_on_route(route, length * static_cast<double>(i) / static_cast<double>(pieces)));
  points.push_back(b);
  return points;
}

}  // namespace osvp
