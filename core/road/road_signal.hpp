#pragma once
// A road elevation signal x_f(t) [m] sampled on a uniform time grid.
//
// Every road kind (ISO 8608 harmonic road, class sequence, measured profile)
// is turned into this table once, before the simulation loop, so that the
// loop reads the road by index instead of summing hundreds of sines.
#include <string>
#include <vector>

namespace raisc {

struct RoadSignal {
  double dt = 0.0;             ///< sample spacing [s]
  std::vector<double> x;       ///< elevation x_f(k dt) [m], k = 0..N-1
  std::vector<char> label;     ///< road class per sample ('A'..'H', or '?' unknown)

  double duration() const { return x.empty() ? 0.0 : dt * static_cast<double>(x.size() - 1); }

  /// Cubic (Catmull-Rom) interpolation, exact at the samples and C1
  /// between them; t is clamped to [0, duration()].
  double at(double t) const;

  /// Road class at time t (nearest sample), '?' when unlabelled.
  char label_at(double t) const;

};

/// Evaluates a RoadSignal on a fine uniform grid t = lead + k dt_new, as
/// the simulator does for the RK4 stages (dt_new = dt/2; lead > 0 for a
/// wheel that runs ahead on the track, CarParams::lead_time): the same
/// Catmull-Rom spline as RoadSignal::at, with a multiply instead of a divide
/// and no branches away from the ends. Holds a reference to the signal.
class RoadSampler {
 public:
  RoadSampler(const RoadSignal& road, double dt_new, double lead = 0.0)
      : road_(road), x_(road.x.data()), m_(road.x.size()), r_(dt_new / road.dt), u0_(lead / road.dt), dt_new_(dt_new),
        lead_(lead) {}

  double operator()(long k) const {
    const double u = r_ * static_cast<double>(k) + u0_;
    const std::size_t i = static_cast<std::size_t>(u);
    if (i < 1 || i + 2 >= m_) return road_.at(dt_new_ * static_cast<double>(k) + lead_);
    const double s = u - static_cast<double>(i);
    const double p0 = x_[i - 1], p1 = x_[i], p2 = x_[i + 1], p3 = x_[i + 2];
    return p1 + 0.5 * s * ((p2 - p0) + s * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) +
                                            s * (3.0 * (p1 - p2) + p3 - p0)));
  }

 private:
  const RoadSignal& road_;
  const double* x_;
  std::size_t m_;
  double r_, u0_, dt_new_, lead_;
};

}  // namespace raisc
