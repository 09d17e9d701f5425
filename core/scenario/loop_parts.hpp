#pragma once
// The pieces of the closed loop (closed_loop.cpp) that are not the loop
// itself: a run's metric sums, its divergence rule and messages, and what
// happens at a controller sample of a lane whose sensors and estimator run
// lane by lane.
#include <cmath>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "core/control/controller.hpp"
#include "core/estimation/estimator.hpp"
#include "core/model/quarter_car.hpp"
#include "core/random/rng.hpp"
#include "core/scenario/sim_result.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// Sums and extremes of the metrics after the settle time, per lane when T
/// is simd::Vec.
template <class T>
struct RunAccumulator {
  T n{}, acc2{}, wk2{}, stroke2{}, force2{}, tlr2{}, wacc2{};
  T max_stroke{}, max_force{}, max_tlr{};

  /// One step: body acceleration ab, its Wk-weighted value wab [m/s^2],
  /// stroke d [m], force fa [N], tyre load ratio tlr [-], wheel acceleration aw.
  void add(T ab, T wab, T d, T fa, T tlr, T aw) {
    n = n + 1.0;
    acc2 = acc2 + ab * ab;
    wk2 = wk2 + wab * wab;
    stroke2 = stroke2 + d * d;
    force2 = force2 + fa * fa;
    tlr2 = tlr2 + tlr * tlr;
    wacc2 = wacc2 + aw * aw;
    max_stroke = simd::max(max_stroke, simd::abs(d));
    max_force = simd::max(max_force, simd::abs(fa));
    max_tlr = simd::max(max_tlr, tlr);
  }
};

/// The metrics of a run from its sums: RMS = sqrt(sum / n); constraints_ok
/// when the run ended well (ok) and every limit holds.
Metrics finish_metrics(const RunAccumulator<double>& a, double max_u, double saturation, const ConstraintLimits& lim,
                       bool ok);

/// What the controller of one scenario's corner sees at a controller
/// sample: the plant measured, the sensors and the estimator of a realistic
/// suite (or the ideal suite's additive noise).
class ControlSample {
 public:
  /// Corner `corner` of su (0 for the quarter car): its controller,
  /// estimator model and sensor seed.
  explicit ControlSample(const SimulationSetup& su, int corner = 0);
  /// What the controller sees at time t when the sensors would read `truth`
  /// (the plant's measurement, before noise).
  Measurement measure(const Measurement& truth);
  /// The valve opening applied after this sample (clamped), for the estimator.
  void applied(double u) {
    if (estimator_) estimator_->applied(u);
  }
  /// A realistic suite's estimator (nullptr for the ideal suite).
  const Estimator* estimator() const { return estimator_.get(); }
  /// A realistic suite's sensor bank (nullptr for the ideal suite), for a
  /// closed loop in lanes that runs the sensors in lanes on its draws.
  SensorBank* bank() { return bank_.get(); }
  /// A realistic suite's readings of `truth` at this sample, from its sensor
  /// bank: what measure() feeds the estimator, for a closed loop in lanes
  /// that runs the estimators in lanes (then measure() is not called).
  SensorReadings readings(const Measurement& truth) { return bank_->sample(truth); }

 private:
  const SimulationSetup& su_;
  bool noisy_;
  std::unique_ptr<SensorBank> bank_;
  std::unique_ptr<Estimator> estimator_;
  Rng noise_;
};

/// The modes of a corner ahead (LawLanes::mode) on their way to the corner
/// behind it on the same track: lane l's arrive delay[l] controller samples
/// later (the lead between the two corners over the controller period).
/// Only the changes are kept, so memory follows the switches, not the run.
class ModeRelay {
 public:
  ModeRelay() = default;
  explicit ModeRelay(std::vector<long> delay) : delay_(std::move(delay)), changes_(delay_.size()) {}
  /// Lane l's mode at controller sample j in; the mode it had at sample
  /// j - delay out (-1 before the first one has arrived).
  int pass(int l, long j, int mode) {
    auto& c = changes_[static_cast<std::size_t>(l)];
    if (c.empty() || c.back().second != mode) c.emplace_back(j, mode);
    const long due = j - delay_[static_cast<std::size_t>(l)];
    while (c.size() > 1 && c[1].first <= due) c.pop_front();
    return c.front().first <= due ? c.front().second : -1;
  }

 private:
  std::vector<long> delay_;
  std::vector<std::deque<std::pair<long, int>>> changes_;
};

/// What the sensors would read of a quarter car (or a corner as its quarter
/// car's coefficients c see it) in state s over road xf at time t (before noise).
Measurement plant_measurement(const PlantCoeffs<double>& c, const PlantState& s, double xf, double t);

/// Throws ConfigError for a setup simulate() cannot run (missing parts,
/// invalid parameters, a road shorter than the run).
void check_setup(const SimulationSetup& su);

/// "diverged at t = ... s: controller X returned a non-finite command".
std::string nonfinite_command_message(double t, const Controller& c);
/// "diverged at t = ... s: plant state ran away | became non-finite (...)".
std::string plant_divergence_message(double t, bool finite, const Controller& c, double dt);
/// Whether the state sum x_b + v_b + x_w + v_w + F_a is finite (per lane).
template <class T>
auto plant_finite(const PlantStateT<T>& s) {
  return simd::finite(s.xb + s.vb + s.xw + s.vw + s.fa);
}
/// The divergence rule of a run: a non-finite or runaway state (|x| > 1e3 m
/// or |F_a| > 1e9 N); a bool, or a lane mask for simd::Vec.
/// The terms are joined with | (no short circuit), which lane masks need;
/// for T = double clang would warn of | on bools, which is meant here.
template <class T>
auto plant_diverged(const PlantStateT<T>& s) {
  const auto finite = plant_finite(s);
#ifdef __clang__
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wbitwise-instead-of-logical"
#endif
  return (finite == decltype(finite){}) | (simd::abs(s.xb) > 1e3) | (simd::abs(s.xw) > 1e3) | (simd::abs(s.fa) > 1e9);
#ifdef __clang__
#pragma clang diagnostic pop
#endif
}

}  // namespace raisc
