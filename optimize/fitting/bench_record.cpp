#include "optimize/fitting/bench_record.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/model/actuator_force_model.hpp"
#include "core/random/rng.hpp"

namespace raisc {

void check_bench_record(const BenchRecord& r, const ActuatorParams& actuator, const std::string& source,
                        const SamplePlace& where, const std::vector<double>& measured) {
  const std::size_t n = r.t.size();
  if (r.u.size() != n || r.v.size() != n || r.f.size() != n || measured.size() != n)
    throw ConfigError(source + ": the record's columns differ in length (time " + std::to_string(n) + ", valve " +
                      std::to_string(r.u.size()) + ", velocity " + std::to_string(r.v.size()) + ", force " +
                      std::to_string(r.f.size()) + ")");
  const std::pair<const std::vector<double>*, const char*> columns[] = {
      {&r.t, "time_s"}, {&r.u, "valve_command_m"}, {&r.v, "piston_velocity_m_s"}, {&measured, r.force_source.c_str()}};
  for (const auto& [c, name] : columns)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite((*c)[i])) {
        std::ostringstream os;
        os << where(i, name) << " = " << (*c)[i] << ": must be a finite number";
        throw ConfigError(os.str());
      }
  // A record, not a spike: isolated glitches beyond the bound are the robust
  // loss's (and the outlier report's); more than 1 % of the samples beyond
  // it is a record in the wrong unit or of another actuator.
  const double piston_area = actuator.piston_area;
  const double fmax = kMaxLoadPressureFactor * actuator.supply_pressure * piston_area;
  std::size_t beyond = 0, first_beyond = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(r.f[i]) > fmax && beyond++ == 0) first_beyond = i;
  if (beyond > std::max<std::size_t>(1, n / 100)) {
    const std::size_t i = first_beyond;
    std::ostringstream os;
    os << where(i, r.force_source) << " = " << measured[i] << " at time_s " << r.t[i] << " (and " << beyond - 1
       << " more of " << n << " samples): a force of " << r.f[i]
       << " N is beyond anything the actuator model produces: |F| <= " << kMaxLoadPressureFactor
       << " P_s A_p = " << fmax << " N (P_s = " << actuator.supply_pressure << " Pa, A_p = " << piston_area
       << " m^2); check the column's unit (N, Pa) or give the bench's actuator with --fix P_s=...,A_p=...";
    throw ConfigError(os.str());
  }
  if (n < kMinBenchSamples)
    throw ConfigError(source + ": " + std::to_string(n) + " samples: a fit needs at least " + std::to_string(kMinBenchSamples));

  for (std::size_t i = 1; i < n; ++i)
    if (!(r.t[i] > r.t[i - 1]))
      throw ConfigError(where(i, "time_s") + " " + std::to_string(r.t[i]) + " after " + std::to_string(r.t[i - 1]) +
                        ": time must be strictly increasing");
}

BenchRecord read_bench_csv(const std::string& path, const ActuatorParams& actuator) {
  const double piston_area = actuator.piston_area;
  const NumericCsv csv = read_numeric_csv(path);
  if (csv.header.empty())
    throw ConfigError(path + ": needs a header line (time_s, valve_command_m, piston_velocity_m_s, force_N or "
                             "load_pressure_Pa)");
  BenchRecord r;
  const std::size_t it = csv.column("time_s"), iu = csv.column("valve_command_m"),
                    iv = csv.column("piston_velocity_m_s");
  std::size_t iforce = csv.header.size();
  for (std::size_t i = 0; i < csv.header.size(); ++i)
    if (csv.header[i] == "force_N") iforce = i;
  if (iforce == csv.header.size()) {
    for (std::size_t i = 0; i < csv.header.size(); ++i)
      if (csv.header[i] == "load_pressure_Pa") iforce = i;
    if (iforce == csv.header.size())
      throw ConfigError(path + ": missing the measured output: a column force_N or load_pressure_Pa");
    r.force_source = "load_pressure_Pa";
  }
  for (std::size_t i = 0; i < csv.header.size(); ++i)
    if (i != it && i != iu && i != iv && i != iforce) r.ignored_columns.push_back(csv.header[i]);
  r.t = csv.columns[it];
  r.u = csv.columns[iu];
  r.v = csv.columns[iv];
  r.f = csv.columns[iforce];
  if (r.force_source == "load_pressure_Pa")
    for (auto& x : r.f) x *= piston_area;
  check_bench_record(r, actuator, path, [&](std::size_t i, const std::string& column) {
    const std::size_t col = csv.column(column);
    return path + ":" + std::to_string(csv.line_of_row[i]) + ":" + std::to_string(col + 1) + ": " + column;
  }, csv.columns[iforce]);
  return r;
}

