#pragma once
// The estimator kinds of estimator_kinds() (estimator.hpp): direct, levant
// and kalman, their scalar update() here, their lanes in estimator_lanes.cpp
// (a lane-flag unit). Included by those two files only.
#include <cmath>
#include <memory>

#include "core/estimation/estimator.hpp"
#include "core/estimation/kalman_estimator.hpp"
#include "core/estimation/levant_differentiator.hpp"
#include "core/estimation/stroke_clock.hpp"
#include "core/model/quarter_car.hpp"
#include "core/road/iso8608.hpp"

/// In an Estimator kind: the three lanes() overrides (estimator_lanes.cpp).
#define RAISC_ESTIMATOR_LANES_OVERRIDES                                                                        \
  std::unique_ptr<::raisc::EstimatorLanes<::raisc::simd::Vec>> lanes(                                          \
      ::raisc::LaneEstimators e, ::raisc::Width<::raisc::simd::Vec>) const override;                           \
  std::unique_ptr<::raisc::EstimatorLanes<::raisc::simd::PairVec>> lanes(                                      \
      ::raisc::LaneEstimators e, ::raisc::Width<::raisc::simd::PairVec>) const override;                       \
  std::unique_ptr<::raisc::EstimatorLanes<::raisc::simd::TripleVec>> lanes(                                    \
      ::raisc::LaneEstimators e, ::raisc::Width<::raisc::simd::TripleVec>) const override

namespace raisc {


/// Measured channels copied as they are.
inline Measurement measured(const SensorReadings& y) {
  Measurement m;
  m.t = y.t;
  m.stroke = y.stroke;
  m.force = y.force;
  m.body_acc = y.body_acc;
  m.wheel_acc = y.wheel_acc;
  return m;
}

/// The stroke sensor's timing at controller period T (stroke_clock.hpp).
inline StrokeTiming stroke_timing(const SensorSuite& s, double T) {
  return {sensor_delay_samples(s.stroke, T), sensor_hold_samples(s.stroke, T)};
}

class DirectEstimator final : public Estimator {
 public:
  DirectEstimator(const SensorSuite& s, double T) : rate_(stroke_timing(s, T), T), period_(T) {}
  std::string name() const override { return "direct"; }
  Measurement update(const SensorReadings& y) override {
    Measurement m = measured(y);  // the readings as they are, and the stroke's difference
    m.stroke_rate = rate_.update(y.stroke);
    return m;
  }
  bool same_lanes(const Estimator& o) const override;
  RAISC_ESTIMATOR_LANES_OVERRIDES;
  const StrokeTiming& timing() const { return rate_.timing(); }
  double period() const { return period_; }  ///< the controller period T [s]

 private:
  StrokeDifference<double> rate_;
  double period_;
};

class LevantEstimator final : public Estimator {
 public:
  LevantEstimator(const SensorSuite& s, double T) : LevantEstimator(s, stroke_timing(s, T), T) {}
  std::string name() const override { return "levant"; }
  Measurement update(const SensorReadings& y) override {
    Measurement m = measured(y);  // the force and accelerations as read, delays and all
    d_.update(d_.coeffs().gain.data(), y.stroke, m.stroke, m.stroke_rate);
    return m;
  }
  bool same_lanes(const Estimator& o) const override;
  RAISC_ESTIMATOR_LANES_OVERRIDES;
  const StrokeTiming& timing() const { return d_.timing(); }
  const LevantCoeffs& coeffs() const { return d_.coeffs(); }
  double period() const { return period_; }  ///< the controller period T [s]

