// Image metrics: PSNR on hand-checked cases, SSIM on closed forms (constant images) and against
// an independent implementation, scikit-image's structural_similarity, run through python3 on
// random and structured image pairs (python3-skimage is a test dependency: missing, the test
// fails).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/evaluation/image_metrics.hpp"
#include "instances/base/error.hpp"
#include "instances/base/random.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

RgbImage constant_image(int width, int height, float r, float g, float b) {
  RgbImage image{width, height, {}};
  for (int i = 0; i < width * height; ++i) image.rgb.insert(image.rgb.end(), {r, g, b});
  return image;
}

TEST(ImageMetrics, PsnrOfHandCheckedCases) {
  const auto a = constant_image(4, 3, 0.5f, 0.5f, 0.5f);
  auto b = constant_image(4, 3, 0.5f, 0.5f, 0.5f);
  EXPECT_EQ(psnr(a, b), std::numeric_limits<double>::infinity());
  EXPECT_EQ(mse(a, b), 0.0);
  // Every value off by 0.25: mse 1/16, PSNR 10 log10(16) = 12.0412 dB.
  const auto c = constant_image(4, 3, 0.25f, 0.75f, 0.25f);
  EXPECT_DOUBLE_EQ(mse(a, c), 0.0625);
  EXPECT_NEAR(psnr(a, c), 10 * std::log10(16.0), 1e-12);
  // One channel of one pixel of 12 off by 1 (0.5 -> 1.5 is not in range; use 0 vs 1): mse 1/36.
  auto d = constant_image(4, 3, 0, 0, 0);
  auto e = d;
  e.at(2, 1)[1] = 1;
  EXPECT_DOUBLE_EQ(mse(d, e), 1.0 / 36);
  EXPECT_NEAR(psnr(d, e), 10 * std::log10(36.0), 1e-12);
  // Symmetric in its arguments.
  EXPECT_EQ(psnr(d, e), psnr(e, d));
}

TEST(ImageMetrics, SsimOfConstantImagesHasClosedForm) {
  // Zero variance everywhere: SSIM = (2ab + C1) / (a^2 + b^2 + C1) per channel.
  const auto a = constant_image(16, 12, 0.2f, 0.5f, 0.9f);
  const auto b = constant_image(16, 12, 0.3f, 0.5f, 0.4f);
  const double c1 = 1e-4;
  auto channel = [&](double x, double y) { return (2 * x * y + c1) / (x * x + y * y + c1); };
  const double expected = (channel(0.2f, 0.3f) + channel(0.5f, 0.5f) + channel(0.9f, 0.4f)) / 3;
  EXPECT_NEAR(ssim(a, b), expected, 1e-12);
  EXPECT_NEAR(ssim(a, a), 1.0, 1e-12);
}

TEST(ImageMetrics, RejectsMismatchedOrTinyImages) {
  EXPECT_THROW((void)psnr(constant_image(4, 3, 0, 0, 0), constant_image(3, 4, 0, 0, 0)),
               InputError);
  EXPECT_THROW((void)ssim(constant_image(10, 20, 0, 0, 0), constant_image(10, 20, 0, 0, 0)),
               InputError);
  EXPECT_THROW((void)ssim(constant_image(12, 12, 0, 0, 0), constant_image(12, 11, 0, 0, 0)),
               InputError);
}

RgbImage random_image(int width, int height, Random& random) {
  RgbImage image{width, height, {}};
  for (int i = 0; i < 3 * width * height; ++i)
    image.rgb.push_back(static_cast<float>(random.uniform()));
  return image;
}

// A smooth pattern with edges: gradients, a checkerboard of 5-pixel squares and a disc.
RgbImage structured_image(int width, int height, double phase) {
  RgbImage image{width, height, {}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool check = ((x / 5) + (y / 5)) % 2 == 0;
      const double dx = x - width / 2.0, dy = y - height / 2.0;
      const bool disc = dx * dx + dy * dy < 0.1 * width * height;
      image.rgb.push_back(static_cast<float>(0.5 + 0.4 * std::sin(0.3 * x + phase)));
      image.rgb.push_back(check ? 0.8f : 0.2f);
      image.rgb.push_back(disc ? static_cast<float>(y) / static_cast<float>(height) : 0.1f);
    }
  }
  return image;
}

