// Image quality metrics of a rendering against its ground truth: MSE, PSNR and SSIM.
//
// Images are RgbImage (linear values in [0, 1], 3 channels); both images of a pair must have the
// same size (InputError otherwise).
//
//   mse  = (1 / 3WH) sum over pixels and channels of (truth - test)^2.
//   psnr = 10 log10(1 / mse)  (peak value 1, all channels pooled); +infinity when mse = 0
//          (identical images), so a mean over views that contains one is +infinity too.
//   ssim (Wang, Bovik, Sheikh, Simoncelli 2004), per channel then averaged over the 3 channels:
//          with Gaussian-weighted local means mu, variances s^2 and covariance s_xy (window 11x11:
//          sigma 1.5, radius 5, weights normalized to sum 1; population statistics),
//          SSIM(p) = (2 mu_x mu_y + C1)(2 s_xy + C2) / ((mu_x^2 + mu_y^2 + C1)(s_x^2 + s_y^2 +
//          C2)), C1 = (0.01 L)^2, C2 = (0.03 L)^2, data range L = 1, and the mean of SSIM(p) over
//          the pixels at least 5 from every border (the windows that lie inside the image). Outside
//          the image the filter reflects it about its edge (d c b a | a b c d | d c b a). This is
//          exactly skimage.metrics.structural_similarity(truth, test, channel_axis=2,
//          data_range=1, gaussian_weights=True, sigma=1.5, use_sample_covariance=False), checked
//          in tests/image_metrics_test.cpp to 1e-4. Images must be at least 11x11.
//
// Costs: mse/psnr O(WH); ssim O(WH x 11 x 5) (separable filter over five maps per channel).
#pragma once

#include "analysis/evaluation/radiance_field.hpp"

namespace osvp {

[[nodiscard]] double mse(const RgbImage& truth, const RgbImage& test);
[[nodiscard]] double psnr(const RgbImage& truth, const RgbImage& test);
[[nodiscard]] double ssim(const RgbImage& truth, const RgbImage& test);

}  // namespace osvp
