#include "core/classify/frame_features.hpp"

#include <cmath>

#include "core/config/config_error.hpp"

namespace raisc {

BasicStats basic_stats(const std::vector<double>& x) {
  BasicStats s;
  if (x.empty()) return s;
  double m = 0, q = 0, r = 0;
  for (double v : x) {
    m += v;
    q += v * v;
    r += std::sqrt(std::abs(v));
  }
  const double n = static_cast<double>(x.size());
  m /= n;
  s.var = std::max(0.0, q / n - m * m);
  s.rms = std::sqrt(q / n);
  s.sra = (r / n) * (r / n);
  return s;
}

std::vector<std::string> feature_names(const std::vector<std::string>& nodes) {
  std::vector<std::string> n = {"VAR(time)", "SRA(time)", "RMS(time)"};
  for (const auto& p : nodes)
    for (const char* f : {"VAR", "SRA", "RMS"}) n.push_back(std::string(f) + "(" + p + ")");
  return n;
}

std::vector<double> frame_features(const std::vector<double>& frame, const Wavelet& w, int levels,
                                   const std::vector<std::string>& nodes) {
  std::vector<double> out;
  const BasicStats t = basic_stats(frame);
  out = {t.var, t.sra, t.rms};
  if (nodes.empty()) return out;
  const auto level = wavelet_packet_level(frame, w, levels);
  for (const auto& p : nodes) {
    if (static_cast<int>(p.size()) != levels) throw ConfigError("node '" + p + "' is not at level " + std::to_string(levels));
    const PacketNode* found = nullptr;
    for (const auto& n : level)
      if (n.path == p) found = &n;
    if (!found) throw ConfigError("node '" + p + "': not a packet path of 'a'/'d'");
    const BasicStats s = basic_stats(found->coeffs);
    out.insert(out.end(), {s.var, s.sra, s.rms});
  }
  return out;
}

}  // namespace raisc
