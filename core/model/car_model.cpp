#include "core/model/car_model.hpp"

#include "core/config/config_error.hpp"

namespace raisc {

template <int N>
CarModel<N>::CarModel(const VehicleParams& vehicle, const ActuatorParams& actuator) : v_(vehicle), a_(actuator) {
  if (auto e = vehicle.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = actuator.validate(); !e.empty()) throw ConfigError(e);
  if (vehicle.corners() != N)
    throw ConfigError(std::string("vehicle.layout = ") + to_string(vehicle.layout) + ": not a car of " +
                      std::to_string(N) + " corners");
  const VehicleLayout l = vehicle.layout;
  const CarBody& b = vehicle.car.body(l);
  c_.inv_m = 1.0 / b.sprung_mass;
  c_.inv_iyy = 1.0 / b.pitch_inertia;
  c_.inv_ixx = N == 4 ? 1.0 / b.roll_inertia : 0.0;
  for (int i = 0; i < N; ++i) {
    const auto p = vehicle.car.position(l, i);
    c_.x[i] = p[0], c_.y[i] = p[1];
    c_.arb[i] = N == 4 ? (CarParams::is_front(l, i) ? b.anti_roll_front : b.anti_roll_rear) : 0.0;
    // The corner's own constants are its quarter car's (one home: QuarterCar).
    const PlantCoeffs<double> q = QuarterCar(vehicle.corner_car(i), actuator).coeffs();
    c_.ks[i] = q.ks, c_.kn[i] = q.kn, c_.cp[i] = q.cp, c_.kt[i] = q.kt;
    c_.inv_mw[i] = q.inv_mw, c_.kt_over_fst[i] = q.kt_over_fst;
    c_.valve_k[i] = q.valve_k, c_.ps[i] = q.ps, c_.inv_ap[i] = q.inv_ap, c_.leak[i] = q.leak, c_.hyd_k[i] = q.hyd_k;
  }
}

template class CarModel<2>;
template class CarModel<4>;

}  // namespace raisc
