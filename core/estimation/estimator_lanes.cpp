// The estimators in lanes (a lane-flag unit): a lane group's Kalman filters
// of one recursion, `direct`'s stroke difference and Levant's
// differentiators of one timing, each the recursion of its kind's scalar
// update() (estimator_kinds.hpp), so a lane gives its run's bits.
#include <array>
#include <cstring>
#include <memory>
#include <typeinfo>

#include "core/estimation/estimator_kinds.hpp"

namespace raisc {

namespace {

template <class K>
const K& kind_of(const Estimator* e) {
  return static_cast<const K&>(*e);  // every lane's estimator is of this kind (same_lanes)
}

/// The filters of a group (QuarterCarKalman::Recursion<W>, one recursion
/// for every lane) and each lane's design model for q = lambda_1 U.
template <class W>
class KalmanGroup final : public EstimatorLanes<W> {
 public:
  explicit KalmanGroup(LaneEstimators e) : k0_(kind_of<KalmanEstimator>(e[0])), rec_(k0_.filter()) {
    constexpr int L = simd::kWidth<W>;
    std::array<const PlantCoeffs<double>*, L> m{};
    for (std::size_t l = 0; l < L; ++l) m[l] = &kind_of<KalmanEstimator>(e[l]).model();
    model_ = simd::gather<PlantCoeffs, W>(m);
  }
  void update(const W* reading, ControllerView<W>& out) override {
    W y[QuarterCarKalman::kChannels] = {};
    for (int ch = 0, i = 0; ch < QuarterCarKalman::kChannels; ++ch)
      if (k0_.fitted(ch)) y[i++] = reading[ch];
    x_ = rec_.update(k0_.filter(), y, q_);
    out.stroke = x_[QuarterCarKalman::kD], out.body_vel = x_[QuarterCarKalman::kVb];
    out.tire_deflection = x_[QuarterCarKalman::kE];
    out.wheel_vel = x_[QuarterCarKalman::kVw], out.force = x_[QuarterCarKalman::kF];
    out.stroke_rate = x_[QuarterCarKalman::kVb] - x_[QuarterCarKalman::kVw];
    // The accelerometers passed on as read (KalmanEstimator::update, measured()).
    out.body_acc = reading[QuarterCarKalman::body_acc], out.wheel_acc = reading[QuarterCarKalman::wheel_acc];
  }
  // q = lambda_1(F_a, U) U at the force estimated now (KalmanEstimator::applied).
  void applied(const W& u) override { q_ = plant_lambda1(model_, x_[QuarterCarKalman::kF], u) * u; }

 private:
  const KalmanEstimator& k0_;
  QuarterCarKalman::Recursion<W> rec_;
  PlantCoeffs<W> model_;
  const W* x_ = nullptr;
  W q_{};
};

/// DirectEstimator::update in lanes: the stroke differenced, the force and
/// accelerations as read, no velocities, no tyre deflection.
template <class W>
class DirectGroup final : public EstimatorLanes<W> {
 public:
  explicit DirectGroup(LaneEstimators e)
      : rate_(kind_of<DirectEstimator>(e[0]).timing(), kind_of<DirectEstimator>(e[0]).period()) {}
  void update(const W* reading, ControllerView<W>& out) override {
    out.stroke = reading[QuarterCarKalman::stroke];
    out.stroke_rate = rate_.update(out.stroke);
    pass_on(reading, out);
  }
  static void pass_on(const W* reading, ControllerView<W>& out) {
    out.force = reading[QuarterCarKalman::force];
    out.tire_deflection = out.body_vel = out.wheel_vel = W{};
    out.body_acc = reading[QuarterCarKalman::body_acc], out.wheel_acc = reading[QuarterCarKalman::wheel_acc];
  }

