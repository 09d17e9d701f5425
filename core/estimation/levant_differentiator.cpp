#include "core/estimation/levant_differentiator.hpp"

#include <cmath>
#include <stdexcept>

namespace raisc {
namespace {
constexpr double kLambda[] = {1.1, 1.5, 2.0, 3.0, 5.0, 8.0};
double spow(double x, double p) { return x == 0.0 ? 0.0 : std::copysign(std::pow(std::abs(x), p), x); }
}  // namespace

LevantDifferentiator::LevantDifferentiator(int order, double lipschitz, double period)
    : n_(order), L_(lipschitz), T_(period), z_(static_cast<std::size_t>(order) + 1, 0.0),
      v_(static_cast<std::size_t>(order) + 1, 0.0), gain_(static_cast<std::size_t>(order) + 1, 0.0) {
  if (order < 1 || order > 5 || !(lipschitz > 0) || !(period > 0))
    throw std::invalid_argument("LevantDifferentiator: order in [1, 5], L > 0, T > 0");
  for (int i = 0; i <= n_; ++i) gain_[static_cast<std::size_t>(i)] = kLambda[n_ - i] * std::pow(L_, 1.0 / (n_ - i + 1));
}

const std::vector<double>& LevantDifferentiator::update(double f) {
  if (!started_) {
    z_[0] = f;
    started_ = true;
    return z_;
  }
  double prev = f;  // the quantity z_i tracks: f for i = 0, v_(i-1) after
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double p = static_cast<double>(n_ - i) / (n_ - i + 1);
    v_[k] = -gain_[k] * spow(z_[k] - prev, p) + z_[k + 1];
    prev = v_[k];
  }
  const auto kn = static_cast<std::size_t>(n_);
  v_[kn] = -gain_[kn] * (z_[kn] - prev > 0 ? 1.0 : z_[kn] - prev < 0 ? -1.0 : 0.0);
  for (int i = 0; i <= n_; ++i) z_[static_cast<std::size_t>(i)] += T_ * v_[static_cast<std::size_t>(i)];
  return z_;
}

}  // namespace raisc