std::string bench_csv_text(const BenchRecord& r) {
  std::ostringstream os;
  os << "time_s,valve_command_m,piston_velocity_m_s,force_N\n" << std::setprecision(17);
  for (std::size_t i = 0; i < r.t.size(); ++i) os << r.t[i] << ',' << r.u[i] << ',' << r.v[i] << ',' << r.f[i] << '\n';
  return os.str();
}

std::string SyntheticBenchOptions::validate() const {
  using rules::fmt;
  if (!(std::isfinite(duration) && duration > 0)) return "--record (record) = " + fmt(duration) + ": must be a finite number > 0 s";
  if (!(std::isfinite(sample_rate) && sample_rate > 0))
    return "--sample-rate = " + fmt(sample_rate) + ": must be a finite number > 0 Hz";
  if (!(std::isfinite(command_amplitude) && command_amplitude >= 0))
    return "--command-amplitude = " + fmt(command_amplitude) + ": must be a finite number >= 0 m";
  const double nyquist = 0.5 * sample_rate;
  if (!(std::isfinite(chirp_low) && chirp_low > 0))
    return "--chirp-low = " + fmt(chirp_low) + ": must be a finite number > 0 Hz";
  if (!(std::isfinite(chirp_high) && chirp_high >= chirp_low && chirp_high < nyquist))
    return "--chirp-high = " + fmt(chirp_high) + ": must lie in [chirp_low, sample_rate / 2) = [" + fmt(chirp_low) + ", " +
           fmt(nyquist) + ") Hz";
  if (!(std::isfinite(stroke) && stroke >= 0)) return "--stroke = " + fmt(stroke) + ": must be a finite number >= 0 m";
  if (!(std::isfinite(piston_frequency) && piston_frequency > 0 && piston_frequency < nyquist))
    return "--piston-frequency = " + fmt(piston_frequency) + ": must lie in (0, sample_rate / 2) = (0, " + fmt(nyquist) + ") Hz";
  if (!(noise >= 0 && noise <= 1)) return "--noise (noise) = " + fmt(noise) + ": must lie in [0, 1]";
  if (!(std::isfinite(force_noise) && force_noise >= 0))
    return "--force-noise = " + fmt(force_noise) + ": must be a finite number >= 0 N";
  if (!(std::isfinite(glitch_size) && glitch_size >= 0 && glitch_size <= 100))
    return "--glitch-size = " + fmt(glitch_size) + ": must lie in [0, 100] (a fraction of the force range)";
  const double samples = duration * sample_rate + 1;
  if (samples < 50)
    return "--record x --sample-rate = " + fmt(samples) + " samples: the fit needs at least 50";
  if (auto e = work_limit_message("bench samples (--record x --sample-rate)", samples, kMaxBenchSamples, 112); !e.empty())
    return e;
  if (glitches < 0 || static_cast<double>(glitches) > 0.5 * samples)
    return "--glitches = " + std::to_string(glitches) + ": must lie in [0, samples / 2] = [0, " + fmt(std::floor(0.5 * samples)) + "]";
  return {};
}

