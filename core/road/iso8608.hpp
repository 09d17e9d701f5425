#pragma once
// ISO 8608 road roughness (paper eq 3; docs/derivations.md "Road").
//
//   G_q(n) = G_q(n0) (n / n0)^-W,  n0 = 0.1 cycles/m
//
// with the class geometric means G_q(n0) [m^3]: A 16e-6, B 64e-6, C 256e-6,
// D 1024e-6, E 4096e-6, F 16384e-6, G 65536e-6, H 262144e-6. At speed v
// [m/s] the temporal one-sided PSD is G(f) = G_q(f / v) / v [m^2/Hz], which
// for W = 2 is G_q(n0) n0^2 v / f^2.
#include <optional>
#include <string>
#include <vector>

namespace raisc {

inline constexpr double kIsoReferenceSpatialFrequency = 0.1;  ///< n0 [cycles/m]

/// An ISO 8608 road class, A (smoothest) .. H: the one type for a class
/// wherever it appears (road.class, class labels of the classifier and its
/// traces, gain-set names of a controller database, tune roads). Written
/// and read as its letter.
class RoadClass {
 public:
  /// "A".."H"; nullopt for anything else.
  static std::optional<RoadClass> parse(const std::string& s);
  /// parse(s), or ConfigError naming s.
  static RoadClass of(const std::string& s);
  /// Index 0..7 (A = 0); throws ConfigError outside.
  static RoadClass from_index(int i);
  /// "A", "B", ..., "H".
  static const std::vector<std::string>& names();
  /// The one message for a value that is not a class: "<what>: must be one
  /// of A, B, C, D, E, F, G, H (ISO 8608)", what naming the key and value.
  static std::string rule(const std::string& what);

  char letter() const { return letter_; }
  int index() const { return letter_ - 'A'; }
  std::string name() const { return std::string(1, letter_); }
  /// G_q(n0) [m^3] = 16e-6 * 4^index (eq 3).
  double gq0() const;
  bool operator==(const RoadClass& o) const { return letter_ == o.letter_; }

 private:
  explicit RoadClass(char c) : letter_(c) {}
  char letter_;
};

/// Road class letter 'A'..'H' to G_q(n0) [m^3]; throws ConfigError otherwise.
double iso8608_gq0(char road_class);

/// True for "A".."H" (RoadClass::parse succeeds).
bool is_iso8608_class(const std::string& s);

/// The rule a list of road classes breaks ("" if none): RoadClass::rule of
/// the first that is not one.
std::string iso8608_classes_rule(const std::vector<std::string>& classes);

/// "A".."H" (RoadClass::names()).
const std::vector<std::string>& iso8608_classes();

/// Spatial PSD G_q(n) [m^3] (n in cycles/m).
double iso8608_spatial_psd(double gq0, double n, double waviness);

/// Temporal one-sided PSD G(f) [m^2/Hz] at speed v [m/s].
double iso8608_temporal_psd(double gq0, double f, double speed, double waviness);

/// Two-sided intensity Phi [m^2/s] of the road velocity xf' at speed v
/// [m/s] for waviness W = 2, where xf' is white: its one-sided PSD is
/// (2 pi f)^2 G(f) = 4 pi^2 G_q(n0) n0^2 v, so Phi = 2 pi^2 G_q(n0) n0^2 v
/// (E[xf'(t) xf'(s)] = Phi delta(t - s)).
double iso8608_velocity_intensity(double gq0, double speed);

}  // namespace raisc
