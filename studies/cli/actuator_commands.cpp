// raisc bench-data and raisc fit-actuator: identify the hydraulic actuator
// (alpha, C_tp, Cd_w) from a bench record with Ceres.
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
  std::string truth;
};

}  // namespace

void add_bench_data(CLI::App& app, int& /*exit_code*/) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-data",
      "Write a synthetic actuator bench test: multisine valve command [m] and piston velocity [m/s],\n"
      "the force [N] of the actuator model (eq 6-7) with the configured (true) actuator parameters,\n"
      "plus Gaussian force noise. Columns: time_s, valve_command_m, piston_velocity_m_s, force_N.");
  opt->scenario.add_to(*cmd, 0);  // the actuator section only: --config, --set
  cmd->add_option("--out", opt->out, "bench CSV to write (default bench.csv)");
  cmd->add_option("--truth", opt->truth, "also write the true actuator section as YAML");
  FieldRegistry reg;
  describe_bench(opt->bench, reg);
  auto flags = OptionFlags::add(*cmd, reg, [opt] { return opt->bench.validate(); });
  cmd->callback([opt, flags] {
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
      "record with Ceres (single shooting over eq 6-7, log-scale parameters, optional Huber loss).\n"
      "Writes the fitted actuator section as YAML, usable by --config in simulate and tune.\n"
      "Exit code 3 when the parameters are not identifiable from the record.");
  opt->scenario.add_to(*cmd, 0);  // the actuator section only: --config, --set
  cmd->add_option("--data", opt->data, "bench CSV (time_s, valve_command_m, piston_velocity_m_s, force_N or "
                                       "load_pressure_Pa)")->required();
  FieldRegistry reg;
  describe_fitted(opt->fit, reg);
  describe_initial_factor(opt->initial_factor, reg);
  auto flags = OptionFlags::add(*cmd, reg, [opt] {
    return std::isfinite(opt->initial_factor) && opt->initial_factor > 0 && opt->initial_factor <= 1e3
               ? std::string()
               : std::string("initial_factor: must lie in (0, 1000] (start = config x factor)");
  });
  cmd->add_option("--fix", opt->fix, "known values, e.g. P_s=1.034e7,A_p=3.35e-4 (also rho, C_d, alpha, C_tp, Cd_w)");
  cmd->add_option("--initial", opt->initial, "start values of fitted parameters, e.g. alpha=1e13 (default: the config)");
  cmd->add_option("--loss", opt->loss, "robust loss: huber:SCALE with SCALE in N");
  cmd->add_option("--out", opt->out, "fitted actuator YAML (default actuator.yaml)");
  cmd->add_option("--report", opt->report, "CSV: parameter, initial, fitted, std_error (and true, relative error with --truth)");
  cmd->add_option("--truth", opt->truth, "YAML with the true actuator section (from bench-data --truth)");
  cmd->callback([opt, flags, &exit_code] {
    flags->apply();
    ConfigSources src;
    const ScenarioConfig cfg = opt->scenario.resolve(src);
    ActuatorFitOptions fo;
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
    const BenchRecord rec = read_bench_csv(opt->data, fo.initial.piston_area);
    for (const auto& c : rec.ignored_columns)
      std::cerr << "raisc: note: " << opt->data << ": column '" << c << "' is not used by the fit\n";
    const FittedActuator f = fit_actuator_record(rec, fo, opt->data, truth);
    std::cerr << fit_summary(f);
    AtomicFileSet files;  // the fitted actuator and the report, or neither
    add_fit_files(files, {opt->report, opt->out}, f);
    commit_with_provenance(files, 1);
    if (f.result.status != FitStatus::ok) {
      std::cerr << "raisc: " << (f.result.status == FitStatus::not_identifiable ? "not identifiable" : to_string(f.result.status)) << ": "
                << f.result.message << "\n";
      exit_code = kExitRunFailed;
    }
  });
}

}  // namespace raisc::cli
