// Summary statistics and the paired t-test, against hand-computed values and t-table quantiles.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/statistics/descriptive.hpp"

namespace osvp {
namespace {

TEST(Statistics, DescriptiveValuesByHand) {
  const std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean_of(v), 5.0);
  EXPECT_NEAR(standard_deviation_of(v), std::sqrt(32.0 / 7.0),
              1e-15);  // sum of squares 32, n - 1 = 7
  EXPECT_DOUBLE_EQ(median_of(v), 4.5);
  EXPECT_NEAR(geometric_mean_of({1, 10, 100}), 10.0, 1e-12);
  EXPECT_TRUE(std::isnan(mean_of({})));
}

TEST(Statistics, PairedTTestMatchesTTableQuantiles) {
  // Differences with mean m and sd s give t = m / (s / sqrt(n)); choose them to hit the
  // two-sided 5 % quantile of t with 10 degrees of freedom (2.228139) and the 1 % one with 5
  // (4.032143).
  auto with_t = [](double t, int n) {
    std::vector<double> d(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      d[static_cast<std::size_t>(i)] = (i % 2 ? 1.0 : -1.0);  // mean 0 (n even) or 1/n
    // Shift to the mean that gives t.
    const double mean = [&] {
      double s = 0;
      for (double x : d) s += x;
      return s / n;
    }();
    double ss = 0;
    for (double x : d) ss += (x - mean) * (x - mean);
    const double sd = std::sqrt(ss / (n - 1));
    for (double& x : d) x += t * sd / std::sqrt(static_cast<double>(n)) - mean;
    return d;
  };
  const auto d11 = with_t(2.228139, 11);
  const PairedTTest a = paired_t_test(d11, std::vector<double>(d11.size(), 0.0));
  EXPECT_EQ(a.degrees_of_freedom, 10);
  EXPECT_NEAR(a.t, 2.228139, 1e-9);
  EXPECT_NEAR(a.p_two_sided, 0.05, 2e-6);
  const auto d6 = with_t(4.032143, 6);
  const PairedTTest b = paired_t_test(d6, std::vector<double>(d6.size(), 0.0));
  EXPECT_NEAR(b.p_two_sided, 0.01, 2e-6);
  // Reversing the pairs flips t, not p.
  const PairedTTest c = paired_t_test(std::vector<double>(d6.size(), 0.0), d6);
  EXPECT_NEAR(c.t, -b.t, 1e-12);
  EXPECT_NEAR(c.p_two_sided, b.p_two_sided, 1e-15);
}

TEST(Statistics, PairedTTestDegenerateCases) {
  EXPECT_EQ(paired_t_test({1}, {2}).p_two_sided, 1.0);
  EXPECT_EQ(paired_t_test({1, 2, 3}, {1, 2, 3}).p_two_sided, 1.0);
  EXPECT_EQ(paired_t_test({2, 3, 4}, {1, 2, 3}).p_two_sided, 0.0);  // constant nonzero difference
  EXPECT_THROW(paired_t_test({1, 2}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace osvp
