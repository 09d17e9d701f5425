#pragma once
// The `direct` estimator's stroke rate (estimator.hpp): the backward
// difference of the fresh stroke readings, held in between. One home for
// its arithmetic, on doubles (DirectEstimator) and on lanes (the lane
// simulator, core/scenario/lane_simulator.cpp), so that each lane's rate is
// bit for bit its scalar run's.
namespace raisc {

/// What the difference needs of the stroke sensor and the controller: a
/// fresh reading every `hold` controller periods from the first sample
/// (sensor_hold_samples), so the readings differenced lie `period` = hold T
/// [s] apart. Equal for runs whose differences can share lanes.
struct StrokeDifferenceClock {
  int hold = 1;
  double period = 0.0;  ///< [s]
  bool operator==(const StrokeDifferenceClock&) const = default;
};

/// rate_k = (y_k - y_(k-hold)) / (hold T) at a fresh reading y_k [m], 0 at
/// the first; the last rate [m/s] at the samples in between (a held stroke
/// carries no news: its difference would read 0, then the whole change in
/// one period). T: the value type, double or a lane vector.
template <class T>
class StrokeDifference {
 public:
  StrokeDifference() = default;
  explicit StrokeDifference(const StrokeDifferenceClock& c) : clock_(c) {}
  /// This sample's stroke rate from its stroke reading y.
  T update(const T& y) {
    if (until_fresh_ == 0) {
      rate_ = started_ ? (y - last_) / clock_.period : T{};
      last_ = y;
      started_ = true;
      until_fresh_ = clock_.hold - 1;
    } else {
      --until_fresh_;
    }
    return rate_;
  }
  const StrokeDifferenceClock& clock() const { return clock_; }

 private:
  StrokeDifferenceClock clock_;
  T last_{}, rate_{};
  int until_fresh_ = 0;
  bool started_ = false;
};

}  // namespace raisc
