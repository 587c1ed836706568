// Summary statistics for studies and the paper's tables: mean, sample standard deviation,
// median, geometric mean, and the paired t-test the paper uses between consecutive alphas.
#pragma once

#include <vector>

namespace osvp {

double mean_of(const std::vector<double>& values);
// Sample standard deviation (n - 1 in the denominator); 0 for fewer than two values.
double standard_deviation_of(const std::vector<double>& values);
double median_of(std::vector<double> values);
// exp(mean(log v)); values must be > 0.
double geometric_mean_of(const std::vector<double>& values);

struct PairedTTest {
  int pairs = 0;
  double mean_difference = 0;  // mean of a_i - b_i
  double t = 0;
  int degrees_of_freedom = 0;
  double p_two_sided = 1;  // 1 when undefined (fewer than 2 pairs, or all differences equal)
};

// Student's paired t-test of a against b (same length). The p-value uses the regularized
// incomplete beta function: p = I_{df / (df + t^2)}(df / 2, 1 / 2).
PairedTTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace osvp
