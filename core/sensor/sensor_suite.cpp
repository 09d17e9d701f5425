#include "core/sensor/sensor_suite.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include <boost/random/normal_distribution.hpp>

#include "core/config/value_rules.hpp"
#include "core/sensor/sensor_law.hpp"

namespace raisc {
namespace {
using rules::fmt;
}  // namespace

SensorSuite::SensorSuite() {
  // Datasheet figures (docs/sensors.md): a MEMS +-16 g accelerometer with
  // 200 ug/sqrt(Hz) over a 1 kHz band, 16-bit; an LVDT of +-100 mm with a
  // 12-bit converter; a +-200 bar load-pressure transducer, 0.05 % FS noise,
  // 12-bit. All sampled at the controller rate with no transport delay
  // beyond the sampling itself (a datasheet gives none; docs/sensors.md
  // measures what a 0.2 ms delay does).
  body_acc = {true, 0.062, 0.05, 1000.0, 4.8e-3, 0.0, 0.0};
  wheel_acc = {true, 0.062, 0.05, 1000.0, 4.8e-3, 0.0, 0.0};
  stroke = {true, 5e-5, 1e-4, 500.0, 4.9e-5, 0.0, 0.0};
  load_pressure = {true, 1e4, 2e4, 1000.0, 1e4, 0.0, 0.0};
}

std::string SensorChannel::validate(const std::string& path, double T) const {
  const double nyquist = 0.5 / T;
  if (!(std::isfinite(noise) && noise >= 0)) return path + ".noise = " + fmt(noise) + ": must be a finite standard deviation >= 0";
  if (!std::isfinite(bias)) return path + ".bias = " + fmt(bias) + ": must be finite";
  if (!(std::isfinite(bandwidth_hz) && bandwidth_hz >= 0))
    return path + ".bandwidth_hz = " + fmt(bandwidth_hz) + ": must be >= 0 (0: no filter)";
  if (bandwidth_hz > nyquist)
    return path + ".bandwidth_hz = " + fmt(bandwidth_hz) + ": above the controller's Nyquist frequency " + fmt(nyquist) +
           " Hz (1 / (2 simulation.control_period))";
  if (!(std::isfinite(quantisation) && quantisation >= 0))
    return path + ".quantisation = " + fmt(quantisation) + ": must be >= 0 (0: none)";
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz >= 0))
    return path + ".sample_rate_hz = " + fmt(sample_rate_hz) + ": must be >= 0 (0: the controller rate)";
  if (sample_rate_hz > 0 && sample_rate_hz > 1.0 / T * (1 + 1e-9))
    return path + ".sample_rate_hz = " + fmt(sample_rate_hz) + ": above the controller rate " + fmt(1.0 / T) + " Hz";
  if (sample_rate_hz > 0 && sample_rate_hz < 1.0)
    return path + ".sample_rate_hz = " + fmt(sample_rate_hz) + ": must be >= 1 Hz";
  if (!(std::isfinite(delay_s) && delay_s >= 0 && delay_s <= 0.1))
    return path + ".delay_s = " + fmt(delay_s) + ": must lie in [0, 0.1] s";
  return {};
}

