#include "optimize/fitting/bench_design.hpp"

#include <Eigen/Dense>
#include <ceres/jet.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"
#include "core/config/work_limits.hpp"
#include "core/model/actuator_force_model.hpp"
#include "optimize/algorithm/pso.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/problem/problem.hpp"

namespace raisc {

std::string BenchLimits::validate() const {
  using rules::fmt;
  auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  if (!positive(max_valve_opening) || max_valve_opening < 1e-8)
    return "--max-valve-opening (max_valve_opening) = " + fmt(max_valve_opening) + ": must be a finite number >= 1e-8 m";
  if (!positive(max_stroke) || max_stroke < 1e-6) return "--max-stroke (max_stroke) = " + fmt(max_stroke) + ": must be a finite number >= 1e-6 m";
  if (!positive(max_piston_velocity)) return "--max-piston-velocity (max_piston_velocity): must be a finite number > 0 m/s";
  if (!positive(max_force)) return "--max-force (max_force): must be a finite number > 0 N";
  if (!positive(max_load_pressure)) return "--max-load-pressure (max_load_pressure): must be a finite number > 0 Pa";
  if (!positive(min_frequency)) return "--min-frequency (min_frequency): must be a finite number > 0 Hz";
  if (!(std::isfinite(max_frequency) && max_frequency >= min_frequency))
    return "--max-frequency (max_frequency) = " + fmt(max_frequency) + ": must be >= min_frequency = " + fmt(min_frequency) + " Hz";
  if (!positive(min_duration)) return "--min-duration (min_duration): must be a finite number > 0 s";
  if (!(std::isfinite(max_duration) && max_duration >= min_duration && max_duration <= 3600))
    return "--max-duration (max_duration) = " + fmt(max_duration) + ": must lie in [min_duration, 3600] s";
  if (!positive(min_sample_rate)) return "--min-sample-rate (min_sample_rate): must be a finite number > 0 Hz";
  if (!(std::isfinite(max_sample_rate) && max_sample_rate >= min_sample_rate))
    return "--max-sample-rate (max_sample_rate) = " + fmt(max_sample_rate) + ": must be >= min_sample_rate";
  if (!(max_frequency < 0.1 * min_sample_rate))
    return "--max-frequency (max_frequency) = " + fmt(max_frequency) + ": must stay below min_sample_rate / 10 = " +
           fmt(0.1 * min_sample_rate) + " Hz (ten samples per period of the fastest input)";
  if (!(std::isfinite(max_samples) && max_samples >= 50 && max_samples >= min_duration * min_sample_rate))
    return "--max-samples (max_samples) = " + fmt(max_samples) + ": must be >= 50 and >= min_duration x min_sample_rate";
  if (auto e = work_limit_message("--max-samples (max_samples)", max_samples, kMaxDesignSamples, 112); !e.empty()) return e;
  if (!positive(force_noise)) return "--load-cell-noise (load_cell_noise) = " + fmt(force_noise) + ": must be a finite number > 0 N (the load cell's noise)";
  return {};
}

std::string BenchDesignOptions::validate() const {
  if (auto e = limits.validate(); !e.empty()) return e;
  if (swarm < 4 || swarm > 1000) return "--swarm (swarm): must lie in [4, 1000]";
  if (iterations < 1 || iterations > 1000) return "--iterations (iterations): must lie in [1, 1000]";
  return threads_rule(threads);
}

BenchInformation bench_information(const ActuatorParams& a, const SyntheticBenchOptions& b, double force_noise) {
  using J4 = ceres::Jet<double, 4>;
  BenchInformation out;
  const BenchRecord rec = b.sampled();
  const std::size_t n = rec.t.size();
  ActuatorInputGrid g;
  try {
    g = make_actuator_input_grid(rec.t, rec.u, rec.v, 2.5e-4, actuator_stiffness_per_m(force_params_of(a)),
                                 a.alpha * a.leakage, kMaxFitSubsteps);
  } catch (const std::length_error&) {
    return out;
  }
  ActuatorForceParams<J4> p{exp(J4(std::log(a.alpha), 0)), exp(J4(std::log(a.leakage), 1)),
                            exp(J4(std::log(a.orifice_coefficient()), 2)), a.supply_pressure, a.piston_area, a.fluid_density};
  std::vector<J4> f(n);
  simulate_actuator_force(p, g, 0, n - 1, J4(0.0, 3), f.data());
  Eigen::Matrix4d info = Eigen::Matrix4d::Zero();
  for (const J4& x : f) {
    if (!std::isfinite(x.a) || !x.v.allFinite()) return out;
    out.peak_force = std::max(out.peak_force, std::abs(x.a));
    info.noalias() += x.v * x.v.transpose();
  }
  info /= force_noise * force_noise;
  const Eigen::Matrix3d schur = info.topLeftCorner<3, 3>() -
                                info.topRightCorner<3, 1>() * info.bottomRightCorner<1, 1>().inverse() * info.bottomLeftCorner<1, 3>();
  Eigen::LLT<Eigen::Matrix3d> llt(schur);
  if (llt.info() != Eigen::Success || !(info(3, 3) > 0)) return out;
  out.log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  const Eigen::Matrix3d cov = llt.solve(Eigen::Matrix3d::Identity());
  const double nominal[3] = {a.alpha, a.leakage, a.orifice_coefficient()};
  for (int j = 0; j < 3; ++j) out.expected_std_error[static_cast<std::size_t>(j)] = nominal[j] * std::sqrt(cov(j, j));
  out.ok = std::isfinite(out.log_det);
  return out;
}

namespace {

/// x = log10 A, log10 f_lo, log10 f_hi, log10 S, log10 f_p, T, rate.
class BenchDesignProblem final : public Problem {
 public:
  BenchDesignProblem(const ActuatorParams& a, const BenchLimits& l) : a_(a), l_(l) {}
  std::size_t dimension() const override { return 7; }
  std::vector<double> lower_bounds() const override {
    return {-8.0, std::log10(l_.min_frequency), std::log10(l_.min_frequency), -6.0, std::log10(l_.min_frequency),
            l_.min_duration, l_.min_sample_rate};
  }
  std::vector<double> upper_bounds() const override {
    return {std::log10(l_.max_valve_opening), std::log10(l_.max_frequency), std::log10(l_.max_frequency),
            std::log10(l_.max_stroke), std::log10(l_.max_frequency), l_.max_duration, l_.max_sample_rate};
  }
  std::size_t constraint_count() const override { return 5; }
  std::vector<std::string> variable_names() const override {
    return {"log10_command_amplitude", "log10_chirp_low", "log10_chirp_high", "log10_stroke", "log10_piston_frequency",
            "record", "sample_rate"};
  }
  SyntheticBenchOptions bench_of(const std::vector<double>& x) const {
    SyntheticBenchOptions b;
    b.command_amplitude = std::pow(10.0, x[0]);
    b.chirp_low = std::pow(10.0, x[1]);
    b.chirp_high = std::pow(10.0, x[2]);
    b.stroke = std::pow(10.0, x[3]);
    b.piston_frequency = std::pow(10.0, x[4]);
    b.duration = x[5];
    b.sample_rate = x[6];
    b.force_noise = l_.force_noise;
    return b;
  }
  Evaluation evaluate(const std::vector<double>& x) const override {
    const SyntheticBenchOptions b = bench_of(x);
    Evaluation e;
    e.constraints = {x[1] - x[2], b.peak_velocity() / l_.max_piston_velocity - 1.0,
                     b.duration * b.sample_rate / l_.max_samples - 1.0, 0.0, 0.0};
    if (e.constraints[0] > 0 || e.constraints[1] > 0 || e.constraints[2] > 0) {
      e.constraints[3] = e.constraints[4] = 1.0;  // not simulated: loses to any point that meets the cheap limits
      e.objective = 0.0;
      return e;
    }
    const BenchInformation info = bench_information(a_, b, l_.force_noise);
    if (!info.ok) {
      e.ok = false;
      e.status = "information not positive definite";
      e.objective = 1e30;
      e.constraints[3] = e.constraints[4] = 1.0;
      return e;
    }
    e.constraints[3] = info.peak_force / l_.max_force - 1.0;
    e.constraints[4] = info.peak_force / a_.piston_area / l_.max_load_pressure - 1.0;
    e.objective = -info.log_det;
    return e;
  }

