#pragma once
// Discrete Kalman filter on the linearised quarter car (eq 1-2 with the
// cubic spring term dropped) that models the sensors it reads: their
// first-order low-pass and their offsets, and the actuator force as a state.
//
// Physical states p = [d, v_b, e, v_w, F] (stroke d = x_b - x_w [m], body
// velocity [m/s], tyre deflection e = x_w - x_f [m], wheel velocity [m/s],
// actuator force [N]):
//   d'   = v_b - v_w
//   v_b' = (-k_s d - c_p (v_b - v_w) + F) / m_b
//   e'   = v_w - xf'                      xf' white, two-sided intensity Phi
//   v_w' = ( k_s d + c_p (v_b - v_w) - k_t e - F) / m_w
//   F'   = -C_tp alpha F - A_p^2 alpha (v_b - v_w) + q + w_F          (eq 6)
// with q = lambda_1(F, U) U the valve's term for the command U held over
// the period, evaluated at the current estimate (a known input; the
// filter's gain stays the steady-state one), and w_F white of intensity q_F
// [N^2/s] for what the actuator model misses. Without an actuator model
// the force is a random walk (q = 0, no leakage or flow terms).
// Phi follows from ISO 8608 at speed v for waviness 2: the road velocity's
// one-sided PSD is 4 pi^2 G_q(n0) n0^2 v, so Phi = 2 pi^2 G_q(n0) n0^2 v
// [m^2/s] (times `road_intensity_scale`).
//
// Sensor states (one per fitted channel, only where the channel has them):
//   b_c   its offset, a random walk of intensity `bias_intensity` [unit^2/s]
//   l_c   its low-pass, l_k = (1 - alpha) l_{k-1} + alpha h_c(p_k), exactly
//         the sensor bank's discrete filter (core/sensor/sensor_suite.cpp)
// with h_c the channel's true value: the body / wheel acceleration (rows
// v_b', v_w' above), the stroke d or the force F. A reading is
//   y_c = (l_c or h_c(p)) + b_c + noise,  R_c = noise^2 + q^2/12
// (quantisation step q). The stroke has no offset state: a stroke offset
// b_d and a force offset enter the stroke's mean the same way (k_s b_d
// reads as a force offset), so the filter can explain both by the force,
// which keeps the estimated spring force k_s d - F unbiased: what a
// model-based law (HOSM-NSTSM's sigma0'') reads. It does so when q_F leaves
// the force free enough; with q_F = 1e2 N^2/s the accelerometer offsets
// take k_s b_d instead and the spring force is off by it (docs/sensors.md,
// the tuning). Without the force and offset states a
// 0.1 % FS pressure offset (6.7 N) drives HOSM-NSTSM's stroke to the bump
// stop, and without the low-pass states the 1 kHz accelerometer and force
// filters' lag (0.16 ms) makes it oscillate (measured; docs/sensors.md).
//
// Discretised exactly at the controller period (Van Loan for the process
// noise of p), the sensor states appended by their discrete recursions; the
// steady-state gain K and covariances come from the filter's discrete
// algebraic Riccati equation.
//
// A sensor's own sample rate (Sensor::hold, a new reading every h_c
// controller periods, held in between): a held reading carries no news, so
// the filter corrects with the fresh readings only. The set of fresh
// channels repeats every P = lcm(h_c) samples, and so does the gain: a
// periodic steady-state filter, one Step per phase, its covariances from the
// periodic Riccati equation (the period's map composed in closed form, its
// fixed point found by the same doubling as the plain DARE). P is at most
// kMaxPhases.
//
// Transport delay (Sensor::delay, whole controller periods d_c): the filter
// runs D = max d_c samples behind. Each reading is held back a further
// D - d_c samples, so that every reading fed at sample k is a function of
// the car at k - D, and the filter's own state x is the estimate at k - D;
// the estimate it reports is x carried forward over the last D periods by
// the model with the valve inputs that were applied, the road's unknown
// part left at its zero mean:
//   x^_k = Ad^D x_(k-D) + sum_(j=1..D) Ad^(D-j) Bd q_(k-D+j-1),
// as D steps x <- Ad x + Bd q (D matrix-vector products per sample). The
// covariances recorded are the filter's, at k - D. With no delay the
// filter is the plain one above, step for step.
#include <array>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"
#include "core/sensor/sensor_suite.hpp"

