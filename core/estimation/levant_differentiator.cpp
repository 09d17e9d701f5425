#include "core/estimation/levant_differentiator.hpp"

#include <cmath>
#include <stdexcept>

namespace raisc {
namespace {
constexpr double kLambda[] = {1.1, 1.5, 2.0, 3.0, 5.0, 8.0};
}  // namespace

LevantCoeffs::LevantCoeffs(int n, double lipschitz, double T) : order(n), period(T) {
  if (n < 1 || n > kLevantMaxOrder || !(lipschitz > 0) || !(T > 0))
    throw std::invalid_argument("LevantDifferentiator: order in [1, 5], L > 0, T > 0");
  for (int i = 0; i <= n; ++i) gain[static_cast<std::size_t>(i)] = kLambda[n - i] * std::pow(lipschitz, 1.0 / (n - i + 1));
}

LevantDifferentiator::LevantDifferentiator(int order, double lipschitz, double period)
    : c_(order, lipschitz, period), z_(static_cast<std::size_t>(order) + 1, 0.0) {}

const std::vector<double>& LevantDifferentiator::update(double f) {
  levant_update(c_, c_.gain.data(), s_, f);
  for (std::size_t i = 0; i < z_.size(); ++i) z_[i] = s_.z[i];
  return z_;
}

}  // namespace raisc
