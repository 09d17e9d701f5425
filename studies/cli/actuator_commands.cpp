// raisc bench-data and raisc fit-actuator: identify the hydraulic actuator
// (alpha, C_tp, Cd_w) from a bench record with Ceres.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "optimize/fitting/actuator_fit.hpp"
#include "core/config/build_info.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/cli/scenario_options.hpp"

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

std::string actuator_yaml_text(const ActuatorParams& a, const std::string& header) {
  ScenarioConfig cfg;
  cfg.actuator = a;
  YAML::Node root = resolved_yaml(cfg);
  YAML::Node only;
  only["actuator"] = root["actuator"];
  YAML::Emitter em;
  em.SetDoublePrecision(12);
  em << only;
  return header + em.c_str() + "\n";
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
  std::string fit = "alpha,C_tp,Cd_w";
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
  opt->scenario.add_to(*cmd);
  cmd->add_option("--out", opt->out, "bench CSV to write (default bench.csv)");
  cmd->add_option("--truth", opt->truth, "also write the true actuator section as YAML");
  cmd->add_option("--bench-seed", opt->bench.seed, "seed of the phases and the noise (default 1)");
  cmd->add_option("--noise", opt->bench.noise, "force noise std as a fraction of the force range (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--record", opt->bench.duration, "record length [s] (default 4)")->check(CLI::PositiveNumber);
  cmd->add_option("--sample-rate", opt->bench.sample_rate, "sample rate [Hz] (default 2000)")->check(CLI::PositiveNumber);
  cmd->add_option("--command-amplitude", opt->bench.command_amplitude, "valve command amplitude [m] (default 3e-7)");
  cmd->add_option("--velocity-amplitude", opt->bench.velocity_amplitude, "piston velocity amplitude [m/s] (default 6e-4)");
  cmd->callback([opt] {
    if (auto e = opt->bench.validate(); !e.empty()) throw ConfigError(e);
    ConfigSources src;
    const ScenarioConfig cfg = opt->scenario.resolve(src);
    const BenchRecord r = make_synthetic_bench(cfg.actuator, opt->bench);
    AtomicFileSet files;  // the record and its truth, or neither
    files.add(opt->out, bench_csv_text(r));
    if (!opt->truth.empty()) files.add(opt->truth, actuator_yaml_text(cfg.actuator, "# true actuator of " + opt->out + "\n"));
    files.commit();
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
  opt->scenario.add_to(*cmd);
  cmd->add_option("--data", opt->data, "bench CSV (time_s, valve_command_m, piston_velocity_m_s, force_N or "
                                       "load_pressure_Pa)")->required();
  cmd->add_option("--fit", opt->fit, "parameters to fit, comma-separated (default alpha,C_tp,Cd_w)");
  cmd->add_option("--fix", opt->fix, "known values, e.g. P_s=1.034e7,A_p=3.35e-4 (also rho, C_d, alpha, C_tp, Cd_w)");
  cmd->add_option("--initial", opt->initial, "start values of fitted parameters, e.g. alpha=1e13 (default: the config)");
  cmd->add_option("--loss", opt->loss, "robust loss: huber:SCALE with SCALE in N");
  cmd->add_option("--out", opt->out, "fitted actuator YAML (default actuator.yaml)");
  cmd->add_option("--report", opt->report, "CSV: parameter, initial, fitted, std_error (and true, relative error with --truth)");
  cmd->add_option("--truth", opt->truth, "YAML with the true actuator section (from bench-data --truth)");
  cmd->callback([opt, &exit_code] {
    ConfigSources src;
    const ScenarioConfig cfg = opt->scenario.resolve(src);
    ActuatorFitOptions fo;
    fo.initial = cfg.actuator;
    fo.fit.clear();
    std::stringstream ss(opt->fit);
    for (std::string f; std::getline(ss, f, ',');) fo.fit.push_back(f);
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
    ActuatorParams truth;
    bool have_truth = false;
    if (!opt->truth.empty()) {
      ScenarioConfig t;
      ConfigSources ts;
      load_yaml_file(opt->truth, t, ts);
      truth = t.actuator;
      have_truth = true;
    }
    const BenchRecord rec = read_bench_csv(opt->data, fo.initial.piston_area);
    for (const auto& c : rec.ignored_columns)
      std::cerr << "raisc: note: " << opt->data << ": column '" << c << "' is not used by the fit\n";
    const ActuatorFitResult r = fit_actuator(rec, fo);
    std::ostringstream rep;
    rep << std::setprecision(10);
    rep << "parameter,initial,fitted,std_error,true,relative_error,status\n";
    std::ostringstream head;
    head << "# fitted by raisc fit-actuator from " << opt->data << " (" << rec.t.size() << " samples, "
         << rec.force_source << ")\n# status " << r.status << ", termination " << r.termination << ", cost "
         << r.final_cost << ", residual RMS " << r.residual_rms << " N\n";
    for (const auto& p : r.parameters) {
      double tv = 0;
      if (have_truth) tv = p.name == "alpha" ? truth.alpha : p.name == "C_tp" ? truth.leakage
                                                                             : truth.discharge_coefficient * truth.valve_width;
      rep << p.name << ',' << p.initial << ',' << (r.status == "not_identifiable" ? NAN : p.value) << ','
          << p.std_error << ',';
      if (have_truth) rep << tv << ',' << (p.value - tv) / tv;
      else rep << ',';
      rep << ',' << r.status << '\n';
      head << "# " << p.name << " = " << p.value << " +- " << p.std_error << "\n";
    }
    head << "# provenance: raisc " << raisc_version() << " (" << raisc_git_commit() << "), " << utc_now() << "\n";
    std::cerr << head.str();
    AtomicFileSet files;  // the fitted actuator and the report, or neither
    if (r.status == "not_identifiable") {
      std::cerr << "raisc: not identifiable: " << r.message << "\n";
      if (!opt->report.empty()) files.add(opt->report, rep.str());
      files.commit();
      exit_code = kExitRunFailed;
      return;
    }
    files.add(opt->out, actuator_yaml_text(r.fitted, head.str()));
    if (!opt->report.empty()) files.add(opt->report, rep.str());
    files.commit();
    if (r.status != "ok") {
      std::cerr << "raisc: " << r.status << ": " << r.message << "\n";
      exit_code = kExitRunFailed;
    }
  });
}

}  // namespace raisc::cli