namespace raisc {

class QuarterCarKalman {
 public:
  /// The channels in the order of a reading vector y.
  enum Channel { body_acc = 0, wheel_acc = 1, stroke = 2, force = 3 };
  static constexpr int kChannels = 4;
  static constexpr int kPhysical = 5;  ///< d, v_b, e, v_w, F
  static constexpr int kMaxStates = kPhysical + 2 * kChannels;
  enum PhysicalState { kD = 0, kVb = 1, kE = 2, kVw = 3, kF = 4 };

  /// What the filter knows about one sensor.
  struct Sensor {
    bool fitted = true;
    double variance = 1e-4;       ///< per-sample measurement variance [unit^2]
    double alpha = 1.0;           ///< low-pass step of the sensor, l += alpha (x - l); 1: no filter
    double bias_intensity = 0.0;  ///< random walk of its offset state [unit^2/s]; 0: no offset state
    int delay = 0;                ///< transport delay [controller periods] (sensor_delay_samples)
    int hold = 1;                 ///< a new reading every `hold` controller periods (sensor_hold_samples)
  };
  struct Channels {
    std::array<Sensor, kChannels> sensor;  ///< indexed by Channel; force in N (P_L A_p)
    double force_intensity = KalmanSettings{}.force_intensity;  ///< q_F, white noise on the force state's derivative [N^2/s]
  };

  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;
  /// Up to four readings, sized at run time without heap allocation.
  using YVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kChannels, 1>;
  using CMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kChannels, kMaxStates>;
  using KMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kChannels>;
  using RMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kChannels, kChannels>;

  /// With `actuator`, the force follows eq (6)'s linear part plus the
  /// valve input q of update(); without, it is a random walk. Throws
  /// ConfigError when no channel is fitted or the Riccati equation has no
  /// stabilising solution.
  QuarterCarKalman(const VehicleParams& v, double period, double road_intensity, const Channels& ch,
                   const ActuatorParams* actuator = nullptr);

  /// One step: predict with the valve input q [N/s] held over the last
  /// period, then correct with y (the fitted channels' readings in Channel
  /// order): x+ = (I - K C)(Ad x + Bd q) + K y, run as the one recursion
  /// x+ = F x + g q + K y (Step below).
  /// With a transport delay, y is this sample's readings as the delayed
  /// sensors give them and q the input of the last period, as without.
  void update(const YVec& y, double q = 0.0) { run_.update(*this, y.data(), q); }
  /// D, the largest fitted channel's delay [controller periods].
  int delay() const { return delay_; }
  /// P, the period of the fresh-reading pattern [controller periods] (1: every reading every sample).
  int phases() const { return phases_.empty() ? 1 : static_cast<int>(phases_.size()); }
  static constexpr int kMaxPhases = kKalmanMaxPhases;  ///< sensor_suite.hpp, checked at load
  int states() const { return static_cast<int>(Ad_.rows()); }
  int readings() const { return static_cast<int>(C_.rows()); }

  /// The estimate at this sample (with a delay, carried forward from k - D).
  Eigen::Map<const Eigen::VectorXd> state() const { return {run_.estimate(), step_.n}; }
  double state(int i) const { return run_.estimate()[i]; }
  // With sensors at their own rates these three are phase 0's; with a
  // delay they are the filter's own, at k - D (header).
  const Mat& covariance() const { return P_; }         ///< steady-state a-posteriori
  const KMat& gain() const { return K_; }
  const Mat& Ad() const { return Ad_; }
  const Vec& Bd() const { return Bd_; }  ///< input column of the valve term q
  const Mat& Qd() const { return Qd_; }
  const CMat& C() const { return C_; }
  const RMat& R() const { return R_; }

