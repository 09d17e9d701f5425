#pragma once
// One-sided power spectral density by Welch's method (Hann window, 50 %
// overlap by default, density scaling: sum(P) df = variance).
#include <cstddef>
#include <vector>

namespace raisc {

struct Psd {
  std::vector<double> frequency;  ///< [Hz]
  std::vector<double> density;    ///< [unit^2/Hz]
};

/// Throws std::invalid_argument when x is shorter than one segment.
Psd welch_psd(const std::vector<double>& x, double sample_rate, std::size_t segment,
              double overlap = 0.5);

}  // namespace raisc
