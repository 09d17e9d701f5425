// Wavelet packet transform: perfect reconstruction and energy preservation
// (orthogonal wavelets), PyWavelets node naming and frequency order, a pure
// sine landing in the node whose band contains it, and a known answer made
// by PyWavelets.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "core/random/rng.hpp"
#include "core/signal/butterworth.hpp"
#include "core/signal/wavelet_packet.hpp"

using namespace raisc;

TEST_CASE("every wavelet reconstructs its input and preserves energy", "[wpt]") {
  Rng rng(4);
  std::vector<double> x(256);
  for (auto& v : x) v = rng.normal();
  double e = 0;
  for (double v : x) e += v * v;
  for (const auto& name : wavelet_names()) {
    const Wavelet w = make_wavelet(name);
    INFO(name);
    // One level: synthesis inverts analysis.
    const auto lvl1 = wavelet_packet_level(x, w, 1);
    const auto back = wavelet_synthesis_step(lvl1[0].coeffs, lvl1[1].coeffs, w);
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(back[i] == Approx(x[i]).margin(1e-12));
    // Six levels: the energy of the 64 leaves is the signal's.
    const auto leaves = wavelet_packet_level(x, w, 6);
    REQUIRE(leaves.size() == 64);
    double el = 0;
    for (const auto& n : leaves)
      for (double c : n.coeffs) el += c * c;
    CHECK(el == Approx(e).epsilon(1e-10));  // coefficients are tabulated to 16 digits
    // The full tree reconstructs level by level.
    std::vector<std::vector<double>> level;
    for (const auto& n : leaves) level.push_back(n.coeffs);
    while (level.size() > 1) {
      std::vector<std::vector<double>> up;
      for (std::size_t i = 0; i < level.size(); i += 2) up.push_back(wavelet_synthesis_step(level[i], level[i + 1], w));
      level = up;
    }
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(level[0][i] == Approx(x[i]).margin(1e-10));
  }
}

TEST_CASE("nodes are named and ordered as PyWavelets does", "[wpt]") {
  const std::vector<std::string> freq_order = {"aa", "ad", "dd", "da"};
  for (int k = 0; k < 4; ++k) {
    CHECK(packet_path_for_frequency_index(k, 2) == freq_order[static_cast<std::size_t>(k)]);
    CHECK(frequency_index_of_path(freq_order[static_cast<std::size_t>(k)]) == k);
  }
  CHECK(packet_path_for_frequency_index(5, 3) == "ddd");
  const auto b = packet_band("aaaadd", 200.0);
  CHECK(b.first == Approx(3.125));
  CHECK(b.second == Approx(4.6875));
  const auto names = wavelet_packet_level(std::vector<double>(64, 1.0), make_wavelet("haar"), 2);
  CHECK(names[0].path == "aa");
  CHECK(names[3].path == "dd");  // natural order
  CHECK_THROWS(make_wavelet("morlet"));
}

TEST_CASE("db4 packets equal PyWavelets' WaveletPacket(mode='periodization') to 1e-10", "[wpt]") {
  // tests/data/wavelet_packet_db4.csv: scripts/reference/make_wavelet_reference.py
  // (pywt, Debian python3-pywt), levels 1-3 of the same signal, level 3 from an
  // odd length (25).
  std::vector<double> x(100);
  for (std::size_t n = 0; n < x.size(); ++n) {
    const double t = static_cast<double>(n);
    x[n] = std::sin(0.3 * t) + 0.5 * std::cos(1.7 * t + 0.2) + 0.01 * t - 0.2 * (n % 7 == 3 ? 1.0 : 0.0);
  }
  std::ifstream in(RAISC_SOURCE_DIR "/tests/data/wavelet_packet_db4.csv");
  REQUIRE(in.good());
  std::map<std::string, std::vector<double>> ref;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("path,", 0) == 0) continue;
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
    ref[line.substr(0, c1)].push_back(std::stod(line.substr(c2 + 1)));
  }
  REQUIRE(ref.size() == 2 + 4 + 8);
  const Wavelet w = make_wavelet("db4");
  std::size_t compared = 0;
  for (int level = 1; level <= 3; ++level)
    for (const auto& node : wavelet_packet_level(x, w, level)) {
      const auto& r = ref.at(node.path);
      REQUIRE(node.coeffs.size() == r.size());
      for (std::size_t i = 0; i < r.size(); ++i, ++compared) {
        INFO(node.path << "[" << i << "]: raisc " << node.coeffs[i] << ", pywt " << r[i]);
        CHECK(std::abs(node.coeffs[i] - r[i]) < 1e-10);
      }
    }
  CHECK(compared == 304);
}

TEST_CASE("a pure sine lands in the node whose band contains it", "[wpt]") {
  const double fs = 200.0;
  const Wavelet w = make_wavelet("db4");
  for (int k : {2, 3, 5, 9, 14, 17}) {
    const double f = (k + 0.5) * fs / 2 / 64;  // centre of level-6 band k
    std::vector<double> x(512);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * M_PI * f * i / fs);
    const auto leaves = wavelet_packet_level(x, w, 6);
    std::string best;
    double be = -1;
    for (const auto& n : leaves) {
      double e = 0;
      for (double c : n.coeffs) e += c * c;
      if (e > be) {
        be = e;
        best = n.path;
      }
    }
    INFO("f = " << f << " Hz, band " << k);
    CHECK(best == packet_path_for_frequency_index(k, 6));
  }
}

TEST_CASE("Butterworth anti-alias filter: -3 dB at the cut-off", "[wpt][filter]") {
  const double fs = 10000.0;
  for (double f : {10.0, 50.0, 200.0}) {
    ButterworthLowpass lp(4, 50.0, fs);
    double xi = 0, yo = 0;
    for (int i = 0; i < 40000; ++i) {
      const double x = std::sin(2 * M_PI * f * i / fs);
      const double y = lp.step(x);
      if (i > 20000) {
        xi += x * x;
        yo += y * y;
      }
    }
    const double g = std::sqrt(yo / xi), expected = 1.0 / std::sqrt(1.0 + std::pow(f / 50.0, 8));
    INFO("f = " << f);
    CHECK(g == Approx(expected).epsilon(0.01));
  }
  CHECK_THROWS(ButterworthLowpass(4, 120.0, 200.0));
}
