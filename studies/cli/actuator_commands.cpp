// raisc design-bench, raisc bench-data and raisc fit-actuator: design a
// bench test, make one, identify the hydraulic actuator (alpha, C_tp, Cd_w)
// from a bench record with Ceres.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/scenario/yaml_config.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/option_flags.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/cli/scenario_options.hpp"
#include "studies/workflow/fit_workflow.hpp"

namespace raisc::cli {

namespace {

std::vector<std::pair<std::string, std::string>> parse_assignments(const std::string& flag, const std::string& s) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(flag + " " + s + ": '" + item + "' must be NAME=VALUE, e.g. P_s=1.034e7");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return out;
}

/// Applies NAME=VALUE with the fit's short names to actuator parameters.
void set_actuator_value(ActuatorParams& a, const std::string& flag, const std::string& name, const std::string& text) {
  double v;
  try {
    std::size_t used = 0;
    v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw ConfigError(flag + " " + name + "=" + text + ": value must be a number");
  }
  if (name == "alpha") a.alpha = v;
  else if (name == "C_tp") a.leakage = v;
  else if (name == "Cd_w") a.valve_width = v / a.discharge_coefficient;
  else if (name == "P_s") a.supply_pressure = v;
  else if (name == "A_p") a.piston_area = v;
  else if (name == "rho") a.fluid_density = v;
  else if (name == "C_d") a.discharge_coefficient = v;
  else
    throw ConfigError(flag + " " + name + ": unknown parameter (alpha, C_tp, Cd_w, P_s, A_p, rho, C_d)");
  if (auto e = a.validate(); !e.empty()) throw ConfigError(flag + " " + name + "=" + text + ": " + e);
}

struct BenchOptions {
  ScenarioOptions scenario;
  SyntheticBenchOptions bench;
  std::string out = "bench.csv";
  std::string truth;
  std::string design;
};

struct DesignOptions {
  ScenarioOptions scenario;
  BenchDesignOptions design;
  std::string out = "bench_design.yaml";
};

struct FitOptions {
  ScenarioOptions scenario;
  std::string data;
  std::vector<std::string> fit = {"alpha", "C_tp", "Cd_w"};
  double initial_factor = 1.0;
  std::string fix;
  std::string initial;
  std::string loss;
  std::string out = "actuator.yaml";
  std::string report;
  std::string outliers;
  std::string truth;
  std::string design;
  ActuatorFitOptions method;
};

}  // namespace

void add_design_bench(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<DesignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "design-bench",
      "Propose an actuator bench test: the valve chirp (band, amplitude), piston sine (stroke, frequency),\n"
      "duration and sample rate that maximise det of the Fisher information of (alpha, C_tp, Cd_w) at the\n"
      "configured (nominal) actuator within the bench's limits (PSO, the fit's own model). Prints the\n"
      "expected standard errors; writes a design file for bench-data --design and fit-actuator --design.\n"
      "Exit code 3 when no excitation within the limits identifies the parameters.");
  opt->scenario.add_to(*cmd, 0);  // the actuator section only: --config, --set
  cmd->add_option("--out", opt->out, "design YAML to write (default bench_design.yaml)");
  FieldRegistry reg;
  describe_bench_limits(opt->design.limits, reg);
  reg.integer("swarm", opt->design.swarm, "-", "PSO particles");
  reg.integer("iterations", opt->design.iterations, "-", "PSO iterations");
  reg.seed("seed", opt->design.seed, "PSO seed");
  reg.integer("threads", opt->design.threads, "-", "threads (0: all cores)");
  auto flags = OptionFlags::add(*cmd, reg, [opt] { return opt->design.validate(); });
  cmd->callback([opt, flags, &exit_code] {
    flags->apply();
    ConfigSources src;
    const ScenarioConfig cfg = opt->scenario.resolve(src);
    const BenchDesign d = design_bench(cfg.actuator, opt->design);
    std::cerr << design_summary(d);
    if (!d.feasible) {
      exit_code = kExitRunFailed;  // nothing written; the summary above says which limit the best test broke
      return;
    }
    AtomicFileSet files;
    files.add(opt->out, design_text(d, opt->design.limits));
    commit_with_provenance(files, opt->design.threads);
    std::cerr << "raisc: wrote " << opt->out << "\n";
  });
}

void add_bench_data(CLI::App& app, int& /*exit_code*/) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-data",
      "Write a synthetic actuator bench test: a valve chirp [m] and a piston sine (velocity [m/s]), the\n"
      "force [N] of the actuator model (eq 6-7) with the configured (true) actuator parameters from a\n"
      "reference solution (adaptive Dormand-Prince, continuous inputs, exact root), plus Gaussian force\n"
      "noise and glitches. Columns: time_s, valve_command_m, piston_velocity_m_s, force_N.");
  opt->scenario.add_to(*cmd, 0);  // the actuator section only: --config, --set
  cmd->add_option("--out", opt->out, "bench CSV to write (default bench.csv)");
  cmd->add_option("--truth", opt->truth, "also write the true actuator section as YAML");
  cmd->add_option("--design", opt->design, "a design file (raisc design-bench): its bench: keys, then the flags given");
  FieldRegistry reg;
  describe_bench(opt->bench, reg);
  auto flags = OptionFlags::add(*cmd, reg, [opt] { return opt->bench.validate(); });
  cmd->callback([opt, flags] {
    if (!opt->design.empty()) opt->bench = read_design_file(opt->design).bench;
    flags->apply();
    ConfigSources src;
    const ScenarioConfig cfg = opt->scenario.resolve(src);
    const BenchRecord r = make_synthetic_bench(cfg.actuator, opt->bench);
    AtomicFileSet files;  // the record and its truth, or neither
    files.add(opt->out, bench_csv_text(r));
    if (!opt->truth.empty()) files.add(opt->truth, "# true actuator of " + opt->out + "\n" + actuator_section_text(cfg.actuator));
    commit_with_provenance(files, 1);
    std::cerr << "raisc: wrote " << opt->out << " (" << r.t.size() << " samples)\n";
  });
}

