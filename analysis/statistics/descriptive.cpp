#include "analysis/statistics/descriptive.hpp"

#include <unsupported/Eigen/SpecialFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace osvp {

double mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::nan("");
  double s = 0;
  for (double v : values) s += v;
  return s / static_cast<double>(values.size());
}

double standard_deviation_of(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double m = mean_of(values);
  double s = 0;
  for (double v : values) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(values.size() - 1));
}

double median_of(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double geometric_mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::nan("");
  double s = 0;
  for (double v : values) {
    if (!(v > 0)) throw std::invalid_argument("geometric mean of a non-positive value");
    s += std::log(v);
  }
  return std::exp(s / static_cast<double>(values.size()));
}

PairedTTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("paired t-test of samples of different sizes");
  PairedTTest r;
  r.pairs = static_cast<int>(a.size());
  if (r.pairs < 2) return r;
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  r.mean_difference = mean_of(d);
  const double sd = standard_deviation_of(d);
  r.degrees_of_freedom = r.pairs - 1;
  if (sd == 0) {
    r.t = r.mean_difference == 0 ? 0 : std::copysign(INFINITY, r.mean_difference);
    r.p_two_sided = r.mean_difference == 0 ? 1.0 : 0.0;
    return r;
  }
  r.t = r.mean_difference / (sd / std::sqrt(static_cast<double>(r.pairs)));
  const double df = r.degrees_of_freedom;
  Eigen::ArrayXd x(1), pa(1), pb(1);
  x << df / (df + r.t * r.t);
  pa << df / 2;
  pb << 0.5;
  r.p_two_sided = Eigen::betainc(pa, pb, x)(0);
  return r;
}

}  // namespace osvp