double SyntheticBenchOptions::peak_velocity() const { return 2.0 * std::numbers::pi * piston_frequency * stroke; }

void SyntheticBenchOptions::inputs_at(double t, double& u, double& v) const {
  const double two_pi = 2.0 * std::numbers::pi;
  u = command_amplitude * std::sin(two_pi * (chirp_low * t + (chirp_high - chirp_low) * t * t / (2.0 * duration)));
  v = two_pi * piston_frequency * stroke * std::cos(two_pi * piston_frequency * t);
}

BenchRecord SyntheticBenchOptions::sampled() const {
  BenchRecord r;
  const std::size_t n = static_cast<std::size_t>(std::llround(duration * sample_rate)) + 1;
  r.t.resize(n);
  r.u.resize(n);
  r.v.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    r.t[i] = static_cast<double>(i) / sample_rate;
    inputs_at(r.t[i], r.u[i], r.v[i]);
  }
  return r;
}

BenchRecord make_synthetic_bench(const ActuatorParams& a, const SyntheticBenchOptions& o) {
  namespace odeint = boost::numeric::odeint;
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = a.validate(); !e.empty()) throw ConfigError(e);
  Rng rng(derive_seed(o.seed, "bench"));  // the excitation is the design's; the seed draws the noise and the glitches
  BenchRecord r = o.sampled();
  const std::size_t n = r.t.size();
  ActuatorForceParams<double> p = force_params_of(a);
  p.root_width = 0.0;  // the exact root: the fit's smoothing is part of what is tested
  using State = std::array<double, 1>;
  auto rhs = [&](const State& x, State& dxdt, double t) {
    double u, v;
    o.inputs_at(t, u, v);
    dxdt[0] = actuator_force_rate(p, x[0], u, v);
  };
  State x{0.0};
  r.f.reserve(n);
  auto stepper = odeint::make_dense_output(1e-8, 1e-11, odeint::runge_kutta_dopri5<State>());
  odeint::integrate_times(stepper, rhs, x, r.t.begin(), r.t.end(), 0.1 / o.sample_rate,
                          [&](const State& s, double) { r.f.push_back(s[0]); });
  if (r.f.size() != n) throw std::runtime_error("bench generator: the reference solution stopped early");
  const auto [lo, hi] = std::minmax_element(r.f.begin(), r.f.end());
  const double range = *hi - *lo;
  const double sd = std::hypot(o.noise * range, o.force_noise);
  if (sd > 0)
    for (auto& f : r.f) f += sd * rng.normal();
  // Glitches: distinct samples (after the first), each +- glitch_size x range.
  std::vector<char> hit(n, 0);
  while (r.glitch_samples.size() < static_cast<std::size_t>(o.glitches)) {
    const std::size_t i = 1 + static_cast<std::size_t>(rng.uniform() * static_cast<double>(n - 1));
    if (i >= n || hit[i]) continue;
    hit[i] = 1;
    r.glitch_samples.push_back(i);
    r.f[i] += (rng.uniform() < 0.5 ? -1.0 : 1.0) * o.glitch_size * range;
  }
  std::sort(r.glitch_samples.begin(), r.glitch_samples.end());
  // Inside every option's own range the excitation can still overflow (a
  // stroke of 1e308 m): a record that is not finite is refused, never written.
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(r.u[i]) && std::isfinite(r.v[i]) && std::isfinite(r.f[i]))) {
      std::ostringstream os;
      os << "the bench record is not finite at t = " << r.t[i] << " s (valve " << r.u[i] << " m, velocity " << r.v[i]
         << " m/s, force " << r.f[i] << " N): --stroke = " << o.stroke << " m at --piston-frequency = " << o.piston_frequency
         << " Hz and --command-amplitude = " << o.command_amplitude << " m are beyond what the model can follow";
      throw ConfigError(os.str());
    }
  return r;
}

}  // namespace raisc
