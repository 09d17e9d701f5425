#pragma once
// A design's law as the closed loop calls it: written once over the number
// type T (double for one run, a lane vector for a group of runs in
// lockstep), with its own typed state (the Drake idea: the law and its
// constants are const, everything that evolves is a struct the law owns).
//
// The loop (core/scenario/closed_loop.cpp) builds one LawLanes<W> per lane
// group from the group's controllers (Controller::lanes), calls command()
// at every controller sample with what the controller sees in every lane,
// and stop() when a lane's run ends. It never asks which design it runs.
#include <memory>
#include <span>

#include "core/sensor/measurement.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// What a law reads at a controller sample, per lane when T is a lane
/// vector: the Measurement's channels (core/sensor/measurement.hpp), true,
/// noisy or estimated. Units: m, m/s, N, m/s^2; stroke = x_b - x_w,
/// tire_deflection = x_w - x_f, positive up.
template <class T>
using LawInput = ControllerView<T>;

/// One run's input from a Measurement.
inline LawInput<double> law_input(const Measurement& m) {
  return {m.stroke, m.stroke_rate, m.force, m.tire_deflection, m.body_vel, m.wheel_vel, m.body_acc, m.wheel_acc};
}

/// The laws of one lane group (W = double: one run), their states owned here.
/// Called only from translation units built with the lane flags (the loop
/// and the designs' own, core/CMakeLists.txt): W crosses no other ABI.
template <class W>
class LawLanes {
 public:
  virtual ~LawLanes() = default;
  /// The raw valve opening U [m] of every lane at time t [s] (before the
  /// loop's clamp; a non-finite value ends that lane's run); advances the
  /// states over one controller period.
  virtual void command(const LawInput<W>& in, double t, W& u) = 0;
  /// Lane l's run has ended (or the lane pads the group): its state is made
  /// benign and it is no longer read (a design with scalar parts, RAISC's
  /// classifiers, stops feeding them).
  virtual void stop(int /*lane*/) {}
  /// Lane l's discrete mode for traces (RAISC: the gain set in use), -1 if none.
  virtual int mode(int /*lane*/) const { return -1; }
  /// The mode the corner ahead on lane l's track (a half or full car's
  /// front corner) had when it was where this corner is now: called before
  /// command() at every sample once the corner ahead's modes have arrived.
  /// A law that follows the corner ahead takes it (RAISC with
  /// controller.axle_preview); others ignore it.
  virtual void lead(int /*lane*/, int /*mode*/) {}
  /// Every corner's input this sample (the loop's corner order) before
  /// command(), `self` this law's corner: a design of the whole car
  /// (car_lqr) reads the others' too; a corner's design ignores it.
  virtual void car(std::span<const LawInput<W>> /*corners*/, int /*self*/) {}
  /// The previewed road (core/sensor/preview_sensor.hpp) before command(),
  /// at every preview update (preview.rate_hz) when the run has preview on:
  /// `count` heights [m], points[i] the road i controller periods ahead
  /// (i = 0 under the wheel). Valid during this call only. A design that
  /// uses preview (ControllerKind::preview) takes what it needs until the
  /// next update; the configuration refuses preview for the others.
  virtual void preview(const W* /*points*/, int /*count*/) {}
};


class Controller;
/// A lane group's controllers, one a lane, all of one design (equal
/// Controller::law_type()).
using LaneControllers = std::span<const Controller* const>;

}  // namespace raisc