 private:
  ActuatorParams a_;
  BenchLimits l_;
};

}  // namespace

BenchDesign design_bench(const ActuatorParams& nominal, const BenchDesignOptions& o) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = nominal.validate(); !e.empty()) throw ConfigError(e);
  const BenchDesignProblem prob(nominal, o.limits);
  PsoOptions po;
  po.swarm = o.swarm;
  po.iterations = o.iterations;
  po.seed = o.seed;
  const BatchEvaluator eval(o.threads);
  const OptimizationResult best = pso_optimize(prob, po, eval);
  BenchDesign d;
  d.evaluations = static_cast<long>(best.evaluations);
  d.nominal = {nominal.alpha, nominal.leakage, nominal.orifice_coefficient()};
  // A readable test: rate down to a whole Hz, duration down to 10 ms (both
  // keep the sample budget), amplitudes and frequencies to 3 digits.
  std::vector<double> x = best.x;
  SyntheticBenchOptions b = prob.bench_of(x);
  auto digits3 = [](double v) {  // down to 3 significant digits, printed without binary noise
    const double e = std::pow(10.0, std::floor(std::log10(v)) - 2);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", std::floor(v / e + 1e-9) * e);
    return std::strtod(text, nullptr);
  };
  b.sample_rate = std::floor(b.sample_rate);
  b.duration = std::floor(b.duration * 100.0) / 100.0;
  b.command_amplitude = digits3(b.command_amplitude);
  b.stroke = digits3(b.stroke);
  b.chirp_low = digits3(b.chirp_low);
  b.chirp_high = std::max(b.chirp_low, digits3(b.chirp_high));
  b.piston_frequency = digits3(b.piston_frequency);
  d.bench = b;
  const BenchInformation info = bench_information(nominal, b, o.limits.force_noise);
  d.feasible = info.ok && info.peak_force <= o.limits.max_force &&
               info.peak_force / nominal.piston_area <= o.limits.max_load_pressure &&
               b.peak_velocity() <= o.limits.max_piston_velocity &&
               b.duration * b.sample_rate <= o.limits.max_samples;
  d.log_det_information = info.log_det;
  d.expected_std_error = info.expected_std_error;
  d.peak_force = info.peak_force;
  d.peak_load_pressure = info.peak_force / nominal.piston_area;
  if (d.feasible) {
    d.status = "ok";
  } else {
    // What the best excitation found still breaks, so the user knows which limit to relax.
    std::string broken;
    auto add = [&](bool bad, const std::string& what) {
      if (bad) broken += (broken.empty() ? "" : "; ") + what;
    };
    char buf[160];
    std::snprintf(buf, sizeof buf, "peak force %.4g N > max_force %.4g N", info.peak_force, o.limits.max_force);
    add(info.ok && info.peak_force > o.limits.max_force, buf);
    std::snprintf(buf, sizeof buf, "peak load pressure %.4g Pa > max_load_pressure %.4g Pa", d.peak_load_pressure,
                  o.limits.max_load_pressure);
    add(info.ok && d.peak_load_pressure > o.limits.max_load_pressure, buf);
    add(b.peak_velocity() > o.limits.max_piston_velocity, "piston speed above max_piston_velocity");
    add(b.duration * b.sample_rate > o.limits.max_samples, "samples above max_samples");
    add(!info.ok, "the information is not positive definite (the excitation does not identify all three)");
    d.status = "no excitation within the limits identifies the parameters; the best found: " + broken +
               " (relax that limit)";
  }
  return d;
}

}  // namespace raisc
