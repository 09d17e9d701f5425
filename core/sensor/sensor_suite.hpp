#pragma once
// The sensors a car carries (`sensors:` in a configuration) and what they
// report at each controller sample. Channels a car can carry:
//
//   body_acc       sprung-mass accelerometer      xb_ddot     [m/s^2]
//   wheel_acc      unsprung-mass accelerometer    xw_ddot     [m/s^2]
//   stroke         LVDT / potentiometer           x_b - x_w   [m]
//   load_pressure  actuator load pressure         P_L [Pa]; force = P_L A_p [N]
//
// Stroke rate, body and wheel velocity and tyre deflection are not sensors:
// a design that needs them gets them from an estimator (core/estimation).
//
// Each channel: y(t) = Q( H( LP( x(t - delay) ) ) + bias + noise ), where
// LP is a first-order low-pass of the given bandwidth (at the controller
// rate), noise is white Gaussian with the given standard deviation per
// sensor sample, Q rounds to the quantisation step, and H holds the value
// between the sensor's own samples (sample_rate_hz <= the controller rate,
// rounded to a whole number of controller periods). The delay is rounded
// to whole controller periods. Draws come from the run's sensor seed
// (Boost.Random's ziggurat normal on the run's xoshiro256** stream).
//
// suite: ideal keeps the paper's idealised loop (the controller reads the
// true states, plus the legacy `sensor.*_noise` additive noise); suite:
// realistic uses the channels below, whose defaults are the datasheet
// figures of docs/sensors.md, and the configured estimator.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sensor/measurement.hpp"
#include "core/random/rng.hpp"

namespace raisc {

struct SensorChannel {
  bool fitted = true;         ///< the car carries this sensor
  double noise = 0.0;         ///< white noise standard deviation per sample [channel unit]
  double bias = 0.0;          ///< constant offset [channel unit]
  double bandwidth_hz = 0.0;  ///< first-order low-pass corner [Hz]; 0: none
  double quantisation = 0.0;  ///< resolution step [channel unit]; 0: none
  double sample_rate_hz = 0.0;  ///< the sensor's own rate [Hz]; 0: the controller rate
  double delay_s = 0.0;       ///< transport delay [s]

  /// First rule broken, naming `path` (e.g. "sensors.stroke"), "" if none.
  std::string validate(const std::string& path, double control_period) const;
  bool operator==(const SensorChannel&) const = default;
};

/// Settings of the Kalman estimator (core/estimation/kalman_estimator.hpp).
struct KalmanSettings {
  double road_intensity_scale = 1.0;  ///< multiplies the ISO 8608 road-velocity intensity [-]
  std::string road_class;             ///< class the process noise assumes; "" = road.class (C for non-ISO roads)
  // The three intensities are the filter's tuning (docs/sensors.md, chosen
  // on seeds 11-13, not the study's roads).
  double bias_intensity = 1e-2;        ///< random walk of the accelerometer offset states [(m/s^2)^2/s]; 0: none
  double force_bias_intensity = 100.0; ///< random walk of the load-pressure offset state, in force [N^2/s]; 0: none
  double force_intensity = 1e4;        ///< white noise on the force state's derivative, beyond eq (6) [N^2/s]
};

/// Settings of Levant's differentiator (core/estimation/levant_differentiator.hpp).
struct LevantSettings {
  int order = 2;            ///< differentiator order n (>= 2): estimates up to the n-th derivative
  double lipschitz = 2e3;   ///< L, bound on |d^(n+1) stroke / dt^(n+1)| [m/s^(n+1)]
};

/// The first-order low-pass of a channel at the controller period T [s]:
/// l_k = l_{k-1} + alpha (x_k - l_{k-1}), alpha = 1 - exp(-2 pi f_c T); 1
/// without a filter. Read by the sensor bank and by the Kalman filter's
/// model of it.
double sensor_lowpass_step(const SensorChannel& c, double T);
/// The channel's transport delay in whole controller periods T [s],
/// round(delay_s / T): what the sensor bank delays by and the Kalman filter
/// is told.
int sensor_delay_samples(const SensorChannel& c, double T);
/// The channel's own sample period in whole controller periods T [s]
/// (1: a new reading at every controller sample), max(1, round(1 / (rate T))).
int sensor_hold_samples(const SensorChannel& c, double T);
/// One channel's running state across controller samples, y = H(LP(x(t -
/// delay))) with the bias, noise and quantiser of sensor_output: the delay
/// line (a ring of the last delay + 1 true values, filled with the first one
/// at the start), the low-pass (started at its first input) and the hold (a
/// new reading every `hold` samples, the first one included). V = double
/// for the sensor bank, a lane vector for the lanes' sensors (SensorLanes,
/// every lane's channel the same); step() is defined in sensor_law.hpp, the
/// one home of a channel's arithmetic.
template <class V>
struct SensorTrack {
  SensorTrack() = default;
  SensorTrack(const SensorChannel& c, double T)
      : delay(static_cast<std::size_t>(sensor_delay_samples(c, T))),
        hold(static_cast<std::size_t>(sensor_hold_samples(c, T))),
        alpha(sensor_lowpass_step(c, T)) {}
  /// The reading at this sample from the true value x of channel c;
  /// draw() gives the standard normal draw of each new reading of a noisy
  /// channel (and is not called otherwise).
  template <class Draw>
  V step(const SensorChannel& c, V x, Draw&& draw);

