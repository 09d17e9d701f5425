#pragma once
// Mean and 95 % confidence interval of a figure over independent road
// realisations (Student t, two-sided). A figure that is not defined (the
// mean of nothing, the spread of one sample) is NaN here and an empty field
// in every table (core/io/csv_row.hpp), never 0.
#include <vector>

namespace raisc {

struct SampleSummary {
  int n = 0;
  double mean;       ///< NaN when n = 0
  double stddev;     ///< sample standard deviation (n - 1); NaN when n < 2
  double ci95_half;  ///< t_{0.975, n-1} s / sqrt(n); NaN when n < 2
  double min, max;   ///< NaN when n = 0
};

SampleSummary summarize(const std::vector<double>& x);

/// Two-sided 97.5 % quantile of Student's t with dof >= 1 degrees of
/// freedom (Boost.Math); NaN for dof < 1.
double student_t975(int dof);

}  // namespace raisc
