#include "studies/workflow/fit_workflow.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/config/allowed_keys.hpp"
#include "core/config/config_error.hpp"
#include "core/config/option_section.hpp"
#include "core/config/yaml_input.hpp"
#include "core/io/csv_row.hpp"
#include "core/scenario/yaml_config.hpp"

namespace raisc {

void describe_bench(SyntheticBenchOptions& b, FieldRegistry& r) {
  r.number("record", b.duration, "s", "bench record length");
  r.number("sample_rate", b.sample_rate, "Hz", "bench sample rate");
  r.number("command_amplitude", b.command_amplitude, "m", "valve chirp amplitude A");
  r.number("chirp_low", b.chirp_low, "Hz", "valve chirp start frequency");
  r.number("chirp_high", b.chirp_high, "Hz", "valve chirp end frequency");
  r.number("stroke", b.stroke, "m", "piston sine amplitude S");
  r.number("piston_frequency", b.piston_frequency, "Hz", "piston sine frequency");
  r.number("noise", b.noise, "-", "force noise std as a fraction of the force range");
  r.number("force_noise", b.force_noise, "N", "absolute force noise std (in quadrature with noise)");
  r.integer("glitches", b.glitches, "-", "force sensor spikes at random samples");
  r.number("glitch_size", b.glitch_size, "-", "spike height as a fraction of the force range");
  r.seed("bench_seed", b.seed, "seed of the noise and the glitches");
}

void describe_bench_limits(BenchLimits& l, FieldRegistry& r) {
  r.number("max_valve_opening", l.max_valve_opening, "m", "largest valve command amplitude");
  r.number("max_stroke", l.max_stroke, "m", "largest piston amplitude");
  r.number("max_piston_velocity", l.max_piston_velocity, "m/s", "piston speed limit");
  r.number("max_force", l.max_force, "N", "load cell / frame force limit");
  r.number("max_load_pressure", l.max_load_pressure, "Pa", "largest load pressure abs(F) / A_p (relief valve)");
  r.number("min_frequency", l.min_frequency, "Hz", "lowest drive frequency (chirp and piston)");
  r.number("max_frequency", l.max_frequency, "Hz", "highest drive frequency (chirp and piston)");
  r.number("min_duration", l.min_duration, "s", "shortest record");
  r.number("max_duration", l.max_duration, "s", "longest record");
  r.number("min_sample_rate", l.min_sample_rate, "Hz", "lowest acquisition rate");
  r.number("max_sample_rate", l.max_sample_rate, "Hz", "highest acquisition rate");
  r.number("max_samples", l.max_samples, "-", "the acquisition's sample budget (duration x rate)");
  r.number("load_cell_noise", l.force_noise, "N", "load cell noise std the expected errors assume");
}

void describe_fit_method(ActuatorFitOptions& o, FieldRegistry& r) {
  r.number("huber_scale", o.huber_scale, "N", "Huber loss scale (0: least squares)");
  r.integer("segments", o.segments, "-", "multiple shooting segments (1: single shooting)");
  r.number("max_step", o.max_step, "s", "largest RK4 sub-step of the fit's model");
  r.number("weak_threshold", o.weak_threshold, "-", "std of a log-parameter combination above which it is weak");
}

void describe_fitted(std::vector<std::string>& fit, FieldRegistry& r) {
  r.list("fit", fit, "actuator parameters to fit", {"alpha", "C_tp", "Cd_w"});
}

void describe_initial_factor(double& factor, FieldRegistry& r) {
  r.number("initial_factor", factor, "-", "start = truth x factor (alpha, Cd_w) and truth / factor (C_tp)");
}

void FitStageOptions::describe(FieldRegistry& r) {
  describe_bench(bench, r);
  describe_fitted(fit, r);
  describe_initial_factor(initial_factor, r);
  r.number("truth_factor", truth_factor, "-",
           "the record's true actuator = the stage's x factor (alpha, Cd_w) and / factor (C_tp)");
  describe_fit_method(method, r);
  r.flag("design", design, "design the bench test first (raisc design-bench) and generate that one");
  describe_bench_limits(design_options.limits, r);
  r.integer("design_swarm", design_options.swarm, "-", "PSO particles of the design");
  r.integer("design_iterations", design_options.iterations, "-", "PSO iterations of the design");
}

std::string FitStageOptions::validate() const {
  if (auto e = bench.validate(); !e.empty()) return e;
  if (!(std::isfinite(initial_factor) && initial_factor > 0 && initial_factor <= 1e3))
    return "initial_factor: must lie in (0, 1000] (start = truth x factor)";
  if (!(std::isfinite(truth_factor) && truth_factor >= 0.1 && truth_factor <= 10))
    return "truth_factor: must lie in [0.1, 10] (the record's actuator = the stage's x factor)";
  if (design)
    if (auto e = design_options.validate(); !e.empty()) return e;
  ActuatorFitOptions fo = method;
  fo.fit = fit;
  return fo.validate();
}

ActuatorFitOptions FitStageOptions::fit_options(const ActuatorParams& nominal) const {
  ActuatorFitOptions fo = method;
  fo.fit = fit;
  fo.initial = scaled_start(nominal, initial_factor);
  return fo;
}

FittedActuator fit_actuator_record(const BenchRecord& record, const ActuatorFitOptions& o, const std::string& source,
                                   std::optional<ActuatorParams> truth, ExpectedErrors expected) {
  FittedActuator f;
  f.source = source;
  f.samples = record.t.size();
  f.force_source = record.force_source;
  f.result = fit_actuator(record, o);
  f.truth = truth;
  f.expected = std::move(expected);
  return f;
}

std::string actuator_section_text(const ActuatorParams& a) {
  ScenarioConfig cfg;
  cfg.actuator = a;
  YAML::Node only;
  only["actuator"] = resolved_yaml(cfg)["actuator"];
  YAML::Emitter em;
  em.SetDoublePrecision(12);
  em << only;
  return std::string(em.c_str()) + "\n";
}

std::string fit_summary(const FittedActuator& f) {
  const ActuatorFitResult& r = f.result;
  std::ostringstream head;
  head << std::setprecision(10) << "# fitted by raisc from " << f.source << " (" << f.samples << " samples, "
       << f.force_source << ")\n# status " << to_string(r.status) << ", termination " << r.termination << ", cost "
       << r.final_cost << ", residual RMS " << r.residual_rms << " N, explained " << std::setprecision(6)
       << 100.0 * r.explained << " %\n# " << r.segment_forces.size() << " shooting segment(s), " << r.substeps
       << " RK4 sub-steps, " << r.valve_zero_crossings << " valve zero crossings located, " << r.pressure_sign_changes
       << " sign changes of dp, " << r.outliers.size() << " outlier(s) (Huber weight < 0.1)";
  if (r.segment_forces.size() > 1) head << ", largest continuity gap " << r.max_continuity_gap << " N";
  head << "\n" << std::setprecision(10);
  for (const auto& p : r.parameters) {
    head << "# " << p.name << " = " << p.value;
    if (p.has_std_error) head << " +- " << p.std_error;
    if (p.weak) head << " (weak)";
    head << "\n";
  }
  for (const auto& w : r.weak_directions)
    head << "# weak direction: " << w.text << " (std " << w.log_std << " in log units, singular value "
         << w.relative_singular_value << " of the largest)\n";
  return head.str();
}

void add_fit_files(AtomicFileSet& files, const FitFiles& paths, const FittedActuator& f) {
  const ActuatorFitResult& r = f.result;
  if (!paths.report.empty()) {
    std::ostringstream rep;
    rep << "parameter,initial,fitted,std_error,expected_std_error,true,relative_error,status\n";
    for (const auto& p : r.parameters) {
      CsvRow row(10);
      row << p.name << p.initial;
      if (p.value > 0) row << p.value;  // 0: the fit stopped before it had a value
      else row.blank();
      if (p.has_std_error) row << p.std_error;
      else row.blank();
      bool have_expected = false;
      for (const auto& [name, e] : f.expected)
        if (name == p.name) row << e, have_expected = true;
      if (!have_expected) row.blank();
      if (f.truth && p.value > 0) {
        const double tv = fitted_value(*f.truth, p.name);
        row << tv << (p.value - tv) / tv;
      } else {
        row.blank().blank();
      }
      row << (usable(r.status) ? (p.weak ? "weak" : "ok") : to_string(r.status));
      rep << row.str() << '\n';
    }
    files.add(paths.report, rep.str());
  }
  if (!paths.outliers.empty()) {
    std::ostringstream out;
    out << "sample,time_s,measured_N,simulated_N,weight\n";
    for (const auto& o : r.outliers) {
      CsvRow row(12);
      row << static_cast<double>(o.sample) << o.time << o.measured << o.simulated << o.weight;
      out << row.str() << '\n';
    }
    files.add(paths.outliers, out.str());
  }
  if (!paths.actuator.empty() && usable(r.status)) {
    std::string weak;
    for (const auto& p : r.parameters)
      if (p.weak) weak += (weak.empty() ? "" : ", ") + p.name;
    files.add(paths.actuator, fit_summary(f) + actuator_section_text(r.fitted) +
                                  (weak.empty() ? "" : "# not determined by the record: their values are the fit's start\nweak: [" + weak + "]\n"));
  }
}

std::string design_text(const BenchDesign& d, const BenchLimits& limits) {
  YAML::Emitter em;
  em.SetDoublePrecision(12);
  em << YAML::BeginMap << YAML::Key << "bench" << YAML::Value << YAML::BeginMap;
  SyntheticBenchOptions b = d.bench;
  FieldRegistry reg;
  describe_bench(b, reg);
  for (const auto& f : reg.fields()) em << YAML::Key << f.path << YAML::Value << f.get();
  em << YAML::EndMap << YAML::Key << "expected" << YAML::Value << YAML::BeginMap;
  for (std::size_t j = 0; j < 3; ++j)
    em << YAML::Key << d.names[j] << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "nominal" << YAML::Value
       << d.nominal[j] << YAML::Key << "std_error" << YAML::Value << d.expected_std_error[j] << YAML::Key << "relative"
       << YAML::Value << d.expected_std_error[j] / d.nominal[j] << YAML::EndMap;
  em << YAML::Key << "log_det_information" << YAML::Value << d.log_det_information << YAML::Key << "peak_force_N"
     << YAML::Value << d.peak_force << YAML::Key << "peak_load_pressure_Pa" << YAML::Value << d.peak_load_pressure
     << YAML::Key << "evaluations" << YAML::Value << d.evaluations << YAML::EndMap;
  em << YAML::Key << "limits" << YAML::Value << YAML::BeginMap;
  BenchLimits l = limits;
  FieldRegistry lreg;
  describe_bench_limits(l, lreg);
  for (const auto& f : lreg.fields()) em << YAML::Key << f.path << YAML::Value << f.get();
  em << YAML::EndMap << YAML::EndMap;
  return "# raisc design-bench: the D-optimal bench test for alpha, C_tp, Cd_w within the limits below;\n"
         "# raisc bench-data --design FILE generates it, raisc fit-actuator --design FILE reports the expected errors\n" +
         std::string(em.c_str()) + "\n";
}

DesignFile read_design_file(const std::string& path) {
  const YAML::Node root = load_yaml_input(path);
  if (!root.IsMap()) yaml_fail(root, path, "a design file is a mapping with bench:, expected:, limits: (raisc design-bench)");
  check_allowed_keys(root, path, "", {"bench", "expected", "limits"});
  if (!root["bench"]) yaml_fail(root, path, "missing bench: (the excitation raisc design-bench proposes)");
  DesignFile d;
  FieldRegistry reg;
  describe_bench(d.bench, reg);
  read_option_section(root["bench"], path, "bench", reg, [&] { return d.bench.validate(); });
  if (const YAML::Node e = root["expected"]) {
    if (!e.IsMap()) yaml_fail(e, path, "expected: must be a mapping");
    check_allowed_keys(e, path, "expected.", {"alpha", "C_tp", "Cd_w", "log_det_information", "peak_force_N",
                                               "peak_load_pressure_Pa", "evaluations"});
    for (const char* name : {"alpha", "C_tp", "Cd_w"}) {
      const YAML::Node p = e[name];
      if (!p) continue;
      if (!p.IsMap()) yaml_fail(p, path, std::string("expected.") + name + ": must be a mapping with std_error");
      check_allowed_keys(p, path, std::string("expected.") + name + ".", {"nominal", "std_error", "relative"});
      const std::string key = std::string("expected.") + name + ".std_error";
      if (!p["std_error"]) yaml_fail(p, path, key + ": missing");
      const double se = yaml_as<double>(p["std_error"], path, key, "a number");
      if (!(std::isfinite(se) && se >= 0)) yaml_fail(p["std_error"], path, key + ": must be a finite number >= 0");
      d.expected.emplace_back(name, se);
    }
  }
  return d;
}

std::string design_summary(const BenchDesign& d) {
  std::ostringstream os;
  if (!d.feasible) return "raisc: design: " + d.status + " (" + std::to_string(d.evaluations) + " evaluations)\n";
  const SyntheticBenchOptions& b = d.bench;
  os << std::setprecision(4) << "raisc: design " << d.status << " (" << d.evaluations << " evaluations): " << b.duration
     << " s at " << b.sample_rate << " Hz; valve chirp " << b.command_amplitude << " m, " << b.chirp_low << " -> "
     << b.chirp_high << " Hz; piston " << b.stroke << " m at " << b.piston_frequency << " Hz (peak "
     << b.peak_velocity() << " m/s); peak force " << d.peak_force << " N, load pressure " << d.peak_load_pressure
     << " Pa\n";
  for (std::size_t j = 0; j < 3; ++j)
    os << "raisc:   expected " << d.names[j] << " = " << d.nominal[j] << " +- " << d.expected_std_error[j] << " ("
       << 100.0 * d.expected_std_error[j] / d.nominal[j] << " %)\n";
  return os.str();
}

}  // namespace raisc
