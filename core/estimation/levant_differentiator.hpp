#pragma once
// Levant's robust exact differentiator of order n (Levant 2003, the
// recursive form), the sliding-mode family's own estimator:
//   z_0' = v_0,  v_0 = -lambda_n L^(1/(n+1)) |z_0 - f|^(n/(n+1)) sign(z_0 - f) + z_1
//   z_i' = v_i,  v_i = -lambda_(n-i) L^(1/(n-i+1)) |z_i - v_(i-1)|^((n-i)/(n-i+1)) sign(z_i - v_(i-1)) + z_(i+1)
//   z_n' = -lambda_0 L sign(z_n - v_(n-1))
// with lambda_0..5 = 1.1, 1.5, 2, 3, 5, 8 and L >= |f^(n+1)|. Then z_i
// tracks f^(i); with measurement noise of magnitude eps the error of z_i is
// O(eps^((n+1-i)/(n+1))) (and O(L T^(n+1-i)) from the sampling period T).
// Integrated by explicit Euler at the sampling period.
#include <vector>

namespace raisc {

class LevantDifferentiator {
 public:
  /// order n in [1, 5]; L > 0; period T > 0.
  LevantDifferentiator(int order, double lipschitz, double period);
  /// Feeds one sample f(t_k); returns z (z[0] ~ f, z[1] ~ f', ...).
  const std::vector<double>& update(double f);
  const std::vector<double>& z() const { return z_; }

 private:
  int n_;
  double L_, T_;
  std::vector<double> z_, v_, gain_;
  bool started_ = false;
};

}  // namespace raisc