std::string SensorSuite::validate(double T) const {
  if (suite != "ideal" && suite != "realistic") return "sensors.suite = " + suite + ": must be ideal or realistic";
  if (ideal()) return {};  // the channels are not used
  const auto ch = channels();
  for (std::size_t i = 0; i < ch.size(); ++i)
    if (auto e = ch[i]->validate(std::string("sensors.") + kChannelNames[i], T); !e.empty()) return e;
  if (!(std::isfinite(kalman.road_intensity_scale) && kalman.road_intensity_scale > 0))
    return "sensors.kalman.road_intensity_scale = " + fmt(kalman.road_intensity_scale) + ": must be > 0";
  if (!(std::isfinite(kalman.bias_intensity) && kalman.bias_intensity >= 0))
    return "sensors.kalman.bias_intensity = " + fmt(kalman.bias_intensity) + ": must be >= 0";
  if (!(std::isfinite(kalman.force_bias_intensity) && kalman.force_bias_intensity >= 0))
    return "sensors.kalman.force_bias_intensity = " + fmt(kalman.force_bias_intensity) + ": must be >= 0";
  if (!(std::isfinite(kalman.force_intensity) && kalman.force_intensity > 0))
    return "sensors.kalman.force_intensity = " + fmt(kalman.force_intensity) + ": must be > 0";
  if (estimator == "kalman") {
    // The filter's gain repeats with the fresh readings' pattern (kalman_estimator.hpp).
    long period = 1;
    for (std::size_t i = 0; i < ch.size(); ++i) {
      if (!ch[i]->fitted) continue;
      period = std::lcm(period, static_cast<long>(sensor_hold_samples(*ch[i], T)));
      if (period > kKalmanMaxPhases)
        return std::string("sensors.") + kChannelNames[i] + ".sample_rate_hz = " + fmt(ch[i]->sample_rate_hz) +
               ": with the other fitted sensors' rates the new readings repeat only every " + std::to_string(period) +
               " or more controller periods; the Kalman filter takes at most " + std::to_string(kKalmanMaxPhases) +
               " (choose rates whose periods share a smaller common multiple)";
    }
  }
  if (levant.order < 2 || levant.order > 5) return "sensors.levant.order = " + std::to_string(levant.order) + ": must lie in [2, 5]";
  if (!(std::isfinite(levant.lipschitz) && levant.lipschitz > 0))
    return "sensors.levant.lipschitz = " + fmt(levant.lipschitz) + ": must be > 0";
  return {};
}

int sensor_delay_samples(const SensorChannel& c, double T) { return static_cast<int>(std::lround(c.delay_s / T)); }

int sensor_hold_samples(const SensorChannel& c, double T) {
  return c.sample_rate_hz > 0 ? static_cast<int>(std::max(1L, std::lround(1.0 / (c.sample_rate_hz * T)))) : 1;
}

double sensor_lowpass_step(const SensorChannel& c, double T) {
  return c.bandwidth_hz > 0 ? 1.0 - std::exp(-2.0 * std::numbers::pi * c.bandwidth_hz * T) : 1.0;
}

SensorBank::SensorBank(const SensorSuite& s, double T, double piston_area, std::uint64_t seed)
    : area_(piston_area), normals_(seed) {
  const auto ch = s.channels();
  for (int i = 0; i < 4; ++i) {
    live_[i].c = ch[i];
    live_[i].track = SensorTrack<double>(*ch[i], T);
  }
}

void SensorBank::Normals::refill() {
  // Boost.Random's ziggurat: a few ns per draw against ~25-50 for
  // Box-Muller (Rng::normal), four channels every controller sample.
  for (double& x : block_) x = boost::random::normal_distribution<double>{}(rng_);
  i_ = 0;
  drawn_ = true;
}

Rng SensorBank::normal_stream() const {
  if (!normals_.untouched()) throw std::logic_error("SensorBank::normal_stream: the bank has drawn already");
  return normals_.rng();
}

SensorReadings SensorBank::sample(const Measurement& m) {
  SensorReadings r;
  r.t = m.t;
  const double truth[4] = {m.body_acc, m.wheel_acc, m.stroke, load_pressure_of_force(m.force, area_)};
  double out[4];
#pragma GCC unroll 4  // four independent chains the core can overlap
  for (int i = 0; i < 4; ++i)
    out[i] = live_[i].c->fitted ? live_[i].track.step(*live_[i].c, truth[i], [this] { return normals_.next(); }) : 0.0;
  r.body_acc = out[0];
  r.wheel_acc = out[1];
  r.stroke = out[2];
  r.force = force_of_load_pressure(out[3], area_);
  r.has_body_acc = live_[0].c->fitted;
  r.has_wheel_acc = live_[1].c->fitted;
  r.has_stroke = live_[2].c->fitted;
  r.has_force = live_[3].c->fitted;
  return r;
}

}  // namespace raisc
