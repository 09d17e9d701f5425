#pragma once
// The reference front (docs/tuning.md "Pareto fronts"): LQR / H2-optimal
// full-state feedback F = -K z on the linearised quarter car with an ideal
// force actuator (core/control/lqr.hpp: F is applied exactly, no valve, no
// force loop, no saturation), swept over its three weights by NSGA-II, each
// point scored in closed form on the very road spectrum the simulator drives
// (the harmonics of eq 5, harmonic_response: the stationary variance of a
// linear output does not depend on the harmonics' phases, so it is the same
// for every road realisation of the class). The gains are H2-optimal for a
// white road velocity (lqr_gain). It shows what linear optimal control can
// do within the same limits, judged as 3 sigma:
//   3 x RMS stroke <= limits.max_stroke, 3 x RMS F <= limits.max_force,
//   3 x RMS S_c <= limits.max_tire_load_ratio
// (each unless its quantity is an objective). Only objectives with a
// closed form exist here (rms_body_acc, rms_force, sigma3_stroke,
// sigma3_tire_load_ratio); a maximum over a run has none.
//
// Decision vector: log10 of (w_stroke, w_tire, w_force), each in [-3, 3]
// (LqrParams' ranges on a log scale, 1e-3 standing for 0).
//
// With base.preview on, each point is the exact preview LQ of its weights
// and the horizon (core/control/preview_lqr.hpp, harmonic_preview_response):
// the limit of linear control with that much look-ahead.
#include <string>
#include <vector>

#include "core/road/harmonic_road.hpp"
#include "core/scenario/scenario_config.hpp"
#include "optimize/problem/problem.hpp"

namespace raisc {

/// The rule `objectives` breaks for the reference front ("" if none): each
/// must have a closed form (DesignObjective::h2).
std::string h2_objectives_rule(const std::vector<std::string>& objectives);

class H2ReferenceProblem final : public Problem {
 public:
  /// base: the car (vehicle), the limits and an ISO road (class, speed).
  /// Throws ConfigError for another road type or an objective without a
  /// closed form.
  H2ReferenceProblem(const ScenarioConfig& base, std::vector<std::string> objectives);
  std::size_t dimension() const override { return 3; }
  std::vector<double> lower_bounds() const override { return {-3.0, -3.0, -3.0}; }
  std::vector<double> upper_bounds() const override { return {3.0, 3.0, 3.0}; }
  std::vector<std::string> variable_names() const override {
    return {"log10_w_stroke", "log10_w_tire", "log10_w_force"};
  }
  std::size_t objective_count() const override { return objectives_.size(); }
  std::size_t constraint_count() const override { return kept_.size(); }
  Evaluation evaluate(const std::vector<double>& x) const override;

  /// The passive car's point (K = 0) on the same road.
  std::vector<double> passive_point() const;

 private:
  VehicleParams vehicle_;
  ConstraintLimits limits_;
  std::vector<Harmonic> road_;  ///< frequencies and amplitudes (phases unused)
  std::vector<std::string> objectives_;
  std::vector<int> kept_;
  double horizon_;  ///< the exact preview's horizon [s] (base.preview; 0: the LQR without preview)
};

}  // namespace raisc
