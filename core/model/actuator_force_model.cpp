#include "core/model/actuator_force_model.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/signal/cubic_spline.hpp"

namespace raisc {

ActuatorInputGrid make_actuator_input_grid(const std::vector<double>& t, const std::vector<double>& u,
                                           const std::vector<double>& v, double max_step, double stiffness_per_m,
                                           double stiffness_floor, double max_substeps) {
  ActuatorInputGrid g;
  const std::size_t n = t.size();
  g.first.assign(n, 0);
  if (n < 2) return g;
  const CubicSpline su(t, u), sv(t, v);
  auto add_pieces = [&](std::size_t i, double a, double b) {
    // Stiffness bound over the piece from its largest |U| (ends and middle).
    const double umax = std::max({std::abs(su.at(i, a)), std::abs(su.at(i, 0.5 * (a + b))), std::abs(su.at(i, b))});
    double h = max_step;
    const double lambda = stiffness_per_m * umax + stiffness_floor;
    if (lambda > 0) h = std::min(h, 1.0 / lambda);
    const double m = std::ceil((b - a) / h);
    if (static_cast<double>(g.steps.size()) + m > max_substeps)
      throw std::length_error("the actuator model needs more than " + std::to_string(max_substeps) +
                              " RK4 sub-steps on this record");
    const std::size_t k = static_cast<std::size_t>(std::max(1.0, m));
    const double hs = (b - a) / static_cast<double>(k);
    for (std::size_t j = 0; j < k; ++j) {
      const double t0 = a + hs * static_cast<double>(j), t1 = j + 1 == k ? b : t0 + hs, tm = 0.5 * (t0 + t1);
      g.steps.push_back({t1 - t0, su.at(i, t0), su.at(i, tm), su.at(i, t1), sv.at(i, t0), sv.at(i, tm), sv.at(i, t1)});
    }
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    g.first[i] = g.steps.size();
    if (u[i] * u[i + 1] < 0.0) {
      const double r = su.root_in(i);
      add_pieces(i, t[i], r);
      g.steps.back().u1 = 0.0;  // the located zero: U's sign is the piece's own on either side
      const std::size_t mark = g.steps.size();
      add_pieces(i, r, t[i + 1]);
      g.steps[mark].u0 = 0.0;
      ++g.valve_zero_crossings;
    } else {
      add_pieces(i, t[i], t[i + 1]);
    }
  }
  g.first[n - 1] = g.steps.size();
  return g;
}

}  // namespace raisc
