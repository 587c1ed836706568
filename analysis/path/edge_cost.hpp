// Movement between two views around the object: the edge cost of the global path.
//
// The camera moves between view positions a and b (on or near the view sphere, radius 3 around
// the object centre in object units) and must not pass through the obstacle sphere (centre c =
// object centre, radius r = obstacle radius, default the object radius 1). Two edge models:
//
// kProtocol (the reference protocol, DM-OSVP's `get_local_path`):
//   Let h be the distance from c to the line through a and b and t* the parameter of the closest
//   point, a + t*(b - a). The segment ENTERS the sphere iff h < r and 0 < t* < 1 (a tangent
//   segment, h == r, does not). If it does not, the edge is the straight segment, |b - a|.
//   Otherwise let P and Q be the points where the segment a-b enters and leaves the sphere (the
//   two roots of |a + t(b - a) - c| = r, t_P < t_Q). The edge is a -> P (straight), the SHORTER
//   great-circle arc P -> Q on the obstacle sphere (in the plane through c, P and Q, which is the
//   plane through c, a and b), Q -> b (straight). With the half chord s = sqrt(r^2 - h^2):
//       length = |b - a| - 2 s + 2 r asin(s / r).
//   Why this reading: it is exactly the reference code's construction (P, Q from the quadratic in
//   t, the arc in the plane c-P-Q), except that the reference measures the arc as |theta_P -
//   theta_Q| in its own circle parametrization, which can be the LONGER arc (2 pi r minus the
//   shorter) for some pairs; the protocol states the shorter arc and we follow the protocol. For
//   two views above the ground (z > 0 relative to c) P and Q are above it too, and the shorter arc
//   between two points of an open hemisphere stays in it, so the shorter arc never dips below the
//   table: what the reference's waypoint code enforces by flipping to the other arc.
//
// kShortest (the true shortest path that avoids the open ball):
//   The same "enters" test decides. If the segment enters, the geodesic lies in the plane through
//   c, a and b: the tangent segment from a to the sphere, the great-circle arc between the two
//   tangent points, and the tangent segment to b. With ra = |a - c|, rb = |b - c|, theta the angle
//   a-c-b (in [0, pi]), alpha_x = acos(r / r_x):
//       length = sqrt(ra^2 - r^2) + sqrt(rb^2 - r^2) + r (theta - alpha_a - alpha_b).
//   It is >= the straight distance and <= the kProtocol edge (equal to both when the segment does
//   not enter the sphere), and it satisfies the triangle inequality; kProtocol may not.
//
// Degenerate cases:
// - a, b and c collinear with c between them (antipodal views): the plane is not unique (the
//   length is not affected). The route then turns in the plane that contains the line and the
//   world up direction +z, over the top (its arc passes through the highest point of that great
//   circle); when the line itself is parallel to z, the plane containing +x. Deterministic.
// - a == b: the edge has length 0.
// - a point strictly inside the obstacle sphere (|p - c| < r (1 - 1e-9)) is an InputError: no edge
//   model is defined there (the reference returns an error path). A point on the sphere (within
//   that tolerance) is allowed: its tangent segment has length 0.
// - Non-finite coordinates, a negative or non-finite radius, a non-positive step: InputError.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include "instances/base/enum_names.hpp"

namespace osvp {

enum class EdgeModel { kProtocol, kShortest };

inline constexpr EnumNames<EdgeModel, 2> kEdgeModelNames{
    {{EdgeModel::kProtocol, "protocol"}, {EdgeModel::kShortest, "shortest"}}};

const char* edge_model_name(EdgeModel model);

struct PathGeometry {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double obstacle_radius = 1.0;
  EdgeModel model = EdgeModel::kProtocol;
};

// One edge as a plain description: a -> enter (straight), arc on the obstacle sphere from enter
// to leave, leave -> b (straight). For a straight edge `wraps` is false, enter == leave == b and
// arc_angle == 0. The arc turns from enter towards `arc_axis_2` in the orthonormal frame
// (arc_axis_1 = (enter - centre) / r, arc_axis_2): point(phi) = centre + r (cos phi axis_1 +
// sin phi axis_2), phi in [0, arc_angle].
struct EdgeRoute {
  Eigen::Vector3d a, enter, leave, b;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  bool wraps = false;
  double first_length = 0;  // |enter - a|
  double arc_angle = 0;     // radians, in [0, pi]
  double arc_length = 0;    // r * arc_angle
  double last_length = 0;   // |b - leave|
  Eigen::Vector3d arc_axis_1 = Eigen::Vector3d::UnitX(), arc_axis_2 = Eigen::Vector3d::UnitY();
  [[nodiscard]] double length() const { return first_length + arc_length + last_length; }
};

// Throws InputError when the geometry is unusable (radius negative or not finite, centre not
// finite).
void validate_geometry(const PathGeometry& g);
// Throws InputError when p is not finite or strictly inside the obstacle sphere; `what` names the
// point in the message ("view 3").
void validate_point(const Eigen::Vector3d& p, const PathGeometry& g, const std::string& what);

EdgeRoute edge_route(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const PathGeometry& g);
double edge_length(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const PathGeometry& g);

// Points along the edge, a first and b last, consecutive points at most `step` apart (equal
// arc-length spacing: ceil(length / step) pieces, at least one, so a == b gives {a, b}).
std::vector<Eigen::Vector3d> edge_waypoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                            const PathGeometry& g, double step);
// The point at arc length s in [0, route.length()] along the route (clamped to the ends).
Eigen::Vector3d point_on_route(const EdgeRoute& route, double s);

}  // namespace osvp
