#include "core/estimation/estimator.hpp"

#include "core/estimation/estimator_kinds.hpp"

#include <cmath>
#include <numbers>

#include "core/config/config_error.hpp"
#include "core/estimation/kalman_estimator.hpp"
#include "core/estimation/levant_differentiator.hpp"
#include "core/estimation/stroke_clock.hpp"
#include "core/model/quarter_car.hpp"
#include "core/road/iso8608.hpp"

namespace raisc {

const std::vector<EstimatorKind>& estimator_kinds() {
  static const std::vector<EstimatorKind> v = {
      {"direct", "the readings as they are; stroke rate by backward difference of the fresh stroke readings",
       [](const SensorSuite& s) {
         return s.stroke.fitted ? std::vector<std::string>{"stroke_rate"} : std::vector<std::string>{};
       },
       [](const SensorSuite& s, const VehicleParams&, const ActuatorParams&, const RoadConfig&, double T) -> std::unique_ptr<Estimator> {
         return std::make_unique<DirectEstimator>(s, T);
       }},
      {"kalman", "steady-state Kalman filter on the linear quarter car with the force, sensor offsets and sensor low-pass as states",
       [](const SensorSuite& s) {
         std::vector<std::string> out;
         if (s.stroke.fitted || s.body_acc.fitted || s.wheel_acc.fitted)
           for (const char* c : {"stroke_rate", "body_vel", "wheel_vel", "tire_deflection"}) out.push_back(c);
         if (!s.stroke.fitted && (s.body_acc.fitted || s.wheel_acc.fitted)) out.push_back("stroke");
         if (!s.load_pressure.fitted && (s.body_acc.fitted || s.wheel_acc.fitted)) out.push_back("force");
         return out;
       },
       [](const SensorSuite& s, const VehicleParams& v, const ActuatorParams& a, const RoadConfig& road,
          double T) -> std::unique_ptr<Estimator> {
         return std::make_unique<KalmanEstimator>(s, v, a, road, T);
       }},
      {"levant", "Levant's robust exact differentiator on the fresh stroke readings (stroke rate = z_1), carried over the reading's delay",
       [](const SensorSuite& s) {
         return s.stroke.fitted ? std::vector<std::string>{"stroke_rate"} : std::vector<std::string>{};
       },
       [](const SensorSuite& s, const VehicleParams&, const ActuatorParams&, const RoadConfig&, double T) -> std::unique_ptr<Estimator> {
         return std::make_unique<LevantEstimator>(s, T);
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

std::unique_ptr<Estimator> make_estimator(const SensorSuite& s, const VehicleParams& v, const ActuatorParams& a,
                                          const RoadConfig& road, double T) {
  if (const EstimatorKind* k = find_estimator_kind(s.estimator)) return k->make(s, v, a, road, T);
  throw ConfigError("sensors.estimator = " + s.estimator + ": must be one of " + joined(estimator_names()));
}

}  // namespace raisc
