// analysis/capture/png_image: PNG files written and read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "analysis/capture/png_image.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

TEST(PngImage, WritesAndReadsBackTheSamePixels) {
  TempDir dir;
  RgbaImage image;
  image.width = 7;
  image.height = 5;
  Random random(2);
  for (int i = 0; i < 7 * 5 * 4; ++i)
    image.pixels.push_back(static_cast<std::uint8_t>(random.below(256)));
  write_png(dir.file("a.png"), image);
  EXPECT_TRUE(read_png(dir.file("a.png")) == image);
  // Every zlib level is lossless; higher levels are not larger on compressible pixels.
  RgbaImage smooth;
  smooth.width = 64;
  smooth.height = 64;
  for (int i = 0; i < 64 * 64; ++i)
    for (int c = 0; c < 4; ++c)
      smooth.pixels.push_back(static_cast<std::uint8_t>((i / 64 + c) % 7));
  std::size_t previous = SIZE_MAX;
  for (const int level : {0, 1, 6, 9}) {
    const std::string file = dir.file("level" + std::to_string(level) + ".png");
    write_png(file, smooth, level);
    EXPECT_TRUE(read_png(file) == smooth) << level;
    const std::size_t size = encode_png(smooth, level).size();
    EXPECT_LE(size, previous) << level;
    previous = size;
    fs::remove(file);
  }
  EXPECT_THROW(encode_png(smooth, 10), std::invalid_argument);
  testing::write_text(dir.file("bad.png"), "not a png");
  EXPECT_THROW(read_png(dir.file("bad.png")), InputError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 2);
}

}  // namespace
}  // namespace osvp
