#pragma once
// ISO 8608 road by harmonic superposition (paper eqs 4-5):
//
//   q(t) = sum_{K=1..M} sqrt(2 G(f_K) (f2 - f1)/M) sin(2 pi f_K t + Phi_K)
//
// with f_K the midpoints of M equal parts of [f1, f2] [Hz], G the temporal
// one-sided PSD at the vehicle speed and Phi_K i.i.d. uniform on [0, 2 pi).
#include <cstddef>
#include <vector>

#include "core/random/rng.hpp"

namespace raisc {

struct Harmonic {
  double frequency = 0.0;  ///< f_K [Hz]
  double amplitude = 0.0;  ///< sqrt(2 G(f_K) df) [m]
  double phase = 0.0;      ///< Phi_K [rad]
};

struct HarmonicRoadSpec {
  double gq0 = 64e-6;     ///< G_q(n0) [m^3]
  double speed = 40.0 / 3.6;  ///< v [m/s]
  double waviness = 2.0;  ///< W [-]
  double f_min = 0.33;    ///< f1 [Hz]
  double f_max = 28.3;    ///< f2 [Hz]
  int harmonics = 200;    ///< M [-]
};

/// The M harmonics of eq (5); phases drawn from rng in order K = 1..M.
std::vector<Harmonic> iso8608_harmonics(const HarmonicRoadSpec& spec, Rng& rng);

/// Samples q(k dt), k = 0..n-1, of a sum of harmonics. Uses a rotating
/// phasor per harmonic (one complex multiply per sample), re-synchronised
/// with exact sin/cos every 1024 samples, so the cost is O(n M) multiplies
/// and O(n M / 1024) sines and the drift stays below 1e-12 relative.
/// Each sample sums its harmonics in order K = 1..M; simd::kLanes blocks of
/// 1024 samples advance together, one per lane (harmonic_synthesis.cpp,
/// built with the lane flags), which gives the same bits as one block
/// after the other (tests/road_test.cpp).
std::vector<double> synthesize_harmonics(const std::vector<Harmonic>& h, double dt, std::size_t n);

}  // namespace raisc