  /// The recursion update() runs, precomputed from the steady-state gain:
  /// F = (I - K C) Ad, g = (I - K C) Bd, stored by columns padded to kPad
  /// rows with zeros, so that the step is n + m column updates of whole
  /// vectors. F x is formed right after each update, for the next one, so
  /// that a sample's readings wait only for g q + K y (no time difference
  /// measurable on this VM either way). Each x+_i is summed in one fixed order,
  /// ((F_i0 x_0 + ... + F_i,n-1 x_n-1) + g_i q) + K_i0 y_0 + ... + K_i,m-1 y_m-1,
  /// whatever the vector width, so the bits do not depend on the build's lanes;
  /// Recursion<W> below for lane vectors (many filters of one Step, one
  /// per lane; the closed loop in lanes's) sums in the same order (tests/lane_simulator_test.cpp).
  static constexpr int kPad = kMaxStates + kMaxStates % 2;  ///< whole pairs (simd::Vec2)
  struct Step {
    alignas(16) double F[kMaxStates][kPad] = {};  ///< F[j][i] = F(i, j)
    alignas(16) double K[kChannels][kPad] = {};   ///< K[c][i] = K(i, c)
    alignas(16) double g[kPad] = {};
    int n = 0, m = 0;
  };
  /// x <- fx + g q + K y with s's g and K, then fx <- F x with next's F
  /// (the next sample's Step; s itself without phases) (kalman_step.cpp, in
  /// pairs of doubles). x and fx have kPad entries (those past n stay 0), y m.
  static void step(const Step& s, const Step& next, double* x, double* fx, const double* y, double q);
  /// The model's step without a reading, x <- Ad x + Bd q, by padded columns
  /// (kalman_step.cpp): x+_i = (Ad_i0 x_0 + ... + Ad_i,n-1 x_n-1) + Bd_i q.
  struct Predict {
    alignas(16) double A[kMaxStates][kPad] = {};  ///< A[j][i] = Ad(i, j)
    alignas(16) double b[kPad] = {};
    int n = 0;
  };
  static void predict(const Predict& p, double* x, double q);
  /// The filter's recursion as update() runs it, sample k: the Step of
  /// phase k mod P (phase_step; every sample phase_step(0) without phases),
  /// and with a delay D each reading i held back held_back(i) = D - d_i
  /// samples (the first reading standing for those before it), the filter
  /// fed the input of period k - D - 1, and the estimate carried forward by
  /// D predictor() steps with the inputs of periods k - D .. k - 1.
  const Step& phase_step(std::size_t j) const { return phases_.empty() ? step_ : phases_[j]; }
  const Predict& predictor() const { return predict_; }
  int held_back(int i) const { return held_back_[static_cast<std::size_t>(i)]; }