 private:
  StrokeDifference<W> rate_;
};

/// LevantEstimator::update in lanes: one clock and order, each lane's gains.
template <class W>
class LevantGroup final : public EstimatorLanes<W> {
 public:
  explicit LevantGroup(LaneEstimators e) {
    const LevantEstimator& e0 = kind_of<LevantEstimator>(e[0]);
    d_ = LevantStroke<W>(e0.timing(), e0.coeffs(), e0.period());
    for (int i = 0; i <= kLevantMaxOrder; ++i)
      for (int l = 0; l < simd::kWidth<W>; ++l)
        simd::set(gain_[i], l, kind_of<LevantEstimator>(e[static_cast<std::size_t>(l)]).coeffs().gain[static_cast<std::size_t>(i)]);
  }
  void update(const W* reading, ControllerView<W>& out) override {
    d_.update(gain_, reading[QuarterCarKalman::stroke], out.stroke, out.stroke_rate);
    DirectGroup<W>::pass_on(reading, out);
  }

 private:
  LevantStroke<W> d_;
  W gain_[kLevantMaxOrder + 1] = {};
};

}  // namespace

bool DirectEstimator::same_lanes(const Estimator& o) const {
  return typeid(o) == typeid(*this) && kind_of<DirectEstimator>(&o).timing() == timing() &&
         kind_of<DirectEstimator>(&o).period() == period();
}

bool LevantEstimator::same_lanes(const Estimator& o) const {
  if (typeid(o) != typeid(*this)) return false;
  const LevantEstimator& b = kind_of<LevantEstimator>(&o);
  return b.timing() == timing() && b.coeffs().order == coeffs().order && b.coeffs().period == coeffs().period &&
         b.period() == period();
}

// The same Steps of every phase, the same delays and predictor, the same
// fitted channels: a group's filters run in lanes only then.
bool KalmanEstimator::same_lanes(const Estimator& o) const {
  if (typeid(o) != typeid(*this)) return false;
  const KalmanEstimator& b = kind_of<KalmanEstimator>(&o);
  const QuarterCarKalman &fa = filter(), &fb = b.filter();
  auto same_step = [](const QuarterCarKalman::Step& p, const QuarterCarKalman::Step& q) {
    return p.n == q.n && p.m == q.m && std::memcmp(p.F, q.F, sizeof p.F) == 0 && std::memcmp(p.K, q.K, sizeof p.K) == 0 &&
           std::memcmp(p.g, q.g, sizeof p.g) == 0;
  };
  for (int c = 0; c < QuarterCarKalman::kChannels; ++c)
    if (fitted(c) != b.fitted(c)) return false;
  if (fa.phases() != fb.phases() || fa.delay() != fb.delay()) return false;
  for (int j = 0; j < fa.phases(); ++j)
    if (!same_step(fa.phase_step(static_cast<std::size_t>(j)), fb.phase_step(static_cast<std::size_t>(j)))) return false;
  if (fa.delay() == 0) return true;
  const QuarterCarKalman::Predict &pa = fa.predictor(), &pb = fb.predictor();
  if (pa.n != pb.n || std::memcmp(pa.A, pb.A, sizeof pa.A) != 0 || std::memcmp(pa.b, pb.b, sizeof pa.b) != 0) return false;
  for (int i = 0; i < fa.readings(); ++i)
    if (fa.held_back(i) != fb.held_back(i)) return false;
  return true;
}

#define RAISC_DEFINE_ESTIMATOR_LANES(Kind, Group)                                                               \
  std::unique_ptr<EstimatorLanes<simd::Vec>> Kind::lanes(LaneEstimators e, Width<simd::Vec>) const {           \
    return std::make_unique<Group<simd::Vec>>(e);                                                               \
  }                                                                                                             \
  std::unique_ptr<EstimatorLanes<simd::PairVec>> Kind::lanes(LaneEstimators e, Width<simd::PairVec>) const {   \
    return std::make_unique<Group<simd::PairVec>>(e);                                                           \
  }                                                                                                             \
  std::unique_ptr<EstimatorLanes<simd::TripleVec>> Kind::lanes(LaneEstimators e, Width<simd::TripleVec>) const { \
    return std::make_unique<Group<simd::TripleVec>>(e);                                                         \
  }
RAISC_DEFINE_ESTIMATOR_LANES(KalmanEstimator, KalmanGroup)
RAISC_DEFINE_ESTIMATOR_LANES(DirectEstimator, DirectGroup)
RAISC_DEFINE_ESTIMATOR_LANES(LevantEstimator, LevantGroup)
#undef RAISC_DEFINE_ESTIMATOR_LANES

}  // namespace raisc
