#include "analysis/evaluation/image_metrics.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "instances/base/error.hpp"

namespace osvp {
namespace {

constexpr int kRadius = 5;  // int(truncate 3.5 * sigma 1.5 + 0.5), as scipy.ndimage
constexpr double kSigma = 1.5;

void check_same_size(const RgbImage& truth, const RgbImage& test) {
  if (truth.width != test.width || truth.height != test.height) {
    throw InputError("image metrics: images differ in size (" + std::to_string(truth.width) + "x" +
                     std::to_string(truth.height) + " and " + std::to_string(test.width) + "x" +
                     std::to_string(test.height) + ")");
  }
  const auto expected =
      3 * static_cast<std::size_t>(truth.width) * static_cast<std::size_t>(truth.height);
  if (truth.rgb.size() != expected || test.rgb.size() != expected) {
    throw InputError("image metrics: pixel buffer does not match the image size");
  }
}

std::array<double, 2 * kRadius + 1> gaussian_weights() {
  std::array<double, 2 * kRadius + 1> w{};
  double sum = 0;
  for (int i = -kRadius; i <= kRadius; ++i) {
    w[static_cast<std::size_t>(i + kRadius)] = std::exp(-0.5 * i * i / (kSigma * kSigma));
    sum += w[static_cast<std::size_t>(i + kRadius)];
  }
  for (auto& v : w) v /= sum;
  return w;
}

// Index reflected about the edge (half-sample symmetric, scipy's 'reflect'); n >= 1.
int reflect(int i, int n) {
  const int period = 2 * n;
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - 1 - i;
}

// Separable Gaussian filter of a W x H map: along x, then along y.
std::vector<double> filtered(const std::vector<double>& map, int width, int height) {
  static const auto w = gaussian_weights();
  std::vector<double> rows(map.size()), out(map.size());
  for (int y = 0; y < height; ++y) {
    const double* line = map.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int k = -kRadius; k <= kRadius; ++k) {
        s += w[static_cast<std::size_t>(k + kRadius)] * line[reflect(x + k, width)];
      }
      rows[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x)] = s;
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double s = 0;
      for (int k = -kRadius; k <= kRadius; ++k) {
        s += w[static_cast<std::size_t>(k + kRadius)] *
             rows[static_cast<std::size_t>(reflect(y + k, height)) *
                      static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
      }
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
          static_cast<std::size_t>(x)] = s;
    }
  }
  return out;
}

double channel_ssim(const RgbImage& truth, const RgbImage& test, int channel) {
  const int width = truth.width, height = truth.height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = truth.rgb[3 * i + static_cast<std::size_t>(channel)];
    y[i] = test.rgb[3 * i + static_cast<std::size_t>(channel)];
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const auto ux = filtered(x, width, height), uy = filtered(y, width, height);
  const auto uxx = filtered(xx, width, height), uyy = filtered(yy, width, height);
  const auto uxy = filtered(xy, width, height);
  constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;
  double sum = 0;
  for (int py = kRadius; py < height - kRadius; ++py) {
    for (int px = kRadius; px < width - kRadius; ++px) {
      const std::size_t i = static_cast<std::size_t>(py) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(px);
      const double vx = uxx[i] - ux[i] * ux[i], vy = uyy[i] - uy[i] * uy[i];
      const double vxy = uxy[i] - ux[i] * uy[i];
      sum += ((2 * ux[i] * uy[i] + kC1) * (2 * vxy + kC2)) /
             ((ux[i] * ux[i] + uy[i] * uy[i] + kC1) * (vx + vy + kC2));
    }
  }
  return sum /
         (static_cast<double>(width - 2 * kRadius) * static_cast<double>(height - 2 * kRadius));
}

}  // namespace

double mse(const RgbImage& truth, const RgbImage& test) {
  check_same_size(truth, test);
  if (truth.rgb.empty()) throw InputError("image metrics: empty image");
  double sum = 0;
  for (std::size_t i = 0; i < truth.rgb.size(); ++i) {
    const double d = static_cast<double>(truth.rgb[i]) - static_cast<double>(test.rgb[i]);
    sum += d * d;
  }
  return sum / static_cast<double>(truth.rgb.size());
}

double psnr(const RgbImage& truth, const RgbImage& test) {
  const double error = mse(truth, test);
  if (error == 0) return std::numeric_limits<double>::infinity();
  return -10 * std::log10(error);
}

double ssim(const RgbImage& truth, const RgbImage& test) {
  check_same_size(truth, test);
  if (truth.width < 2 * kRadius + 1 || truth.height < 2 * kRadius + 1) {
    throw InputError("image metrics: SSIM needs images of at least 11x11 pixels, not " +
                     std::to_string(truth.width) + "x" + std::to_string(truth.height));
  }
  double sum = 0;
  for (int c = 0; c < 3; ++c) sum += channel_ssim(truth, test, c);
  return sum / 3;
}

}  // namespace osvp
