// The novel views a reconstruction is judged on: N cameras spread uniformly over the view
// hemisphere at the view radius, looking at the object's centre, none at a candidate view.
//
// Model. The spiral of instances/views/view_space.hpp (hemisphere_spiral): view i of N has
//   z_i = 1 - (i + 1/2) / N,   phi_i = phase + i * pi (3 - sqrt 5)   (the golden angle),
// so every view stands for an equal area of the hemisphere (z uniform is area-uniform on a
// sphere, Archimedes) and the azimuths never line up. The test camera i sits at
// radius * (sqrt(1 - z_i^2) cos phi_i, sqrt(1 - z_i^2) sin phi_i, z_i) and looks at the origin
// with the look-at rule of instances/views/camera.hpp.
//
// Invariant: every test direction is at least `min_separation_degrees` from every avoided
// direction (the plan's candidate views and its planned views), so no test image is a training
// image or one a planner could have chosen. The phase is the first of 0, step, 2 step, ...
// (step = `phase_step_degrees`, up to a full turn) for which this holds; rotating the spiral about
// the vertical axis keeps it area-uniform. Why a shift and not dropping the offending views: the
// set stays the same N equal-area views, only turned. If no phase of the full turn works,
// make_test_views throws InputError (the separation asked for is too large for the density).
//
// Cost: O(N * A) per phase tried (A avoided directions), at most 360 / step phases.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "instances/views/camera.hpp"

namespace osvp {

struct TestViewOptions {
  std::int32_t count = 100;           // N test views
  double radius = 3;                  // view sphere radius, object units
  double min_separation_degrees = 1;  // from every avoided direction
  double phase_step_degrees = 0.5;    // the phase search's step
};

struct TestViews {
  std::vector<Eigen::Vector3d> directions;  // unit vectors, z > 0, spiral order
  double radius = 3;
  double phase_degrees = 0;                   // the phase chosen
  std::int32_t phases_tried = 0;              // 1 when phase 0 already keeps its distance
  double min_angle_to_avoided_degrees = 180;  // achieved (180 when nothing is avoided)

  [[nodiscard]] std::int32_t size() const { return static_cast<std::int32_t>(directions.size()); }
  [[nodiscard]] Eigen::Vector3d position(std::int32_t i) const { return radius * directions[i]; }
  // Camera i at position(i) looking at the origin (look_at).
  [[nodiscard]] CameraPose pose(std::int32_t i) const;
};

// Smallest angle in degrees between any of `a` and any of `b` (180 if either is empty); the
// vectors need not be unit length (zero vectors are skipped).
double min_angle_between_degrees(const std::vector<Eigen::Vector3d>& a,
                                 const std::vector<Eigen::Vector3d>& b);

// Throws InputError for count < 1, a radius that is not positive and finite, a separation that is
// negative or not finite, a step outside (0, 360], or when no phase keeps the separation.
TestViews make_test_views(const TestViewOptions& options,
                          const std::vector<Eigen::Vector3d>& avoided_directions);

}  // namespace osvp
