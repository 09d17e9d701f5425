#pragma once
// The ANN baseline's law (ann.hpp) written once as a template over the
// value type: T = double for AnnController, a lane vector for the lane
// simulator (one scenario, with its own weights, per lane). tanh is the
// lanes' own (core/simd/lanes.hpp), so both paths give the same bits.
//
//   inputs  u = [x1/0.02 m, x1'/0.2 m/s, xb'/0.2 m/s, xw'/0.5 m/s]
//   hidden  h_i = tanh(b_h{i} + sum_j w_h{i}_{j} u_j),  i = 0..3
//   output  F_d = force_limit tanh(b_o + sum_i w_o{i} h_i)            [N]
//   U       = force loop (force_loop.hpp) of F_d                     [m]
#include "core/control/force_loop.hpp"

namespace raisc {

/// The network's shape: 4 inputs, 4 hidden units, one output.
struct AnnShape {
  static constexpr int kInputs = 4;
  static constexpr int kHidden = 4;
  /// Layout: w_h (row-major hidden x input), b_h, w_o, b_o.
  static constexpr int kWeights = kHidden * kInputs + kHidden + kHidden + 1;
};

/// The weights, the output scale and the force loop, per lane when T is a lane vector.
template <class T>
struct AnnCoeffs {
  T w[AnnShape::kWeights];
  T force_limit;  ///< [N]
  ForceLoopCoeffs<T> loop;
};

/// F_d of the network [N] at stroke [m], stroke rate, body and wheel velocity [m/s].
template <class T>
RAISC_KERNEL T ann_desired_force(const AnnCoeffs<T>& c, T stroke, T stroke_rate, T body_vel, T wheel_vel) {
  constexpr int I = AnnShape::kInputs, H = AnnShape::kHidden;
  const T u[I] = {stroke / 0.02, stroke_rate / 0.2, body_vel / 0.2, wheel_vel / 0.5};
  T out = c.w[H * I + 2 * H];
  for (int i = 0; i < H; ++i) {
    T a = c.w[H * I + i];
    for (int j = 0; j < I; ++j) a = a + c.w[i * I + j] * u[j];
    out = out + c.w[H * I + H + i] * simd::tanh(a);
  }
  return c.force_limit * simd::tanh(out);
}

/// Valve opening U [m]: the force loop driving the measured force [N] to the network's F_d.
template <class T>
RAISC_KERNEL T ann_command(const AnnCoeffs<T>& c, T stroke, T stroke_rate, T force, T body_vel, T wheel_vel) {
  return force_loop_command(c.loop, force, stroke_rate, ann_desired_force(c, stroke, stroke_rate, body_vel, wheel_vel));
}

}  // namespace raisc
