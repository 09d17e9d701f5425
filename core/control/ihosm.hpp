#pragma once
// I-HOSM baseline (the paper's ref [22] family): backstepping with an
// integral higher-order sliding mode (docs/controllers.md).
//
// Step 1, body (comfort) loop: with q = int xb' dt (state) and the integral
// sliding variable s1 = xb' + c1 q, the virtual control
//   F_d = F_s - m_b (c1 xb' + k1 s1) - k_x x1,   F_s = k_s x1 + k_n x1^3
// cancels the design model's spring and gives, on that model,
//   s1' = -k1 s1 - (k_x x1 + c_p x1') / m_b:
// the body is brought to rest in the inertial frame, the tuned spring k_x
// replaces k_s to keep the suspension centred, and the physical damper c_p
// is kept (cancelling it too leaves the wheel hop undamped and the tyre
// leaves the ground on class B).
// Step 2, actuator loop: z = F_a - F_d, integral sliding variable
// sigma = z + k2 int z dt, and a super-twisting law with gains from the
// Lipschitz bound L (k3 = 1.5 sqrt(L), k4 = 1.1 L):
//   U = [C_tp alpha F_a + A_p^2 alpha x1' + F_d' - k2 z - k3 sig(sigma)^(1/2)
//        - k4 int sign(sigma) dt] / lambda_1
// F_d' is computed from the model (s1' as above, x1'' with the road term
// dropped).
// Tuned: k1, c1, k_x, L.
#include <memory>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/law_controller.hpp"
#include "core/control/gain_range.hpp"
#include "core/control/ihosm_law.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"

namespace raisc {

struct IhosmParams {
  double k1 = 5.0;       ///< body loop gain [1/s], tuned [0, 50]
  double c1 = 1.0;       ///< integral weight of s1 [1/s], tuned [0, 50]
  double k_x = 5000.0;   ///< stroke centring spring [N/m], tuned [0, 50000]
  double L = 1e4;        ///< STA Lipschitz bound [N/s^2 ...], tuned [0, 1e6]
  double k2 = 300.0;     ///< integral sliding weight of the force loop [1/s]
  double force_limit = 1500.0;  ///< |F_d| limit [N]

  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {k1, c1, k_x, L}; }
  /// Sets the tuned gains in gains()' order (the tuner writes them here).
  void set_gains(const std::vector<double>& x) { k1 = x[0]; c1 = x[1]; k_x = x[2]; L = x[3]; }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// The law as the loop runs it (law_controller.hpp, ihosm_law.hpp).
struct IhosmLaw {
  template <class T>
  using Coeffs = IhosmCoeffs<T>;
  template <class T>
  using State = IhosmStateT<T>;
  template <class T>
  RAISC_KERNEL static T command(const Coeffs<T>& c, const LawInput<T>& in, double dt, State<T>& s) {
    return ihosm_command(c, in.stroke, in.stroke_rate, in.body_vel, in.force, dt, s);
  }
};

/// The law's constants for p on the design model; throws ConfigError for invalid p.
IhosmCoeffs<double> ihosm_coeffs(const IhosmParams& p, const VehicleParams& v, const ActuatorParams& a);
/// The design `ihosm`.
std::unique_ptr<Controller> make_ihosm_controller(const IhosmParams& p, const VehicleParams& v, const ActuatorParams& a);

}  // namespace raisc

RAISC_EXTERN_LAW(raisc::IhosmLaw);
