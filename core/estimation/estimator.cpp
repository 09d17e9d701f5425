#include "core/estimation/estimator.hpp"

#include <cmath>
#include <numbers>

#include "core/config/config_error.hpp"
#include "core/estimation/kalman_estimator.hpp"
#include "core/estimation/levant_differentiator.hpp"
#include "core/road/iso8608.hpp"

namespace raisc {
namespace {

/// Measured channels copied as they are.
Measurement measured(const SensorReadings& y) {
  Measurement m;
  m.t = y.t;
  m.stroke = y.stroke;
  m.force = y.force;
  m.body_acc = y.body_acc;
  m.wheel_acc = y.wheel_acc;
  return m;
}

class DirectEstimator final : public Estimator {
 public:
  explicit DirectEstimator(double T) : T_(T) {}
  std::string name() const override { return "direct"; }
  Measurement update(const SensorReadings& y) override {
    Measurement m = measured(y);
    m.stroke_rate = started_ ? (y.stroke - last_) / T_ : 0.0;  // backward difference
    last_ = y.stroke;
    started_ = true;
    return m;
  }

 private:
  double T_, last_ = 0.0;
  bool started_ = false;
};

class LevantEstimator final : public Estimator {
 public:
  LevantEstimator(const LevantSettings& s, double T) : d_(s.order, s.lipschitz, T) {}
  std::string name() const override { return "levant"; }
  Measurement update(const SensorReadings& y) override {
    const auto& z = d_.update(y.stroke);
    Measurement m = measured(y);
    m.stroke = z[0];
    m.stroke_rate = z[1];
    return m;
  }

 private:
  LevantDifferentiator d_;
};

class KalmanEstimator final : public Estimator {
 public:
  KalmanEstimator(const SensorSuite& s, const VehicleParams& v, const RoadConfig& road, double T)
      : kf_(v, T, road_intensity(s, road), channels(s)), ch_(channels(s)), y_(kf_.C().rows()) {}
  std::string name() const override { return "kalman"; }
  Measurement update(const SensorReadings& r) override {
    int i = 0;
    if (ch_.body_acc) y_(i++) = r.body_acc;
    if (ch_.wheel_acc) y_(i++) = r.wheel_acc;
    if (ch_.stroke) y_(i++) = r.stroke;
    kf_.update(y_, r.force);
    const auto& x = kf_.state();
    Measurement m = measured(r);
    m.stroke = x(0);
    m.body_vel = x(1);
    m.tire_deflection = x(2);
    m.wheel_vel = x(3);
    m.stroke_rate = x(1) - x(3);
    return m;
  }

  static QuarterCarKalman::Channels channels(const SensorSuite& s) {
    auto var = [](const SensorChannel& c) {
      return std::max(c.noise * c.noise + c.quantisation * c.quantisation / 12.0, 1e-14);
    };
    QuarterCarKalman::Channels ch;
    ch.body_acc = s.body_acc.fitted;
    ch.wheel_acc = s.wheel_acc.fitted;
    ch.stroke = s.stroke.fitted;
    ch.r_body_acc = var(s.body_acc);
    ch.r_wheel_acc = var(s.wheel_acc);
    ch.r_stroke = var(s.stroke);
    ch.bias_intensity = s.kalman.bias_intensity;
    return ch;
  }
  static double road_intensity(const SensorSuite& s, const RoadConfig& road) {
    std::string cls = s.kalman.road_class;
    if (cls.empty()) cls = road.type == "iso" ? road.road_class : "C";
    return iso8608_velocity_intensity(iso8608_gq0(cls.at(0)), road.speed()) * s.kalman.road_intensity_scale;
  }

 private:
  QuarterCarKalman kf_;
  QuarterCarKalman::Channels ch_;
  QuarterCarKalman::YVec y_;
};

}  // namespace

const std::vector<EstimatorKind>& estimator_kinds() {
  static const std::vector<EstimatorKind> v = {
      {"direct", "the readings as they are; stroke rate by backward difference",
       [](const SensorSuite& s) {
         return s.stroke.fitted ? std::vector<std::string>{"stroke_rate"} : std::vector<std::string>{};
       },
       [](const SensorSuite&, const VehicleParams&, const RoadConfig&, double T) -> std::unique_ptr<Estimator> {
         return std::make_unique<DirectEstimator>(T);
       }},
      {"kalman", "steady-state Kalman filter on the linear quarter car with accelerometer bias states",
       [](const SensorSuite& s) {
         std::vector<std::string> out;
         if (s.stroke.fitted || s.body_acc.fitted || s.wheel_acc.fitted)
           for (const char* c : {"stroke_rate", "body_vel", "wheel_vel", "tire_deflection"}) out.push_back(c);
         if (!s.stroke.fitted && (s.body_acc.fitted || s.wheel_acc.fitted)) out.push_back("stroke");
         return out;
       },
       [](const SensorSuite& s, const VehicleParams& v, const RoadConfig& road, double T) -> std::unique_ptr<Estimator> {
         return std::make_unique<KalmanEstimator>(s, v, road, T);
       }},
      {"levant", "Levant's robust exact differentiator on the stroke (stroke rate = z_1)",
       [](const SensorSuite& s) {
         return s.stroke.fitted ? std::vector<std::string>{"stroke_rate"} : std::vector<std::string>{};
       },
       [](const SensorSuite& s, const VehicleParams&, const RoadConfig&, double T) -> std::unique_ptr<Estimator> {
         return std::make_unique<LevantEstimator>(s.levant, T);
       }},
  };
  return v;
}

const EstimatorKind* find_estimator_kind(const std::string& name) {
  for (const auto& k : estimator_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> estimator_names() {
  std::vector<std::string> v;
  for (const auto& k : estimator_kinds()) v.push_back(k.name);
  return v;
}

std::vector<std::string> estimator_provides(const SensorSuite& s) {
  std::vector<std::string> out;
  if (s.stroke.fitted) out.push_back("stroke");
  if (s.load_pressure.fitted) out.push_back("force");
  if (s.body_acc.fitted) out.push_back("body_acc");
  if (s.wheel_acc.fitted) out.push_back("wheel_acc");
  if (const EstimatorKind* k = find_estimator_kind(s.estimator))
    for (const auto& c : k->derived(s)) out.push_back(c);
  return out;
}

std::unique_ptr<Estimator> make_estimator(const SensorSuite& s, const VehicleParams& v, const RoadConfig& road,
                                          double T) {
  if (const EstimatorKind* k = find_estimator_kind(s.estimator)) return k->make(s, v, road, T);
  throw ConfigError("sensors.estimator = " + s.estimator + ": must be one of " + joined(estimator_names()));
}

}  // namespace raisc
