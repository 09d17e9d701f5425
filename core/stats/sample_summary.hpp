#pragma once
// Mean and 95 % confidence interval of a figure over independent road
// realisations (Student t, two-sided).
#include <vector>

namespace raisc {

struct SampleSummary {
  int n = 0;
  double mean = 0.0;
  double stddev = 0.0;      ///< sample standard deviation (n - 1)
  double ci95_half = 0.0;   ///< t_{0.975, n-1} s / sqrt(n); 0 when n < 2
  double min = 0.0, max = 0.0;
};

SampleSummary summarize(const std::vector<double>& x);

/// Two-sided 97.5 % quantile of Student's t with dof degrees of freedom.
double student_t975(int dof);

}  // namespace raisc
