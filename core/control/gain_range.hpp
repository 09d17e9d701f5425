#pragma once
// A tuned gain: its config key (relative to `controller.`), the range the
// tuner searches and validate() enforces, and its meaning.
#include <string>
#include <vector>

namespace raisc {

struct GainRange {
  std::string key;  ///< e.g. "kappa1" (dotted path controller.kappa1)
  double lo = 0.0;
  double hi = 0.0;
  std::string doc;
};

/// "" when every gain lies in its range, else
/// "controller.<key> = v: must be in [lo, hi] (<doc>)".
std::string check_gain_ranges(const std::vector<GainRange>& ranges, const std::vector<double>& values);

}  // namespace raisc
