#include "core/control/gain_range.hpp"

#include <cmath>

#include "core/config/value_rules.hpp"

namespace raisc {

std::string check_gain_ranges(const std::vector<GainRange>& ranges, const std::vector<double>& values) {
  for (std::size_t i = 0; i < ranges.size() && i < values.size(); ++i) {
    const auto& r = ranges[i];
    const double v = values[i];
    if (!(std::isfinite(v) && v >= r.lo && v <= r.hi))
      return "controller." + r.key + " = " + rules::fmt(v) + ": must be in [" + rules::fmt(r.lo) + ", " +
             rules::fmt(r.hi) + "] (" + r.doc + ")";
  }
  return {};
}

}  // namespace raisc