 private:
  // The differentiator runs at the stroke sensor's own period, hold T.
  LevantEstimator(const SensorSuite& s, const StrokeTiming& t, double T)
      : d_(t, LevantCoeffs(s.levant.order, s.levant.lipschitz, t.hold * T), T), period_(T) {}
  LevantStroke<double> d_;
  double period_;
};

class KalmanEstimator final : public Estimator {
 public:
  KalmanEstimator(const SensorSuite& s, const VehicleParams& v, const ActuatorParams& a, const RoadConfig& road,
                  double T)
      : kf_(v, T, road_intensity(s, road), channels(s, T, a.piston_area), &a), valve_(v, a), y_(kf_.readings()) {
    const auto c = s.channels();
    for (int i = 0; i < QuarterCarKalman::kChannels; ++i) fitted_[i] = c[i]->fitted;
    applied(0.0);
  }
  std::string name() const override { return "kalman"; }
  bool same_lanes(const Estimator& o) const override;
  /// A lane's filter may read its own bank's readings (the filter is told each sensor's timing).
  bool needs_sensor_lanes() const override { return false; }
  RAISC_ESTIMATOR_LANES_OVERRIDES;
  const QuarterCarKalman& filter() const { return kf_; }
  bool fitted(int channel) const { return fitted_[channel]; }
  /// The design model's car and valve (plant_lambda1 of q = lambda_1 U).
  const PlantCoeffs<double>& model() const { return valve_.coeffs(); }
  // The valve's term of eq (6) for the command held until the next sample,
  // at the force estimated now: formed here, as soon as the command is
  // known, rather than in update(), so it is ready when the readings come
  // (the same value: the state does not change in between).
  void applied(double u) override { q_ = valve_.lambda1(kf_.state(QuarterCarKalman::kF), u) * u; }
  Measurement update(const SensorReadings& r) override {
    const double reading[QuarterCarKalman::kChannels] = {r.body_acc, r.wheel_acc, r.stroke, r.force};
    for (int c = 0, i = 0; c < QuarterCarKalman::kChannels; ++c)
      if (fitted_[c]) y_(i++) = reading[c];
    kf_.update(y_, q_);
    Measurement m = measured(r);
    m.stroke = kf_.state(QuarterCarKalman::kD);
    m.body_vel = kf_.state(QuarterCarKalman::kVb);
    m.tire_deflection = kf_.state(QuarterCarKalman::kE);
    m.wheel_vel = kf_.state(QuarterCarKalman::kVw);
    m.stroke_rate = kf_.state(QuarterCarKalman::kVb) - kf_.state(QuarterCarKalman::kVw);
    m.force = kf_.state(QuarterCarKalman::kF);
    return m;
  }

  /// What the filter is told about each fitted sensor (kalman_estimator.hpp):
  /// R = noise^2 + q^2/12 per sample, the low-pass step, the transport
  /// delay and the own sample period of the sensor bank, an offset state
  /// for the accelerometers and the force (not the stroke).
  static QuarterCarKalman::Channels channels(const SensorSuite& s, double T, double piston_area) {
    QuarterCarKalman::Channels ch;
    ch.force_intensity = s.kalman.force_intensity;
    const auto c = s.channels();  // in QuarterCarKalman's Channel order
    const double bias_q[QuarterCarKalman::kChannels] = {s.kalman.bias_intensity, s.kalman.bias_intensity, 0.0,
                                                        s.kalman.force_bias_intensity};
    for (int i = 0; i < QuarterCarKalman::kChannels; ++i) {
      const double scale = i == QuarterCarKalman::force ? piston_area : 1.0;  // pressure [Pa] -> force [N]
      const double sd = c[i]->noise * scale, q = c[i]->quantisation * scale;
      auto& k = ch.sensor[i];
      k.fitted = c[i]->fitted;
      k.variance = std::max(sd * sd + q * q / 12.0, 1e-14);
      k.alpha = sensor_lowpass_step(*c[i], T);
      k.delay = sensor_delay_samples(*c[i], T);
      k.hold = sensor_hold_samples(*c[i], T);
      k.bias_intensity = bias_q[i];
    }
    return ch;
  }
  static double road_intensity(const SensorSuite& s, const RoadConfig& road) {
    std::string cls = s.kalman.road_class;
    if (cls.empty()) cls = road.type == "iso" ? road.road_class : "C";
    return iso8608_velocity_intensity(iso8608_gq0(cls.at(0)), road.speed()) * s.kalman.road_intensity_scale;
  }

 private:
  QuarterCarKalman kf_;
  QuarterCar valve_;  ///< the design model's valve law (lambda_1)
  QuarterCarKalman::YVec y_;
  double q_ = 0.0;  ///< lambda_1 U of eq (6) for the held command [N/s]
  bool fitted_[QuarterCarKalman::kChannels] = {};
};


}  // namespace raisc
