#pragma once
// Wavelet packet transform (six levels for the classifier, Fig 3b) with an
// orthogonal wavelet and periodic extension ("periodization": each level
// halves the length; an odd length is first extended by repeating its last
// sample, as PyWavelets does). One analysis step, filter h of length L:
//   a[k] = sum_i h[i] x[(2k + i - (L/2 - 1)) mod N],  d[k] likewise with g,
// which is PyWavelets' WaveletPacket(mode='periodization') to rounding (the
// known-answer test tests/data/wavelet_packet_db4.csv, made by
// scripts/reference/make_wavelet_reference.py).
//
// Nodes are named the PyWavelets way: the path of 'a' (low-pass,
// approximation) and 'd' (high-pass, detail) from the root, e.g. "aad".
// In natural order the nodes of a level are sorted by path ('a' < 'd'); in
// frequency order by the band they cover. Because the high-pass branch
// mirrors the spectrum, the two orders differ: the node of frequency index k
// at level L is the Gray code of k read as a/d. The band of frequency index
// k is [k, k+1] * (fs / 2) / 2^L.
#include <string>
#include <vector>

namespace raisc {

struct Wavelet {
  std::string name;
  std::vector<double> lo;  ///< decomposition low-pass h
  std::vector<double> hi;  ///< decomposition high-pass g[n] = (-1)^n h[N-1-n]
};

/// "haar", "db2", "db4", "db6", "sym4". Throws ConfigError otherwise.
Wavelet make_wavelet(const std::string& name);
const std::vector<std::string>& wavelet_names();

struct PacketNode {
  std::string path;          ///< "" is the root, then 'a'/'d' per level
  std::vector<double> coeffs;
};

/// The nodes of the deepest level only, in natural order.
std::vector<PacketNode> wavelet_packet_level(const std::vector<double>& x, const Wavelet& w, int level);

/// Inverse of the periodized two-channel step: reconstructs the signal (of
/// even length 2 n) from approximation and detail of length n.
std::vector<double> wavelet_synthesis_step(const std::vector<double>& a, const std::vector<double>& d, const Wavelet& w);

/// Path of the node with frequency index k at level L (Gray code).
std::string packet_path_for_frequency_index(int k, int level);
/// Frequency index of a path.
int frequency_index_of_path(const std::string& path);
/// [lo, hi] band in Hz of a node at sample rate fs.
std::pair<double, double> packet_band(const std::string& path, double fs);

}  // namespace raisc
