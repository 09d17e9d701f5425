#pragma once
// The look-ahead road sensor (YAML section `preview:`, docs/preview.md): a
// windscreen stereo camera or a lidar that measures the road's height ahead
// of the wheel, for a design that feeds the road ahead forward.
//
// The design holds the previewed heights on its own sample grid: point i
// (i = 0..n, n = round(horizon / control period)) is where the wheel will
// be i control periods from now. At every controller sample the wheel moves
// one point on; the point that enters at the far end (i = n) is measured
// then, once, and carried down the buffer:
//
//   h_n(t) = profile(tau) + bias_m + d(t)            [m]
//
//  - profile: the sensor's own samples of the road, one every spacing_m
//    along the track, each with its own noise e ~ N(0, noise_m^2) (a sample
//    that drops out, probability `dropout`, holds the last height
//    measured), averaged over smoothing_m (the centred mean of the samples
//    within smoothing_m / 2 either side: the processing's low-pass, below
//    the tyre's own wavelengths) and linear in between (detail shorter than
//    the spacing is lost);
//  - d: a slow drift, first-order Gauss-Markov of standard deviation
//    drift_m and correlation time drift_time_s (a camera's pitch
//    calibration wandering);
//  - tau, the true road time of the point: the scan that gives it was taken
//    latency_s ago at the distance v_est (horizon + latency_s), with the
//    speed estimate v_est = v (1 + speed_error); so
//    tau = t - latency + (1 + speed_error)(horizon + latency), and point i
//    of the buffer is truly at t + i dt + speed_error (horizon + latency).
//    With an exact speed the latency only asks for range (the road is
//    still); with a speed error it misplaces the preview in time.
// A constant bias cancels in a law that weighs the heights' differences
// (the preview LQ's feedforward acts on the road's slope, preview_lqr.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/random/rng.hpp"
#include "core/road/road_signal.hpp"

namespace raisc {

struct PreviewParams {
  double horizon_s = 0.0;    ///< look-ahead [s] at the run's speed; 0 (with horizon_m 0): no preview
  double horizon_m = 0.0;    ///< or the look-ahead as a distance [m]
  double range_m = 15.0;     ///< the farthest the sensor measures [m] (docs/preview.md: a production stereo camera)
  double spacing_m = 0.05;   ///< the sensor's samples along the track [m]
  double smoothing_m = 0.3;  ///< length of the centred mean over the samples [m] (0: none)
  double noise_m = 0.003;    ///< std of each sample's height [m] (docs/preview.md)
  double bias_m = 0.0;       ///< constant height offset [m]
  double drift_m = 0.0;      ///< std of the slow drift [m]
  double drift_time_s = 10.0;  ///< its correlation time [s]
  double dropout = 0.0;      ///< probability that a sample is lost [-]
  double latency_s = 0.0;    ///< age of the scan a point comes from [s]
  double speed_error = 0.0;  ///< relative error of the speed estimate [-]
  double rate_hz = 1000.0;   ///< how often the design gets the preview [Hz] (at most the controller's rate)
  /// How far ahead of the wheel the design acts on the road [s]: it makes up
  /// for the force loop's and the valve's lag and spends that much of the
  /// horizon (docs/preview.md: the measured best for the default force loop).
  double lead_s = 0.005;

  void describe(FieldRegistry& r);
  /// The rules of each key alone; the horizon against the range and the
  /// controller period is checked with the run (check_preview).
  std::string validate() const;
  /// The look-ahead [s] at speed v [m/s].
  double horizon(double speed) const;
  /// The key the horizon is given by (preview.horizon_m when it is set,
  /// else preview.horizon_s), and it with its value for messages
  /// ("preview.horizon_s = 0.2").
  const char* horizon_key() const;
  std::string horizon_given() const;
  bool on() const { return horizon_s > 0.0 || horizon_m > 0.0; }
  /// The buffer's points n + 1 (0 when off) with controller period dt [s].
  int points(double speed, double dt) const;
  /// Of those, the first ones a design skips for its lead (lead_s / dt).
  int lead_points(double dt) const;
  /// The controller samples between preview updates at controller period dt.
  long update_every(double dt) const;
  /// The points the sensor keeps: points() plus (update_every - 1) / 2, so
  /// that a design held between updates reads the road of its hold's middle.
  int sensor_points(double speed, double dt) const;
  /// How far past a run's end the road must go [s] for this sensor.
  double reach(double speed) const;
};

/// "" or the rule a preview section breaks with a run at speed v [m/s] and
/// controller period dt [s]: a horizon below one period or beyond the range,
/// or too many points.
std::string check_preview(const PreviewParams& p, double speed, double dt);

/// One run's look-ahead sensor over its road (called in order: fill once,
/// then next at every sample).
class PreviewSensor {
 public:
  /// road: the track under the wheel (road time 0 is the wheel at t = 0),
  /// speed v [m/s], controller period dt [s], the sensor's own seed; it
  /// keeps p.sensor_points(v, dt) points.
  PreviewSensor(const PreviewParams& p, const RoadSignal& road, double speed, double dt, std::uint64_t seed);
  int points() const { return n_ + 1; }
  /// The buffer at t = 0: point i at believed road time i dt, i = 0..n.
  void fill(double* out);
  /// The point entering the far end at controller sample k >= 1 (t = k dt).
  double next(long k);

 private:
  double profile(double tau);
  double drift();

  /// Sample j of the profile: the centred mean of the raw samples.
  double smoothed(long j);

  const RoadSignal& road_;
  PreviewParams p_;
  long half_ = 0;                ///< samples either side in the mean
  std::vector<double> raw_;      ///< the newest 2 half_ + 2 raw samples, a ring by index
  long made_ = -1;               ///< index of the newest raw sample
  double last_ = 0.0;            ///< the last raw height measured (a dropout holds it)
  double dt_, speed_, offset_;  ///< offset_: true minus believed time of the entering point [s]
  int n_;
  Rng noise_, drop_, drift_rng_;
  long grid_ = -2;            ///< j of the profile samples g0_, g1_ (j, j + 1) [m]; none yet
  double g0_ = 0.0, g1_ = 0.0;
  double d_ = 0.0, a_ = 0.0, b_ = 0.0;  ///< drift state and its step coefficients
};

}  // namespace raisc
