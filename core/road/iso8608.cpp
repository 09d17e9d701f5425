#include "core/road/iso8608.hpp"

#include <cmath>

#include "core/config/config_error.hpp"

namespace raisc {

double iso8608_gq0(char road_class) {
  if (road_class < 'A' || road_class > 'H')
    throw ConfigError(std::string("road class '") + road_class +
                      "': must be one of A, B, C, D, E, F, G, H (ISO 8608)");
  return 16e-6 * std::pow(4.0, road_class - 'A');
}

bool is_iso8608_class(const std::string& s) {
  return s.size() == 1 && s[0] >= 'A' && s[0] <= 'H';
}

double iso8608_spatial_psd(double gq0, double n, double waviness) {
  return gq0 * std::pow(n / kIsoReferenceSpatialFrequency, -waviness);
}

double iso8608_temporal_psd(double gq0, double f, double speed, double waviness) {
  return iso8608_spatial_psd(gq0, f / speed, waviness) / speed;
}

}  // namespace raisc
