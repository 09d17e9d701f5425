#pragma once
// What road a run drives on, as the YAML section `road:` describes it.
//
//   type: iso       one ISO 8608 class (road.class), eqs 3-5
//   type: sequence  a list of (class, duration) segments, e.g. the paper's
//                   A-B-C validation run (Table 3); each segment is its own
//                   realisation and consecutive segments are joined by a
//                   power-preserving cross-fade of road.blend_time seconds
//   type: profile   a measured profile from CSV (distance m, elevation m),
//                   read at the vehicle speed
//   type: flat      x_f = 0 (regulation tests, initial-condition responses)
#include <cstdint>
#include <string>
#include <vector>

#include "core/road/harmonic_road.hpp"
#include "core/road/road_signal.hpp"

namespace raisc {

struct RoadSegment {
  std::string road_class = "A";  ///< 'A'..'H'
  double duration = 10.0;        ///< [s]
};

struct RoadConfig {
  std::string type = "iso";     ///< iso | sequence | profile | flat
  std::string road_class = "B"; ///< ISO 8608 class for type iso
  double speed_kmh = 40.0;      ///< vehicle speed [km/h]
  double waviness = 2.0;        ///< W of eq (3) [-]
  double f_min = 0.33;          ///< lower band edge f1 [Hz] (eq 5)
  double f_max = 28.3;          ///< upper band edge f2 [Hz] (eq 5)
  int harmonics = 200;          ///< M of eq (5) [-]
  double sample_rate = 2000.0;  ///< rate of the road table [Hz]
  std::vector<RoadSegment> sequence;  ///< for type sequence
  double blend_time = 0.2;      ///< cross-fade between segments [s]
  std::string profile;          ///< CSV file for type profile
  /// The full car's left and right tracks: identical (one road under both),
  /// independent (the right track another realisation, seed derived "right track").
  std::string track_coherence = "identical";

  double speed() const { return speed_kmh / 3.6; }  ///< [m/s]
  /// Total length of a sequence [s] (0 for other types).
  double sequence_duration() const;
  /// Empty when valid; otherwise "road.<field> ...: <rule>".
  std::string validate() const;
};

/// The eq (5) parameters of an ISO road of class `cls` under this config.
HarmonicRoadSpec harmonic_spec(const RoadConfig& cfg, char cls);

/// Builds the road signal for t in [0, duration] [s]. The phases of
/// realisation are drawn from `seed` (segment k of a sequence uses
/// derive_seed(seed, "segment", k)). Throws ConfigError on bad input (a
/// profile file that cannot be read or is too short for the run).
/// `track` 1 is a full car's independent right track: an ISO road's or a
/// sequence's second realisation (its seed derive_seed(seed, "right track")),
/// a profile's right column (ConfigError for a one-track profile).
RoadSignal make_road(const RoadConfig& cfg, double duration, std::uint64_t seed, int track = 0);

/// A measured profile: rows "distance,elevation" [m], or "distance,left,right"
/// for two tracks (a full car's), strictly increasing distance, an optional
/// header line. Errors name the file and line.
struct RoadProfile {
  std::vector<double> distance;
  std::vector<double> elevation;  ///< the (left) track
  std::vector<double> right;      ///< a two-track profile's right track, else empty
};
RoadProfile read_road_profile_csv(const std::string& path);

}  // namespace raisc
