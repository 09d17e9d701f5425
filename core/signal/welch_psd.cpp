#include "core/signal/welch_psd.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

namespace raisc {

Psd welch_psd(const std::vector<double>& x, double fs, std::size_t nseg, double overlap) {
  if (nseg < 8 || x.size() < nseg)
    throw std::invalid_argument("welch_psd: signal of " + std::to_string(x.size()) +
                                " samples is shorter than one segment of " + std::to_string(nseg));
  const std::size_t hop = std::max<std::size_t>(1, static_cast<std::size_t>(nseg * (1.0 - overlap)));
  std::vector<double> w(nseg);
  double wss = 0.0;
  for (std::size_t i = 0; i < nseg; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(nseg));
    wss += w[i] * w[i];
  }
  const std::size_t nf = nseg / 2 + 1;
  Psd p;
  p.frequency.resize(nf);
  p.density.assign(nf, 0.0);
  for (std::size_t k = 0; k < nf; ++k) p.frequency[k] = fs * static_cast<double>(k) / static_cast<double>(nseg);
  Eigen::FFT<double> fft;
  std::vector<double> seg(nseg);
  std::vector<std::complex<double>> spec;
  std::size_t count = 0;
  for (std::size_t start = 0; start + nseg <= x.size(); start += hop) {
    double mean = 0.0;
    for (std::size_t i = 0; i < nseg; ++i) mean += x[start + i];
    mean /= static_cast<double>(nseg);
    for (std::size_t i = 0; i < nseg; ++i) seg[i] = (x[start + i] - mean) * w[i];
    fft.fwd(spec, seg);
    for (std::size_t k = 0; k < nf; ++k) p.density[k] += std::norm(spec[k]);
    ++count;
  }
  const double scale = 1.0 / (fs * wss * static_cast<double>(count));
  for (std::size_t k = 0; k < nf; ++k) {
    const bool edge = k == 0 || (nseg % 2 == 0 && k == nf - 1);
    p.density[k] *= scale * (edge ? 1.0 : 2.0);
  }
  return p;
}

}  // namespace raisc
