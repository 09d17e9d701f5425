#pragma once
// When the measured stroke is news, and the `direct` estimator's stroke rate
// (estimator.hpp). One home for both, on doubles (the estimators) and on
// lanes (the closed loop in lanes, core/scenario/closed_loop.cpp), so that each
// lane's estimate is bit for bit its scalar run's.
namespace raisc {

/// The stroke sensor seen from the controller (sensor_suite.hpp): the bank
/// makes a new reading every `hold` controller periods, at its samples 0,
/// hold, 2 hold, ..., each the stroke `delay` periods before
/// (sensor_delay_samples, sensor_hold_samples). Equal for runs whose
/// estimators can share lanes.
struct StrokeTiming {
  int delay = 0, hold = 1;
  bool operator==(const StrokeTiming&) const = default;
};

/// StrokeTiming counted from the estimator's first sample.
class StrokeClock {
 public:
  StrokeClock() = default;
  explicit StrokeClock(const StrokeTiming& t) : t_(t) {}
  /// Advances to this sample: true when its stroke reading is fresh.
  bool tick() {
    const bool fresh = until_fresh_ == 0;
    until_fresh_ = fresh ? t_.hold - 1 : until_fresh_ - 1;
    age_ = fresh ? t_.delay : age_ + 1;
    return fresh;
  }
  int hold() const { return t_.hold; }
  /// How many controller periods ago the reading in hand described the car.
  int age() const { return age_; }
  const StrokeTiming& timing() const { return t_; }

 private:
  StrokeTiming t_;
  int until_fresh_ = 0, age_ = 0;
};

/// rate_k = (y_k - y_(k-hold)) / (hold T) at a fresh stroke reading y_k [m],
/// 0 at the first; the last rate [m/s] at the samples in between (a held
/// stroke carries no news: its difference would read 0, then the whole
/// change in one period). T_value: double or a lane vector.
template <class T_value>
class StrokeDifference {
 public:
  StrokeDifference() = default;
  /// T: the controller period [s].
  StrokeDifference(const StrokeTiming& t, double T) : clock_(t), period_(t.hold * T) {}
  /// This sample's stroke rate from its stroke reading y.
  T_value update(const T_value& y) {
    if (clock_.tick()) {
      rate_ = started_ ? (y - last_) / period_ : T_value{};
      last_ = y;
      started_ = true;
    }
    return rate_;
  }
  const StrokeTiming& timing() const { return clock_.timing(); }

 private:
  StrokeClock clock_;
  double period_ = 0.0;
  T_value last_{}, rate_{};
  bool started_ = false;
};

}  // namespace raisc
