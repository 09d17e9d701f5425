#pragma once
// Statistical features of a frame (paper Table 1): VAR (variance), SRA
// (square root of amplitude, (mean sqrt|x|)^2) and RMS, in the time domain
// and on the coefficients of chosen wavelet packet nodes.
#include <string>
#include <vector>

#include "core/signal/wavelet_packet.hpp"

namespace raisc {

struct BasicStats {
  double var = 0, sra = 0, rms = 0;
};
BasicStats basic_stats(const std::vector<double>& x);

/// Feature names for the time domain and the given node paths, in the
/// order feature_vector() returns them: VAR(time), SRA(time), RMS(time),
/// then VAR, SRA, RMS of each node.
std::vector<std::string> feature_names(const std::vector<std::string>& nodes);

/// Features of one frame: the 3 time-domain ones, then 3 per node (the
/// frame's wavelet packet at the nodes' level).
std::vector<double> frame_features(const std::vector<double>& frame, const Wavelet& w, int levels,
                                   const std::vector<std::string>& nodes);

}  // namespace raisc
