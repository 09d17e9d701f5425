#include "core/road/road_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/io/csv_reader.hpp"
#include "core/road/harmonic_road.hpp"
#include "core/road/iso8608.hpp"

#include "core/config/value_rules.hpp"

namespace raisc {

using rules::fmt;
HarmonicRoadSpec harmonic_spec(const RoadConfig& c, char cls) {
  HarmonicRoadSpec s;
  s.gq0 = iso8608_gq0(cls);
  s.speed = c.speed();
  s.waviness = c.waviness;
  s.f_min = c.f_min;
  s.f_max = c.f_max;
  s.harmonics = c.harmonics;
  return s;
}

namespace {

std::vector<double> iso_samples(const RoadConfig& c, const std::string& cls, double dt,
                                std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  return synthesize_harmonics(iso8608_harmonics(harmonic_spec(c, cls[0]), rng), dt, n);
}

}  // namespace

double RoadConfig::sequence_duration() const {
  double t = 0.0;
  for (const auto& s : sequence) t += s.duration;
  return t;
}

std::string RoadConfig::validate() const {
  if (type != "iso" && type != "sequence" && type != "profile" && type != "flat")
    return "road.type = " + type + ": must be one of iso, sequence, profile, flat";
  if (type == "iso" && !is_iso8608_class(road_class))
    return RoadClass::rule("road.class = " + road_class);
  if (!(std::isfinite(speed_kmh) && speed_kmh > 0.0))
    return "road.speed_kmh = " + fmt(speed_kmh) + ": must be a finite number > 0";
  if (!(std::isfinite(waviness) && waviness > 0.0))
    return "road.waviness = " + fmt(waviness) + ": must be a finite number > 0";
  if (!(std::isfinite(f_min) && f_min > 0.0))
    return "road.f_min = " + fmt(f_min) + ": must be a finite number > 0 Hz";
  if (!(std::isfinite(f_max) && f_max > f_min))
    return "road.f_max = " + fmt(f_max) + ": must be > road.f_min = " + fmt(f_min) + " Hz";
  if (harmonics < 1 || harmonics > 100000)
    return "road.harmonics = " + std::to_string(harmonics) + ": must be in [1, 100000]";
  if (!(std::isfinite(sample_rate) && sample_rate >= 10.0 * f_max))
    return "road.sample_rate = " + fmt(sample_rate) +
           ": must be >= 10 * road.f_max (the table is interpolated between samples)";
  if (!(std::isfinite(blend_time) && blend_time >= 0.0))
    return "road.blend_time = " + fmt(blend_time) + ": must be a finite number >= 0 s";
  if (type == "sequence") {
    if (sequence.empty()) return "road.sequence: must list at least one {class, duration} segment";
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      const auto& s = sequence[i];
      const std::string p = "road.sequence[" + std::to_string(i) + "]";
      if (!is_iso8608_class(s.road_class))
        return RoadClass::rule(p + ".class = " + s.road_class);
      if (!(std::isfinite(s.duration) && s.duration > 0.0))
        return p + ".duration = " + fmt(s.duration) + ": must be a finite number > 0 s";
    }
  }
  if (type == "profile" && profile.empty())
    return "road.profile: must name a CSV file (distance m, elevation m) for road.type profile";
  return {};
}

RoadProfile read_road_profile_csv(const std::string& path) {
  NumericCsv csv = read_numeric_csv(path);
  if (csv.columns.size() != 2 && csv.columns.size() != 3)
    throw ConfigError(path + ": " + std::to_string(csv.columns.size()) +
                      " columns, expected 2 (distance in m, elevation in m) or 3 (distance, left, right in m)");
  if (csv.rows() < 2) throw ConfigError(path + ": needs at least 2 rows (distance, elevation)");
  RoadProfile p{csv.columns[0], csv.columns[1], csv.columns.size() == 3 ? csv.columns[2] : std::vector<double>{}};
  for (std::size_t i = 1; i < p.distance.size(); ++i)
    if (!(p.distance[i] > p.distance[i - 1]))
      throw ConfigError(path + ":" + std::to_string(csv.line_of_row[i]) + ": distance " +
                        fmt(p.distance[i]) + " m after " + fmt(p.distance[i - 1]) +
                        " m: distance must be strictly increasing");
  return p;
}

RoadSignal make_road(const RoadConfig& c, double duration, std::uint64_t seed_in, int track) {
  if (auto e = c.validate(); !e.empty()) throw ConfigError(e);
  const std::uint64_t seed = track == 0 ? seed_in : derive_seed(seed_in, "right track");
  RoadSignal r;
  r.dt = 1.0 / c.sample_rate;
  // Two samples beyond the end so interpolation at t = duration is interior.
  const std::size_t n = static_cast<std::size_t>(std::ceil(duration / r.dt)) + 3;
  if (c.type == "iso") {
    r.x = iso_samples(c, c.road_class, r.dt, n, seed);
    r.label.assign(n, RoadClass::of(c.road_class).letter());
  } else if (c.type == "flat") {
    r.x.assign(n, 0.0);
    r.label.assign(n, '?');
  } else if (c.type == "sequence") {
    r.x.assign(n, 0.0);
    r.label.assign(n, RoadClass::of(c.sequence.back().road_class).letter());
    double t0 = 0.0;
    std::vector<double> prev;  // previous segment's realisation
    for (std::size_t k = 0; k < c.sequence.size(); ++k) {
      const auto& seg = c.sequence[k];
      const bool last = k + 1 == c.sequence.size();
      auto cur = iso_samples(c, seg.road_class, r.dt, n, derive_seed(seed, "segment", k));
      const double t1 = last ? 1e300 : t0 + seg.duration;
      for (std::size_t i = 0; i < n; ++i) {
        const double t = r.dt * static_cast<double>(i);
        if (t < t0 || t >= t1) continue;
        r.label[i] = RoadClass::of(seg.road_class).letter();
        double v = cur[i];
        // Power-preserving cross-fade from the previous segment: the
        // weights cos and sin keep the variance of two independent
        // realisations constant through the join.
        if (!prev.empty() && c.blend_time > 0.0 && t < t0 + c.blend_time) {
          const double a = 0.5 * std::numbers::pi * (t - t0) / c.blend_time;
          v = std::cos(a) * prev[i] + std::sin(a) * cur[i];
        }
        r.x[i] = v;
      }
      prev = std::move(cur);
      t0 = t1;
    }
  } else {
    const RoadProfile p = read_road_profile_csv(c.profile);
    if (track != 0 && p.right.empty())
      throw ConfigError(c.profile + ": one track (distance, elevation): road.track_coherence = independent on a "
                        "profile needs a two-track profile (distance, left, right)");
    const std::vector<double>& z = track == 0 ? p.elevation : p.right;
    const double v = c.speed();
    const double need = p.distance.front() + v * (duration + 2.0 * r.dt);
    if (p.distance.back() < need - 1e-9)
      throw ConfigError(c.profile + ": profile covers " + fmt(p.distance.back() - p.distance.front()) +
                        " m but the run needs " + fmt(v * duration) + " m (" + fmt(duration) +
                        " s at " + fmt(c.speed_kmh) + " km/h)");
    r.x.resize(n);
    r.label.assign(n, '?');
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = p.distance.front() + v * r.dt * static_cast<double>(i);
      while (j + 2 < p.distance.size() && p.distance[j + 1] < d) ++j;
      const double w = std::clamp((d - p.distance[j]) / (p.distance[j + 1] - p.distance[j]), 0.0, 1.0);
      r.x[i] = z[j] + w * (z[j + 1] - z[j]);
    }
  }
  return r;
}

}  // namespace raisc
