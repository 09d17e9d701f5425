#pragma once
// Model-based road classification (method iso_psd, no training): the road
// profile is reconstructed from the two accelerometers and the vehicle
// model, its ISO 8608 displacement PSD is fitted over the spatial band, and
// the class is named by the ISO 8608 class limits.
//
// Reconstruction (eq 1, tyre linear and in contact): the wheel's equation
//   m_w xw'' = F_s + c_p (xb' - xw') - F_a - k_t (x_w - x_f)
// with the body's m_b xb'' = -F_s - c_p (xb' - xw') + F_a gives the tyre
// force from the accelerations alone,
//   k_t (x_f - x_w) = m_w xw'' + m_b xb''        [N]
// (the suspension force on the wheel is -m_b xb''; spring, damper and
// actuator force need not be known), so per DFT bin of a frame,
//   X_f(f) = -A_w(f) / (2 pi f)^2 + (m_w A_w(f) + m_b A_b(f)) / k_t   [m s].
// The frame's multitaper periodogram (K sine tapers w_j(i) = sqrt(2/(N+1))
// sin(pi j (i+1) / (N+1)), Riedel & Sidorenko 1995; mean removed;
// one-sided; divided by the anti-alias filter's |H(f)|^2) is the temporal
// PSD G(f) [m^2/Hz]; K = 3 halves the spread of log G_d(n0) of a single Hann
// window on a 1 s frame (docs/classifier.md);
// at speed v the spatial PSD is G_d(n) = v G(f) at n = f / v [cycles/m].
// Fit (ISO 8608 with W fixed, eq 3): G_d(n0) = mean over the band's bins of
// G_d(n_k) (n_k / n0)^W, the least-squares estimate of a periodogram whose
// bins are exponentially distributed about the model. Band: n in
// [n_min, n_max] and f in [periods / frame, f_max_fraction * cutoff].
// Class: the nearest class mean on a log scale, i.e. the ISO 8608 limits
// at the geometric means of neighbouring classes (A < 32e-6 m^3 <= B <
// 128e-6 <= C ...), clamped to A..H.
#include <string>
#include <vector>

#include "core/model/vehicle_params.hpp"

namespace raisc {

struct IsoPsdParams {
  double sprung_mass = VehicleParams{}.sprung_mass;        ///< m_b [kg]
  double unsprung_mass = VehicleParams{}.unsprung_mass;    ///< m_w [kg]
  double tire_stiffness = VehicleParams{}.tire_stiffness;  ///< k_t [N/m]
  double n_min = 0.011;             ///< lowest spatial frequency fitted [cycles/m] (ISO 8608's range)
  double n_max = 2.83;              ///< highest spatial frequency fitted [cycles/m]
  double periods = 3.0;             ///< lowest frequency = periods / frame [Hz]
  double f_max_fraction = 0.6;      ///< highest frequency = f_max_fraction * cutoff [Hz]
  double waviness = 2.0;            ///< W of eq (3) [-]
  int min_bins = 4;                 ///< fewer bins in the band: the frame is 'unknown'
  int tapers = 3;                   ///< K sine tapers of the multitaper periodogram

  /// First rule broken ("" if none); names keys as "iso_psd.<key>".
  std::string validate() const;
};

/// What the anti-alias filter did to the frame (for the |H|^2 correction).
struct IsoPsdFilter {
  int order = 4;
  double cutoff = 50.0;      ///< [Hz]
  double input_rate = 200.0; ///< rate the filter ran at [Hz]
};

struct IsoPsdEstimate {
  double gq0 = 0.0;  ///< fitted G_d(n0) [m^3]
  int bins = 0;      ///< DFT bins in the band
  int cls = -1;      ///< 0 = A .. 7 = H; -1 when bins < min_bins
  double n_lo = 0, n_hi = 0;  ///< band actually fitted [cycles/m]
};

/// The estimate of one frame of `n` samples at `rate` [Hz] (wheel and body
/// acceleration [m/s^2], already anti-alias filtered) at speed v [m/s] > 0.
IsoPsdEstimate estimate_iso_psd(const double* wheel_acc, const double* body_acc, int n, double rate, double speed,
                                const IsoPsdParams& p, const IsoPsdFilter& filter);

/// Class index 0..7 of G_d(n0) [m^3] by the ISO 8608 limits.
int iso8608_class_of_gq0(double gq0);

}  // namespace raisc
