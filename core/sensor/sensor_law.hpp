#pragma once
// One sensor channel's arithmetic at a controller sample (sensor_suite.hpp:
// y = Q(H(LP(x(t - delay))) + bias + noise)), written once as templates over
// the value type: T = double for SensorBank, a lane vector for the lane
// simulator's sensors (SensorLanes, sensor_lanes.hpp), SensorTrack::step
// the channel's state across samples. Only + - * /, selects and
// round_half_away, so both paths give the same bits.
#include "core/sensor/sensor_suite.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// The load-pressure channel's true value from the actuator force, P_L =
/// F / A_p [Pa] (force [N], piston area A_p [m^2]), and the force a pressure
/// reading stands for, F = P_L A_p [N]: what the sensors read and report.
template <class T, class A>
RAISC_KERNEL T load_pressure_of_force(T force, A piston_area) {
  return force / piston_area;
}
template <class T, class A>
RAISC_KERNEL T force_of_load_pressure(T pressure, A piston_area) {
  return pressure * piston_area;
}

/// The first-order low-pass l_k = l_{k-1} + alpha (x_k - l_{k-1}), alpha
/// from sensor_lowpass_step; alpha = 1 (no filter) passes x itself.
template <class T>
RAISC_KERNEL T sensor_lowpass(T lp, T x, double alpha) {
  return alpha == 1.0 ? x : lp + alpha * (x - lp);
}

/// A fresh reading from the filtered value lp: plus the bias and z standard
/// normal draws times the noise (z unused without noise), rounded to the
/// quantisation step (halves away from zero; none for a step of 0).
template <class T>
RAISC_KERNEL T sensor_output(const SensorChannel& c, T lp, T z) {
  T y = lp + c.bias;
  if (c.noise > 0) y = y + c.noise * z;
  if (c.quantisation > 0) y = c.quantisation * simd::round_half_away(y / c.quantisation);
  return y;
}

template <class V>
template <class Draw>
RAISC_KERNEL V SensorTrack<V>::step(const SensorChannel& c, V x, Draw&& draw) {
  if (delay > 0) {
    if (line.empty()) line.assign(delay + 1, x);  // the first value until `delay` samples have passed
    line[head] = x;
    if (++head == line.size()) head = 0;
    x = line[head];  // written `delay` samples ago
  }
  if (!primed) {
    lp = x;
    primed = true;
  }
  lp = sensor_lowpass(lp, x, alpha);
  if (until_hold-- == 0) {  // every hold-th sample, the first one included
    until_hold = hold - 1;
    held = sensor_output(c, lp, c.noise > 0 ? draw() : V{});
  }
  return held;
}

}  // namespace raisc
