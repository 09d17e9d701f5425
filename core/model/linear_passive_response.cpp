#include "core/model/linear_passive_response.hpp"

#include <cmath>
#include <numbers>

namespace raisc {

PassiveResponse linear_passive_response(const VehicleParams& v, double f) {
  using C = std::complex<double>;
  const double w = 2.0 * std::numbers::pi * f;
  const C jw(0.0, w);
  const C c = jw * v.damping + v.spring_stiffness;
  const C a11 = -w * w * v.sprung_mass + c;
  const C a22 = -w * w * v.unsprung_mass + c + v.tire_stiffness;
  const C det = a11 * a22 - c * c;
  const C xw = a11 * v.tire_stiffness / det;
  const C xb = c * v.tire_stiffness / det;
  return {-w * w * xb, xb - xw, xw - 1.0, -w * w * xw};
}

PassiveRms linear_passive_rms(const VehicleParams& v, const std::vector<Harmonic>& road) {
  double a = 0, s = 0, t = 0, ww = 0;
  for (const auto& h : road) {
    const auto r = linear_passive_response(v, h.frequency);
    const double p = 0.5 * h.amplitude * h.amplitude;
    a += std::norm(r.body_acc) * p;
    s += std::norm(r.stroke) * p;
    t += std::norm(r.tire_deflection) * p;
    ww += std::norm(r.wheel_acc) * p;
  }
  const double k = v.tire_stiffness / v.static_tire_load();
  return {std::sqrt(a), std::sqrt(s), k * std::sqrt(t), std::sqrt(ww)};
}

}  // namespace raisc
