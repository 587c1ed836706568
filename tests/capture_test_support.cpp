#include "tests/capture_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace osvp::testing {

int opaque_pixels(const RgbaImage& image) {
  int n = 0;
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) n += image.pixels[i] == 255 ? 1 : 0;
  return n;
}

bool pixel_is_clear(const RgbaImage& image, int x, int y) {
  const std::uint8_t* p = image.at(x, y);
  return p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0;
}

const char* const kHandWrittenPlan = R"({
  "camera_model": "OPENCV", "w": 640, "h": 480,
  "fl_x": 610.4045, "fl_y": 608.8845, "cx": 324.7635, "cy": 248.3435,
  "k1": 0, "k2": 0, "p1": 0, "p2": 0,
  "camera_angle_x": 0.9656, "camera_angle_y": 0.7505, "aabb_scale": 2,
  "osvp": { "units": "object", "metres_per_unit": 0.1, "mesh": "builtin:sphere",
            "normalization": {"centre": [0, 0, 0], "scale": 1},
            "mesh_rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]] },
  "frames": [
    { "file_path": "images/view_000.png", "osvp_view": 0, "osvp_order": 0,
      "transform_matrix": [[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 3], [0, 0, 0, 1]] },
    { "file_path": "images/view_001.png", "osvp_view": 5, "osvp_order": 1,
      "transform_matrix": [[0, 0, 1, 3], [0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]] },
    { "file_path": "images/view_002.png", "osvp_view": 9, "osvp_order": 2,
      "transform_matrix": [[0, 0, -1, -3], [0, -1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]] }
  ]
})";

std::string hand_written_plan_with(const std::string& from, const std::string& to) {
  std::string text = kHandWrittenPlan;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace osvp::testing
