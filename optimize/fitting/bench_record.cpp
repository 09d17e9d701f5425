#include "optimize/fitting/bench_record.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/model/actuator_force_model.hpp"
#include "core/random/rng.hpp"

namespace raisc {

BenchRecord read_bench_csv(const std::string& path, double piston_area) {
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
  if (r.t.size() < 50)
    throw ConfigError(path + ": " + std::to_string(r.t.size()) + " samples: a fit needs at least 50");
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (!(r.t[i] > r.t[i - 1]))
      throw ConfigError(path + ":" + std::to_string(csv.line_of_row[i]) + ": time_s " + std::to_string(r.t[i]) +
                        " after " + std::to_string(r.t[i - 1]) + ": time must be strictly increasing");
  return r;
}

std::string bench_csv_text(const BenchRecord& r) {
  std::ostringstream os;
  os << "time_s,valve_command_m,piston_velocity_m_s,force_N\n" << std::setprecision(17);
  for (std::size_t i = 0; i < r.t.size(); ++i) os << r.t[i] << ',' << r.u[i] << ',' << r.v[i] << ',' << r.f[i] << '\n';
  return os.str();
}

void write_bench_csv(const std::string& path, const BenchRecord& r) {
  const std::string text = bench_csv_text(r);
  write_file_atomically(path, [&](std::ostream& os) { os << text; });
}

std::string SyntheticBenchOptions::validate() const {
  using rules::fmt;
  if (!(std::isfinite(duration) && duration > 0)) return "--record (record) = " + fmt(duration) + ": must be a finite number > 0 s";
  if (!(std::isfinite(sample_rate) && sample_rate > 0))
    return "--sample-rate = " + fmt(sample_rate) + ": must be a finite number > 0 Hz";
  if (!(std::isfinite(command_amplitude) && command_amplitude >= 0))
    return "--command-amplitude = " + fmt(command_amplitude) + ": must be a finite number >= 0 m";
  if (!(std::isfinite(velocity_amplitude) && velocity_amplitude >= 0))
    return "--velocity-amplitude = " + fmt(velocity_amplitude) + ": must be a finite number >= 0 m/s";
  if (!(noise >= 0 && noise <= 1)) return "--noise (noise) = " + fmt(noise) + ": must lie in [0, 1]";
  const double samples = duration * sample_rate + 1;
  if (samples < 50)
    return "--record x --sample-rate = " + fmt(samples) + " samples: the fit needs at least 50";
  return work_limit_message("bench samples (--record x --sample-rate)", samples, kMaxBenchSamples, 112);
}

BenchRecord make_synthetic_bench(const ActuatorParams& a, const SyntheticBenchOptions& o) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = a.validate(); !e.empty()) throw ConfigError(e);
  Rng rng(derive_seed(o.seed, "bench"));
  const double two_pi = 2.0 * std::numbers::pi;
  // Multisines: incommensurate frequencies, random phases.
  const double fu[] = {0.7, 1.9, 4.3, 9.7, 17.3}, fv[] = {0.9, 2.6, 6.1, 13.1};
  double pu[5], pv[4];
  for (double& p : pu) p = two_pi * rng.uniform();
  for (double& p : pv) p = two_pi * rng.uniform();
  BenchRecord r;
  const std::size_t n = static_cast<std::size_t>(std::llround(o.duration * o.sample_rate)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / o.sample_rate;
    double u = 0, v = 0;
    for (int k = 0; k < 5; ++k) u += std::sin(two_pi * fu[k] * t + pu[k]) / 5.0;
    for (int k = 0; k < 4; ++k) v += std::sin(two_pi * fv[k] * t + pv[k]) / 4.0;
    r.t.push_back(t);
    r.u.push_back(o.command_amplitude * u);
    r.v.push_back(o.velocity_amplitude * v);
  }
  const ActuatorForceParams<double> p{a.alpha, a.leakage, a.orifice_coefficient(),
                                      a.supply_pressure, a.piston_area, a.fluid_density};
  simulate_actuator_force(p, r.t, r.u, r.v, 0.0, r.f);
  const auto [lo, hi] = std::minmax_element(r.f.begin(), r.f.end());
  const double sd = o.noise * (*hi - *lo);
  if (sd > 0)
    for (auto& f : r.f) f += sd * rng.normal();
  return r;
}

}  // namespace raisc
