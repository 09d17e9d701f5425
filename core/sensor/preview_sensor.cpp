#include "core/sensor/preview_sensor.hpp"

#include <algorithm>
#include <cmath>

#include "core/config/value_rules.hpp"
#include "core/config/work_limits.hpp"

namespace raisc {

using rules::fmt;

void PreviewParams::describe(FieldRegistry& r) {
  register_numbers(
      r, *this,
      {{"preview.horizon_s", &PreviewParams::horizon_s, "s", "look-ahead of the road sensor at the run's speed (0: no preview)"},
       {"preview.horizon_m", &PreviewParams::horizon_m, "m", "or the look-ahead as a distance (0: use horizon_s)"},
       {"preview.range_m", &PreviewParams::range_m, "m", "the farthest the sensor measures: horizon and latency must fit in it"},
       {"preview.spacing_m", &PreviewParams::spacing_m, "m", "the sensor's samples along the track (linear in between)"},
       {"preview.smoothing_m", &PreviewParams::smoothing_m, "m",
        "length of the centred mean over the sensor's samples (the processing's low-pass; 0: none)"},
       {"preview.noise_m", &PreviewParams::noise_m, "m", "std of each sample's height (a stereo camera's, docs/preview.md)"},
       {"preview.bias_m", &PreviewParams::bias_m, "m", "constant offset of the measured heights"},
       {"preview.drift_m", &PreviewParams::drift_m, "m", "std of the slow drift of the measured heights (Gauss-Markov)"},
       {"preview.drift_time_s", &PreviewParams::drift_time_s, "s", "correlation time of the drift"},
       {"preview.dropout", &PreviewParams::dropout, "-", "probability that a sample is lost (the last height is held)"},
       {"preview.latency_s", &PreviewParams::latency_s, "s", "age of the scan a previewed point comes from"},
       {"preview.speed_error", &PreviewParams::speed_error, "-",
        "relative error of the speed estimate that places the preview in time"},
       {"preview.rate_hz", &PreviewParams::rate_hz, "Hz",
        "how often the design takes the preview (held between; at most the controller's rate)"},
       {"preview.lead_s", &PreviewParams::lead_s, "s",
        "how far ahead of the wheel the design acts on the road (its force loop's lag; spent from the horizon)"}});
}

std::string PreviewParams::validate() const {
  auto within = [](const char* path, double v, double lo, double hi, const char* unit) -> std::string {
    if (std::isfinite(v) && v >= lo && v <= hi) return {};
    return std::string(path) + " = " + fmt(v) + ": must lie in [" + fmt(lo) + ", " + fmt(hi) + "] " + unit;
  };
  for (auto e : {within("preview.horizon_s", horizon_s, 0.0, 5.0, "s"), within("preview.horizon_m", horizon_m, 0.0, 200.0, "m"),
                 within("preview.range_m", range_m, 0.1, 1000.0, "m"), within("preview.spacing_m", spacing_m, 1e-3, 10.0, "m"),
                 within("preview.smoothing_m", smoothing_m, 0.0, 5.0, "m"),
                 within("preview.noise_m", noise_m, 0.0, 1.0, "m"), within("preview.bias_m", bias_m, -1.0, 1.0, "m"),
                 within("preview.drift_m", drift_m, 0.0, 1.0, "m"), within("preview.drift_time_s", drift_time_s, 1e-3, 1e6, "s"),
                 within("preview.latency_s", latency_s, 0.0, 1.0, "s"),
                 within("preview.speed_error", speed_error, -0.5, 0.5, "(a fraction of the speed)"),
                 within("preview.rate_hz", rate_hz, 1.0, 1e6, "Hz"), within("preview.lead_s", lead_s, 0.0, 1.0, "s")})
    if (!e.empty()) return e;
  if (!(std::isfinite(dropout) && dropout >= 0.0 && dropout < 1.0))
    return "preview.dropout = " + fmt(dropout) + ": must lie in [0, 1) (a probability; 1 would measure nothing)";
  if (smoothing_m / spacing_m > 2000.0)
    return "preview.smoothing_m = " + fmt(smoothing_m) + ": must span at most 2000 samples of preview.spacing_m = " +
           fmt(spacing_m) + " m";
  if (horizon_s > 0.0 && horizon_m > 0.0)
    return "preview.horizon_m = " + fmt(horizon_m) + ": give the horizon as horizon_s or as horizon_m, not both (horizon_s = " +
           fmt(horizon_s) + ")";
  return {};
}

double PreviewParams::horizon(double speed) const { return horizon_m > 0.0 ? horizon_m / speed : horizon_s; }

const char* PreviewParams::horizon_key() const { return horizon_m > 0.0 ? "preview.horizon_m" : "preview.horizon_s"; }

std::string PreviewParams::horizon_given() const {
  return std::string(horizon_key()) + " = " + fmt(horizon_m > 0.0 ? horizon_m : horizon_s);
}

int PreviewParams::points(double speed, double dt) const {
  if (!on()) return 0;
  return static_cast<int>(std::lround(horizon(speed) / dt)) + 1;
}

int PreviewParams::lead_points(double dt) const { return on() ? static_cast<int>(std::lround(lead_s / dt)) : 0; }

long PreviewParams::update_every(double dt) const { return std::max(1L, std::lround(1.0 / (rate_hz * dt))); }

int PreviewParams::sensor_points(double speed, double dt) const {
  if (!on()) return 0;
  return points(speed, dt) + static_cast<int>((update_every(dt) - 1) / 2);
}

double PreviewParams::reach(double speed) const {
  if (!on()) return 0.0;
  // The entering point's true time ahead, with the speed error's largest
  // misplacement and one sensor sample beyond it.
  return (1.0 + std::abs(speed_error)) * (horizon(speed) + latency_s + 1.0 / rate_hz) + (spacing_m + smoothing_m) / speed;
}

std::string check_preview(const PreviewParams& p, double speed, double dt) {
  if (!p.on()) return {};
  const std::string given = p.horizon_given();
  if (!(speed > 0.0)) return given + ": road preview needs a moving car (road.speed_kmh > 0)";
  const double h = p.horizon(speed);
  if (h < 0.5 * dt)
    return given + ": the horizon (" + fmt(h) +
           " s) must be 0 or at least half a controller period (simulation.control_period = " + fmt(dt) + " s)";
  if (p.points(speed, dt) - p.lead_points(dt) < 2)
    return "preview.lead_s = " + fmt(p.lead_s) + ": must be at least a controller period less than the horizon (" +
           fmt(h) + " s at " + fmt(speed * 3.6) + " km/h): the design previews the road from its lead on";
  if (p.rate_hz * dt > 1.0 + 1e-9)
    return "preview.rate_hz = " + fmt(p.rate_hz) + ": must be at most the controller's rate (1 / simulation.control_period = " +
           fmt(1.0 / dt) + " Hz)";
  const double far = speed * (1.0 + std::abs(p.speed_error)) * (h + p.latency_s);
  if (far > p.range_m)
    return given + ": the farthest previewed point lies " + fmt(far) +
           " m ahead (horizon and latency at " + fmt(speed * 3.6) + " km/h), beyond the sensor's range (preview.range_m = " +
           fmt(p.range_m) + " m)";
  return work_limit_message(std::string(p.horizon_key()) + " / simulation.control_period (preview points)", h / dt + 1.0,
                            kMaxPreviewPoints, 16.0);
}

PreviewSensor::PreviewSensor(const PreviewParams& p, const RoadSignal& road, double speed, double dt, std::uint64_t seed)
    : road_(road), p_(p), dt_(dt), speed_(speed), n_(p.sensor_points(speed, dt) - 1), noise_(derive_seed(seed, "noise")),
      drop_(derive_seed(seed, "dropout")), drift_rng_(derive_seed(seed, "drift")) {
  half_ = std::lround(0.5 * p_.smoothing_m / p_.spacing_m);
  raw_.assign(static_cast<std::size_t>(2 * half_ + 2), 0.0);
  const double ahead = n_ * dt_;
  offset_ = p_.speed_error * (ahead + p_.latency_s);
  if (p_.drift_m > 0.0) {
    a_ = std::exp(-dt_ / p_.drift_time_s);
    b_ = p_.drift_m * std::sqrt(1.0 - a_ * a_);
    d_ = p_.drift_m * drift_rng_.normal();  // stationary from the start
  }
}

double PreviewSensor::smoothed(long j) {
  while (made_ < j + half_) {
    ++made_;
    const double truth = road_.at(static_cast<double>(made_) * p_.spacing_m / speed_);
    const double e = p_.noise_m > 0.0 ? p_.noise_m * noise_.normal() : 0.0;
    const bool lost = p_.dropout > 0.0 && made_ > 0 && drop_.uniform() < p_.dropout;
    if (!lost) last_ = truth + e;
    raw_[static_cast<std::size_t>(made_ % static_cast<long>(raw_.size()))] = last_;
  }
  double sum = 0.0;
  const long from = std::max(0L, j - half_);
  for (long r = from; r <= j + half_; ++r) sum += raw_[static_cast<std::size_t>(r % static_cast<long>(raw_.size()))];
  return sum / static_cast<double>(j + half_ - from + 1);
}

double PreviewSensor::profile(double tau) {
  // Profile sample j lies j spacing_m along the track, at road time j spacing / v.
  const double u = std::max(0.0, tau * speed_ / p_.spacing_m);
  const long j = static_cast<long>(u);
  if (j != grid_) {
    g0_ = j == grid_ + 1 ? g1_ : smoothed(j);
    g1_ = smoothed(j + 1);
    grid_ = j;
  }
  const double s = u - static_cast<double>(j);
  return g0_ + s * (g1_ - g0_);
}

double PreviewSensor::drift() {
  if (p_.drift_m > 0.0) d_ = a_ * d_ + b_ * drift_rng_.normal();
  return d_;
}

void PreviewSensor::fill(double* out) {
  for (int i = 0; i <= n_; ++i) out[i] = profile(i * dt_ + offset_) + p_.bias_m + d_;
}

double PreviewSensor::next(long k) {
  const double t = static_cast<double>(k) * dt_;
  const double d = drift();
  return profile(t + n_ * dt_ + offset_) + p_.bias_m + d;
}

}  // namespace raisc