void add_fit_actuator(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fit-actuator",
      "Fit the hydraulic actuator's alpha [N/m^5], C_tp [m^5/(N s)] and Cd_w = C_d w [m] to a bench\n"
      "record with Ceres (single or multiple shooting over eq 6-7, log-scale parameters, optional Huber\n"
      "loss). Writes the fitted actuator section as YAML, usable by --config in simulate and tune, with\n"
      "a weak: list of the parameters the record does not determine. Exit code 3 when nothing is\n"
      "identifiable, the fit does not converge or the model does not explain the record.");
  opt->scenario.add_to(*cmd, 0);  // the actuator section only: --config, --set
  cmd->add_option("--data", opt->data, "bench CSV (time_s, valve_command_m, piston_velocity_m_s, force_N or "
                                       "load_pressure_Pa)")->required();
  FieldRegistry reg;
  describe_fitted(opt->fit, reg);
  describe_initial_factor(opt->initial_factor, reg);
  describe_fit_method(opt->method, reg);
  auto flags = OptionFlags::add(*cmd, reg, [opt] {
    if (!(std::isfinite(opt->initial_factor) && opt->initial_factor > 0 && opt->initial_factor <= 1e3))
      return std::string("initial_factor: must lie in (0, 1000] (start = config x factor)");
    return opt->method.validate();
  });
  cmd->add_option("--fix", opt->fix, "known values, e.g. P_s=1.034e7,A_p=3.35e-4 (also rho, C_d, alpha, C_tp, Cd_w)");
  cmd->add_option("--initial", opt->initial, "start values of fitted parameters, e.g. alpha=1e13 (default: the config)");
  cmd->add_option("--loss", opt->loss, "robust loss: huber:SCALE with SCALE in N (the same as --huber-scale SCALE)");
  cmd->add_option("--out", opt->out, "fitted actuator YAML (default actuator.yaml)");
  cmd->add_option("--report", opt->report, "CSV: parameter, initial, fitted, std_error (and true, relative error with --truth)");
  cmd->add_option("--truth", opt->truth, "YAML with the true actuator section (from bench-data --truth)");
  cmd->add_option("--outliers", opt->outliers, "CSV: the samples the Huber loss down-weighted below 0.1 (sample, time_s, measured_N, simulated_N, weight)");
  cmd->add_option("--design", opt->design, "the design file the record followed (raisc design-bench): its expected errors go in the report");
  cmd->callback([opt, flags, &exit_code] {
    flags->apply();
    ConfigSources src;
    const ScenarioConfig cfg = opt->scenario.resolve(src);
    ActuatorFitOptions fo = opt->method;
    fo.initial = scaled_start(cfg.actuator, opt->initial_factor);  // then --fix, --initial
    fo.fit = opt->fit;
    if (!opt->fix.empty())
      for (const auto& [k, v] : parse_assignments("--fix", opt->fix)) {
        if (std::find(fo.fit.begin(), fo.fit.end(), k) != fo.fit.end())
          throw ConfigError("--fix " + k + ": is also in --fit; a parameter is fitted or fixed, not both");
        set_actuator_value(fo.initial, "--fix", k, v);
      }
    if (!opt->initial.empty())
      for (const auto& [k, v] : parse_assignments("--initial", opt->initial)) set_actuator_value(fo.initial, "--initial", k, v);
    if (!opt->loss.empty()) {
      if (fo.huber_scale > 0)
        throw ConfigError("--loss " + opt->loss + ": --huber-scale is given too; they set the same scale, give one");
      if (opt->loss.rfind("huber:", 0) != 0) throw ConfigError("--loss " + opt->loss + ": must be huber:SCALE");
      try {
        fo.huber_scale = std::stod(opt->loss.substr(6));
      } catch (const std::exception&) {
        throw ConfigError("--loss " + opt->loss + ": SCALE must be a number of newtons");
      }
      if (!(fo.huber_scale > 0)) throw ConfigError("--loss " + opt->loss + ": SCALE must be > 0");
    }
    if (auto e = fo.validate(); !e.empty()) throw ConfigError(e);
    std::optional<ActuatorParams> truth;
    if (!opt->truth.empty()) {
      ScenarioConfig t;
      ConfigSources ts;
      load_yaml_file(opt->truth, t, ts);
      truth = t.actuator;
    }
    ExpectedErrors expected;
    if (!opt->design.empty()) expected = read_design_file(opt->design).expected;
    const BenchRecord rec = read_bench_csv(opt->data, fo.initial);
    for (const auto& c : rec.ignored_columns)
      std::cerr << "raisc: note: " << opt->data << ": column '" << c << "' is not used by the fit\n";
    const FittedActuator f = fit_actuator_record(rec, fo, opt->data, truth, expected);
    std::cerr << fit_summary(f);
    AtomicFileSet files;  // the fitted actuator, the report and the outliers, or none
    add_fit_files(files, {opt->report, opt->out, opt->outliers}, f);
    commit_with_provenance(files, 1);
    if (f.result.status == FitStatus::partly_identified) {
      std::cerr << "raisc: partly identified: " << f.result.message << "\n";
    } else if (f.result.status != FitStatus::ok) {
      std::cerr << "raisc: " << (f.result.status == FitStatus::not_identifiable ? "not identifiable" : to_string(f.result.status)) << ": "
                << f.result.message << "\n";
      exit_code = kExitRunFailed;
    }
  });
}

}  // namespace raisc::cli
