// Helpers of the capture tests (ray_caster_test, transforms_json_test, capture_command_test,
// texture_test): pixel counts of rendered images and a transforms.json written by hand.
#pragma once

#include <string>

#include "analysis/capture/ray_caster.hpp"

namespace osvp::testing {

// Pixels with full alpha.
int opaque_pixels(const RgbaImage& image);
// True when pixel (x, y) is transparent black (no surface hit).
bool pixel_is_clear(const RgbaImage& image, int x, int y);

// A plan written by hand in the schema osvp plan writes: views at (0, 0, 3), (3, 0, 0), (-3, 0, 0)
// looking at the centre; OpenGL camera-to-world matrices worked out on paper from the look-at
// rule (x = (-z) x +Y, y = x x (-z); OpenGL columns x, -y, -z).
extern const char* const kHandWrittenPlan;
// kHandWrittenPlan with its first `from` replaced by `to` (a test failure if `from` is absent).
std::string hand_written_plan_with(const std::string& from, const std::string& to);

}  // namespace osvp::testing
