#include "core/signal/wavelet_packet.hpp"

#include "core/config/config_error.hpp"

namespace raisc {

namespace {
Wavelet from_lowpass(const std::string& name, std::vector<double> lo) {
  Wavelet w{name, lo, {}};
  const std::size_t n = lo.size();
  w.hi.resize(n);
  for (std::size_t i = 0; i < n; ++i) w.hi[i] = (i % 2 ? -1.0 : 1.0) * lo[n - 1 - i];
  return w;
}

/// Index of x[2k + i - (L/2 - 1)] with periodic extension: PyWavelets'
/// down-sampling phase for mode='periodization' (pywt.dwt, WaveletPacket),
/// checked against it to 1e-15 for haar, db2, db4, sym4 and odd lengths.
std::size_t periodic_index(std::size_t k, std::size_t i, std::size_t l, std::size_t n) {
  const long v = static_cast<long>(2 * k + i) - static_cast<long>(l / 2 - 1);
  const long m = static_cast<long>(n);
  return static_cast<std::size_t>(((v % m) + m) % m);
}

void analysis(const std::vector<double>& in, const Wavelet& w, std::vector<double>& a, std::vector<double>& d) {
  std::vector<double> x = in;
  if (x.size() % 2) x.push_back(x.back());
  const std::size_t n = x.size(), half = n / 2, l = w.lo.size();
  a.assign(half, 0.0);
  d.assign(half, 0.0);
  for (std::size_t k = 0; k < half; ++k)
    for (std::size_t i = 0; i < l; ++i) {
      const double v = x[periodic_index(k, i, l, n)];
      a[k] += w.lo[i] * v;
      d[k] += w.hi[i] * v;
    }
}
}  // namespace

const std::vector<std::string>& wavelet_names() {
  static const std::vector<std::string> n = {"haar", "db2", "db4", "sym4"};
  return n;
}

Wavelet make_wavelet(const std::string& name) {
  if (name == "haar") return from_lowpass(name, {0.7071067811865476, 0.7071067811865476});
  if (name == "db2")
    return from_lowpass(name, {0.48296291314469025, 0.836516303737469, 0.22414386804185735, -0.12940952255092145});
  if (name == "db4")
    return from_lowpass(name, {0.23037781330885523, 0.7148465705525415, 0.6308807679295904, -0.02798376941698385,
                               -0.18703481171888114, 0.030841381835986965, 0.032883011666982945, -0.010597401784997278});
  if (name == "sym4")
    return from_lowpass(name, {0.0322231006040427, -0.012603967262037833, -0.09921954357684722, 0.29785779560527736,
                               0.8037387518059161, 0.49761866763201545, -0.02963552764599851, -0.07576571478927333});
  throw ConfigError("wavelet '" + name + "': must be one of haar, db2, db4, sym4");
}

std::vector<PacketNode> wavelet_packet_level(const std::vector<double>& x, const Wavelet& w, int levels) {
  std::vector<PacketNode> level{{"", x}};
  for (int l = 0; l < levels; ++l) {
    std::vector<PacketNode> next;
    next.reserve(level.size() * 2);
    for (const auto& node : level) {
      PacketNode a{node.path + "a", {}}, d{node.path + "d", {}};
      analysis(node.coeffs, w, a.coeffs, d.coeffs);
      next.push_back(std::move(a));
      next.push_back(std::move(d));
    }
    level = std::move(next);
  }
  return level;
}

std::vector<double> wavelet_synthesis_step(const std::vector<double>& a, const std::vector<double>& d, const Wavelet& w) {
  const std::size_t half = a.size(), n = 2 * half, l = w.lo.size();
  std::vector<double> x(n, 0.0);
  for (std::size_t k = 0; k < half; ++k)
    for (std::size_t i = 0; i < l; ++i) {
      const std::size_t m = periodic_index(k, i, l, n);
      x[m] += w.lo[i] * a[k] + w.hi[i] * d[k];
    }
  return x;
}

std::string packet_path_for_frequency_index(int k, int level) {
  const int g = k ^ (k >> 1);
  std::string p(static_cast<std::size_t>(level), 'a');
  for (int b = 0; b < level; ++b)
    if (g & (1 << (level - 1 - b))) p[static_cast<std::size_t>(b)] = 'd';
  return p;
}

int frequency_index_of_path(const std::string& path) {
  int g = 0;
  for (char c : path) g = (g << 1) | (c == 'd');
  int k = 0;
  for (; g; g >>= 1) k ^= g;
  return k;
}

std::pair<double, double> packet_band(const std::string& path, double fs) {
  const double width = 0.5 * fs / static_cast<double>(1 << path.size());
  const int k = frequency_index_of_path(path);
  return {k * width, (k + 1) * width};
}

}  // namespace raisc