RgbImage perturbed(const RgbImage& image, double amplitude, Random& random) {
  RgbImage out = image;
  for (auto& v : out.rgb) {
    v = static_cast<float>(std::clamp(v + amplitude * (2 * random.uniform() - 1), 0.0, 1.0));
  }
  return out;
}

void write_floats(const std::string& path, const RgbImage& image) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(image.rgb.data()),
            static_cast<std::streamsize>(image.rgb.size() * sizeof(float)));
  ASSERT_TRUE(out.good()) << path;
}

// SSIM of each pair by skimage; the test fails (with the reason) if python3 or skimage is missing.
std::vector<double> skimage_ssim(const std::vector<std::pair<RgbImage, RgbImage>>& pairs) {
  testing::TempDir dir;
  std::string arguments;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto truth = dir.file("truth" + std::to_string(i) + ".f32");
    const auto test = dir.file("test" + std::to_string(i) + ".f32");
    write_floats(truth, pairs[i].first);
    write_floats(test, pairs[i].second);
    arguments += " " + std::to_string(pairs[i].first.width) + " " +
                 std::to_string(pairs[i].first.height) + " '" + truth + "' '" + test + "'";
  }
  const std::string script =
      "'" + testing::source_path("tests/python/ssim_reference.py") + "'" + arguments;
  // The interpreter: $OSVP_PYTHON, else the first of python3 on the PATH and Debian's own
  // /usr/bin/python3 (where python3-skimage installs; a pyenv python3 on the PATH lacks it)
  // that can import skimage. None: the test fails with each one's message.
  std::vector<std::string> interpreters = {"python3", "/usr/bin/python3"};
  if (const char* chosen = std::getenv("OSVP_PYTHON")) interpreters = {chosen};
  testing::CommandResult result;
  std::string tried;
  for (const auto& python : interpreters) {
    result = testing::run_command("'" + python + "' " + script);
    if (result.exit_code != 3) break;
    tried += "\n  " + python + ": " + result.err;
  }
  EXPECT_EQ(result.exit_code, 0)
      << "python3 with scikit-image (Debian python3-skimage) is needed for this test; tried:"
      << tried << result.err;
  std::vector<double> values;
  std::istringstream in(result.out);
  for (double v = 0; in >> v;) values.push_back(v);
  return values;
}

// Random pairs, a random image and its perturbation, a structured image against a noisy copy,
// a shifted pattern and a constant image.
void add_pairs(int width, int height, std::uint64_t seed,
               std::vector<std::pair<RgbImage, RgbImage>>& pairs) {
  Random random(seed);
  pairs.emplace_back(random_image(width, height, random), random_image(width, height, random));
  const auto a = random_image(width, height, random);
  pairs.emplace_back(a, perturbed(a, 0.1, random));
  const auto s = structured_image(width, height, 0);
  pairs.emplace_back(s, perturbed(s, 0.05, random));
  pairs.emplace_back(s, structured_image(width, height, 0.7));
  pairs.emplace_back(s, constant_image(width, height, 1, 1, 1));
}

TEST(ImageMetrics, SsimAgreesWithScikitImage) {
  std::vector<std::pair<RgbImage, RgbImage>> pairs;
  add_pairs(40, 30, 1, pairs);
  add_pairs(23, 17, 2, pairs);  // odd sizes: the reflected border and the crop
  add_pairs(11, 11, 3, pairs);  // the smallest image: one window
  const auto reference = skimage_ssim(pairs);
  ASSERT_EQ(reference.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const double ours = ssim(pairs[i].first, pairs[i].second);
    const auto size =
        std::to_string(pairs[i].first.width) + "x" + std::to_string(pairs[i].first.height);
    EXPECT_NEAR(ours, reference[i], 1e-4) << "pair " << i << " of " << size;
    // In fact the two agree to rounding; the tight bound catches a border-rule mistake that
    // 1e-4 might let through on some image.
    EXPECT_NEAR(ours, reference[i], 1e-9) << "pair " << i << " of " << size;
  }
}

}  // namespace
}  // namespace osvp