  std::size_t delay = 0, hold = 1, until_hold = 0, head = 0;  ///< until_hold: samples before the next new reading
  double alpha = 1.0;
  V lp{}, held{};
  bool primed = false;
  std::vector<V> line;
};

/// The most phases the Kalman filter's periodic gain may have: the fitted
/// sensors' hold periods (sensor_hold_samples) must have a common multiple
/// of at most this many controller periods (SensorSuite::validate).
inline constexpr int kKalmanMaxPhases = 1000;

struct SensorSuite {
  std::string suite = "ideal";      ///< ideal | realistic
  std::string estimator = "kalman"; ///< direct | kalman | levant (suite realistic)
  SensorChannel body_acc, wheel_acc, stroke, load_pressure;
  KalmanSettings kalman;
  LevantSettings levant;

  SensorSuite();  ///< the realistic channels' datasheet defaults
  /// The channels in their one order (the sensor bank's, the Kalman
  /// filter's readings): body_acc, wheel_acc, stroke, load_pressure.
  static constexpr std::array<const char*, 4> kChannelNames = {"body_acc", "wheel_acc", "stroke", "load_pressure"};
  std::array<const SensorChannel*, 4> channels() const { return {&body_acc, &wheel_acc, &stroke, &load_pressure}; }
  bool ideal() const { return suite == "ideal"; }
  /// First rule broken ("sensors.<...> = v: rule"), "" if none.
  std::string validate(double control_period) const;
};

/// What the fitted sensors report at one controller sample.
struct SensorReadings {
  double t = 0.0;
  double body_acc = 0.0, wheel_acc = 0.0, stroke = 0.0, force = 0.0;  ///< force = P_L A_p [N]
  bool has_body_acc = false, has_wheel_acc = false, has_stroke = false, has_force = false;
};

/// The running sensors of one simulation (delay lines, filters, holds).
class SensorBank {
 public:
  SensorBank(const SensorSuite& s, double control_period, double piston_area, std::uint64_t seed);
  /// The readings at this controller sample, from the true measurement.
  SensorReadings sample(const Measurement& truth);
  /// The generator of this bank's noise before its first draw (sample()
  /// draws Boost's ziggurat normal from it, channel by channel, those with
  /// noise, at their new readings), for SensorLanes (sensor_lanes.hpp) to
  /// continue in lanes (NormalLanes). Throws std::logic_error once the bank
  /// has drawn.
  Rng normal_stream() const;

 private:
  /// The standard normal draws of the noise, in the order the channels use
  /// them, made kBlock at a time: no draw depends on a reading, so drawing
  /// ahead gives the same stream, and the ziggurat's work and branches leave
  /// the loop's critical path.
  class Normals {
   public:
    explicit Normals(std::uint64_t seed) : rng_(seed) {}
    double next() {
      if (i_ == kBlock) refill();
      return block_[i_++];
    }
    bool untouched() const { return !drawn_; }  ///< no block drawn yet
    const Rng& rng() const { return rng_; }

   private:
    static constexpr int kBlock = 256;
    void refill();
    Rng rng_;
    int i_ = kBlock;
    bool drawn_ = false;
    double block_[kBlock];
  };
  struct Live {
    const SensorChannel* c = nullptr;
    SensorTrack<double> track;
  };
  Live live_[4];
  double area_;
  Normals normals_;
};

}  // namespace raisc
