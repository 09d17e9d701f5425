#include "core/classify/iso_psd.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/road/iso8608.hpp"
#include "core/signal/butterworth.hpp"

namespace raisc {

std::string IsoPsdParams::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(sprung_mass) || !positive(unsprung_mass) || !positive(tire_stiffness))
    return "iso_psd: sprung_mass, unsprung_mass and tire_stiffness must be finite and > 0";
  if (!positive(n_min) || !positive(n_max) || !(n_min < n_max) || n_max > 100)
    return "iso_psd.n_min, n_max: must satisfy 0 < n_min < n_max <= 100 cycles/m";
  if (!positive(periods) || periods > 1000) return "iso_psd.periods: must lie in (0, 1000]";
  if (!(f_max_fraction > 0 && f_max_fraction <= 1)) return "iso_psd.f_max_fraction: must lie in (0, 1]";
  if (!(std::isfinite(waviness) && waviness >= 0 && waviness <= 5)) return "iso_psd.waviness: must lie in [0, 5]";
  if (min_bins < 1 || min_bins > 100000) return "iso_psd.min_bins: must lie in [1, 100000]";
  if (tapers < 1 || tapers > 16) return "iso_psd.tapers: must lie in [1, 16]";
  return {};
}

int iso8608_class_of_gq0(double gq0) {
  if (!(gq0 > 0)) return 0;
  const double k = std::log(gq0 / RoadClass::from_index(0).gq0()) / std::log(4.0);
  return std::clamp(static_cast<int>(std::floor(k + 0.5)), 0, 7);
}

IsoPsdEstimate estimate_iso_psd(const double* aw, const double* ab, int n, double rate, double v,
                                const IsoPsdParams& p, const IsoPsdFilter& filter) {
  IsoPsdEstimate e;
  const double frame = n / rate;
  const double f_lo = std::max(p.periods / frame, p.n_min * v);
  const double f_hi = std::min({p.f_max_fraction * filter.cutoff, p.n_max * v, 0.5 * rate});
  const int k_lo = static_cast<int>(std::ceil(f_lo * frame - 1e-9));
  const int k_hi = static_cast<int>(std::floor(f_hi * frame + 1e-9));
  e.bins = std::max(0, k_hi - k_lo + 1);
  e.n_lo = k_lo / frame / v;
  e.n_hi = k_hi / frame / v;
  if (e.bins < p.min_bins) return e;
  double mw = 0, mb = 0;
  for (int i = 0; i < n; ++i) {
    mw += aw[i];
    mb += ab[i];
  }
  mw /= n;
  mb /= n;
  // Sine tapers (orthonormal: sum_i w_j(i)^2 = 1).
  const int K = p.tapers;
  std::vector<double> w(static_cast<std::size_t>(K) * static_cast<std::size_t>(n));
  for (int j = 0; j < K; ++j)
    for (int i = 0; i < n; ++i)
      w[static_cast<std::size_t>(j * n + i)] =
          std::sqrt(2.0 / (n + 1)) * std::sin(std::numbers::pi * (j + 1) * (i + 1) / (n + 1));
  const double n0 = kIsoReferenceSpatialFrequency;
  double sum = 0;
  for (int k = k_lo; k <= k_hi; ++k) {
    const double f = k / frame, om = 2.0 * std::numbers::pi * f;
    const std::complex<double> step = std::polar(1.0, -2.0 * std::numbers::pi * k / n);
    double g = 0;  // multitaper PSD [m^2/Hz]
    for (int j = 0; j < K; ++j) {
      // DFT bin k of the tapered accelerations by a rotating phasor.
      std::complex<double> Aw{0, 0}, Ab{0, 0}, z{1, 0};
      const double* wj = w.data() + static_cast<std::size_t>(j * n);
      for (int i = 0; i < n; ++i) {
        Aw += wj[i] * (aw[i] - mw) * z;
        Ab += wj[i] * (ab[i] - mb) * z;
        z *= step;
        if ((i & 255) == 255) z = std::polar(1.0, -2.0 * std::numbers::pi * k * (i + 1) / n);
      }
      const std::complex<double> Xf = -Aw / (om * om) + (p.unsprung_mass * Aw + p.sprung_mass * Ab) / p.tire_stiffness;
      g += 2.0 * std::norm(Xf) / rate / K;
    }
    g /= butterworth_gain_squared(filter.order, filter.cutoff, filter.input_rate, f);
    const double nk = f / v;
    sum += v * g * std::pow(nk / n0, p.waviness);
  }
  e.gq0 = sum / e.bins;
  e.cls = iso8608_class_of_gq0(e.gq0);
  return e;
}

}  // namespace raisc