  /// That recursion's running part over the value type W, written once:
  /// W = double is this filter's own (update()), W = a lane vector many
  /// filters of one recursion, one per lane (the closed loop in lanes; the same
  /// sums in the same order for each lane, so a lane has this filter's
  /// bits). The state starts at zero.
  template <class W>
  class Recursion {
   public:
    Recursion() = default;
    /// Sized for filter f's delay, hold-backs and phases.
    explicit Recursion(const QuarterCarKalman& f) : delay_(f.delay()), phases_(static_cast<std::size_t>(f.phases())) {
      if (delay_ == 0) return;
      for (int i = 0; i < f.readings(); ++i) ring_[i].resize(static_cast<std::size_t>(f.held_back(i)) + 1);
      q_ring_.assign(static_cast<std::size_t>(delay_) + 1, W{});
    }
    /// One sample of filter f (the one this was sized for): the fitted
    /// readings y (m of them, Channel order) and the input q of the last
    /// period; returns the estimate at this sample (kPad entries).
    const W* update(const QuarterCarKalman& f, const W* y, W q) {
      const Step& now = f.phase_step(phase_);
      if (++phase_ == phases_) phase_ = 0;
      const Step& next = f.phase_step(phase_);
      if (delay_ == 0) {
        step_of(now, next, x_, fx_, y, q);
        return x_;
      }
      const int m = now.m;
      if (!primed_) {  // the first readings stand for the ones before them, as in the sensor bank
        for (int i = 0; i < m; ++i) ring_[i].assign(ring_[i].size(), y[i]);
        primed_ = true;
      }
      W yd[kChannels];
      for (int i = 0; i < m; ++i) {
        ring_[i][head_[i]] = y[i];
        if (++head_[i] == ring_[i].size()) head_[i] = 0;
        yd[i] = ring_[i][head_[i]];  // written D - d_i samples ago
      }
      // The inputs of periods k-D-1 .. k-1; the oldest drives the filter's own step.
      const std::size_t nq = q_ring_.size();
      q_ring_[q_head_] = q;
      if (++q_head_ == nq) q_head_ = 0;
      step_of(now, next, x_, fx_, yd, q_ring_[q_head_]);
      for (int i = 0; i < kPad; ++i) xp_[i] = x_[i];
      for (std::size_t j = 1; j < nq; ++j) predict_of(f.predictor(), xp_, q_ring_[(q_head_ + j) % nq]);
      return xp_;
    }
    /// The estimate at the last sample (with a delay, carried forward).
    const W* estimate() const { return delay_ == 0 ? x_ : xp_; }

   private:
    // The kernels: step() and predict() (pairs of doubles) for the filter
    // itself, the same sums lane by lane for vectors (always inlined, as the
    // lane kernels are: a vector passed by value goes through memory).
    [[gnu::always_inline]] static void step_of(const Step& s, const Step& next, W* x, W* fx, const W* y, W q) {
      if constexpr (std::is_same_v<W, double>) {
        step(s, next, x, fx, y, q);
      } else {
        // Row by row, each row's sum in one accumulator (a lane group's
        // rows do not fit in registers; a row's sum does): the same terms
        // in the same order as step()'s.
        for (int i = 0; i < s.n; ++i) {
          W a = fx[i] + s.g[i] * q;
          for (int c = 0; c < s.m; ++c) a = a + s.K[c][i] * y[c];
          x[i] = a;
        }
        for (int i = 0; i < s.n; ++i) {
          W a{};
          for (int j = 0; j < s.n; ++j) a = a + next.F[j][i] * x[j];
          fx[i] = a;
        }
      }
    }
    [[gnu::always_inline]] static void predict_of(const Predict& p, W* x, W q) {
      if constexpr (std::is_same_v<W, double>) {
        predict(p, x, q);
      } else {
        W a[kPad];
        for (int i = 0; i < p.n; ++i) {
          W r{};
          for (int j = 0; j < p.n; ++j) r = r + p.A[j][i] * x[j];
          a[i] = r;
        }
        for (int i = 0; i < p.n; ++i) x[i] = a[i] + p.b[i] * q;
      }
    }
    int delay_ = 0;
    std::size_t phases_ = 1, phase_ = 0;
    W x_[kPad] = {};   ///< the filter's state, padded with zeros
    W fx_[kPad] = {};  ///< F x of the current state
    W xp_[kPad] = {};  ///< x carried forward to this sample (a delay)
    std::vector<W> ring_[kChannels];    ///< reading i held back D - d_i samples, by reading index
    std::size_t head_[kChannels] = {};
    std::vector<W> q_ring_;             ///< the last D + 1 inputs q, the oldest at q_head_
    std::size_t q_head_ = 0;
    bool primed_ = false;
  };

 private:
  Mat Ad_, Qd_, P_, Pm_;
  Vec Bd_;
  Step step_;
  int delay_ = 0;                      ///< D (none: 0)
  Predict predict_;                    ///< a delay's forward prediction
  std::array<int, kChannels> held_back_{};  ///< D - d_i by reading index
  std::vector<Step> phases_;           ///< sensors at their own rates: the Step of each phase k mod P (none: empty)
  Recursion<double> run_;
  CMat C_;
  KMat K_;
  RMat R_;
};

}  // namespace raisc
