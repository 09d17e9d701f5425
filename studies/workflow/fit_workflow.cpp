#include "studies/workflow/fit_workflow.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/io/csv_row.hpp"
#include "core/scenario/yaml_config.hpp"

namespace raisc {

void describe_bench(SyntheticBenchOptions& b, FieldRegistry& r) {
  r.number("record", b.duration, "s", "bench record length");
  r.number("sample_rate", b.sample_rate, "Hz", "bench sample rate");
  r.number("command_amplitude", b.command_amplitude, "m", "multisine valve command amplitude");
  r.number("velocity_amplitude", b.velocity_amplitude, "m/s", "multisine piston velocity amplitude");
  r.number("noise", b.noise, "-", "force noise std as a fraction of the force range");
  r.seed("bench_seed", b.seed, "seed of the multisine phases and the noise");
}

void describe_fitted(std::vector<std::string>& fit, FieldRegistry& r) {
  r.list("fit", fit, "actuator parameters to fit", {"alpha", "C_tp", "Cd_w"});
}

void describe_initial_factor(double& factor, FieldRegistry& r) {
  r.number("initial_factor", factor, "-", "start = truth x factor (alpha, Cd_w) and truth / factor (C_tp)");
}

ActuatorParams scaled_start(const ActuatorParams& a, double factor) {
  ActuatorParams s = a;
  s.alpha *= factor;
  s.leakage /= factor;
  s.valve_width *= factor;
  return s;
}

void FitStageOptions::describe(FieldRegistry& r) {
  describe_bench(bench, r);
  describe_fitted(fit, r);
  describe_initial_factor(initial_factor, r);
}

std::string FitStageOptions::validate() const {
  if (auto e = bench.validate(); !e.empty()) return e;
  if (!(std::isfinite(initial_factor) && initial_factor > 0 && initial_factor <= 1e3))
    return "initial_factor: must lie in (0, 1000] (start = truth x factor)";
  ActuatorFitOptions fo;
  fo.fit = fit;
  return fo.validate();
}

ActuatorFitOptions FitStageOptions::fit_options(const ActuatorParams& truth) const {
  ActuatorFitOptions fo;
  fo.fit = fit;
  fo.initial = scaled_start(truth, initial_factor);
  return fo;
}

double fitted_value(const ActuatorParams& a, const std::string& name) {
  if (name == "alpha") return a.alpha;
  if (name == "C_tp") return a.leakage;
  if (name == "Cd_w") return a.orifice_coefficient();
  throw ConfigError("'" + name + "': not a fitted actuator parameter (alpha, C_tp, Cd_w)");
}

FittedActuator fit_actuator_record(const BenchRecord& record, const ActuatorFitOptions& o, const std::string& source,
                                   std::optional<ActuatorParams> truth) {
  FittedActuator f;
  f.source = source;
  f.samples = record.t.size();
  f.force_source = record.force_source;
  f.result = fit_actuator(record, o);
  f.truth = truth;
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
       << r.final_cost << ", residual RMS " << r.residual_rms << " N\n";
  for (const auto& p : r.parameters) head << "# " << p.name << " = " << p.value << " +- " << p.std_error << "\n";
  return head.str();
}

void add_fit_files(AtomicFileSet& files, const FitFiles& paths, const FittedActuator& f) {
  const ActuatorFitResult& r = f.result;
  const bool identified = r.status != FitStatus::not_identifiable;
  if (!paths.report.empty()) {
    std::ostringstream rep;
    rep << "parameter,initial,fitted,std_error,true,relative_error,status\n";
    for (const auto& p : r.parameters) {
      CsvRow row(10);
      row << p.name << p.initial;
      if (identified) row << p.value;
      else row.blank();
      row << p.std_error;
      if (f.truth) {
        const double tv = fitted_value(*f.truth, p.name);
        row << tv << (p.value - tv) / tv;
      } else {
        row.blank().blank();
      }
      row << to_string(r.status);
      rep << row.str() << '\n';
    }
    files.add(paths.report, rep.str());
  }
  if (!paths.actuator.empty() && identified) files.add(paths.actuator, fit_summary(f) + actuator_section_text(r.fitted));
}

}  // namespace raisc
