// raisc simulate: one closed-loop run, metrics as CSV, optional trace.
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/scenario/metric_columns.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/option_flags.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/runner/stage_context.hpp"
#include "studies/runner/stage_kinds.hpp"
#include "studies/runner/study_spec.hpp"
#include "studies/cli/scenario_options.hpp"
#include "studies/workflow/simulate_workflow.hpp"

namespace raisc::cli {

namespace {
struct SimulateOptions {
  ScenarioOptions scenario;
  std::string trace_file;
  std::string metrics_file = "-";
  std::string print_config;
};
}  // namespace

void add_simulate(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SimulateOptions>();
  std::string columns;
  for (const auto& c : metric_columns()) columns += "  " + c.name + ": " + c.doc + "\n";
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run one closed-loop simulation and report its metrics (the metric columns of every\n"
      "run table; the unit is each name's suffix):\n" +
          columns +
          "  constraints_ok: |stroke| <= 0.08 m, |F_a| <= 1500 N, S_c < 1, and status ok\n"
          "Exit code 0 when the run is ok, 3 when it diverged (metrics still written),\n"
          "2 when the input is rejected (nothing written).");
  opt->scenario.add_to(*cmd);
  auto* trace_opt = cmd->add_option("--trace", opt->trace_file,
                  "write the time series (road, states, accelerations, force, command, S_c) to "
                  "this CSV, every simulation.trace_decimation-th step");
  auto* metrics_opt = cmd->add_option("--metrics", opt->metrics_file, "metrics CSV file, or - for stdout (default)");
  auto* print_opt = cmd->add_option("--print-config", opt->print_config,
                  "also write the fully resolved configuration as YAML to this file (- for stderr)");
  cmd->callback([opt, &exit_code, trace_opt, metrics_opt, print_opt] {
    // Refused before the run (exit 2, nothing written): an output given as ''.
    for (const CLI::Option* o : {trace_opt, metrics_opt, print_opt})
      if (o->count() > 0 && o->as<std::string>().empty())
        throw ConfigError(o->get_name() + " '': an empty path (give a file, or - for the standard stream)");
    check_outputs_apart({{"--trace", opt->trace_file}, {"--metrics", opt->metrics_file}, {"--print-config", opt->print_config}});
    ConfigSources src;
    ScenarioConfig cfg = opt->scenario.resolve(src);
    const SimulatedRun sim = simulate_run(cfg, std::nullopt, {!opt->trace_file.empty(), false});
    const ScenarioRun& run = sim.run;
    const Trace& trace = sim.trace;
    const std::string header = metrics_csv_header(cfg.vehicle.layout);
    const std::string row = metrics_csv_row(cfg, run);
    AtomicFileSet files;  // the trace, the metrics and the configuration, or none of them
    if (!opt->trace_file.empty()) {
      std::ostringstream os;
      trace.write_csv(os);
      files.add(opt->trace_file, os.str());
    }
    if (opt->metrics_file == "-") std::cout << header << "\n" << row << "\n";
    else files.add(opt->metrics_file, header + "\n" + row + "\n");
    if (!opt->print_config.empty()) {
      YAML::Emitter em;
      em << resolved_yaml(cfg);
      if (opt->print_config == "-") std::cerr << em.c_str() << "\n";
      else files.add(opt->print_config, std::string(em.c_str()) + "\n");
    }
    // The README's promise: every table's sidecar has the resolved
    // configuration and the seeds.
    nlohmann::ordered_json extra;
    extra["seed"] = cfg.simulation.seed;
    extra["road_seed"] = run.road_seed;
    extra["sensor_seed"] = run.sensor_seed;
    extra["resolved_configuration"] = yaml_to_json(resolved_yaml(cfg));
    commit_with_provenance(files, 1, extra);
    if (run.result.status != SimStatus::ok) {
      std::cerr << "raisc: run " << to_string(run.result.status) << ": " << run.result.message << "\n";
      exit_code = kExitRunFailed;
    }
  });
}

void add_keys(CLI::App& app, int& /*exit_code*/) {
  auto type = std::make_shared<std::string>("passive");
  auto stage = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("keys", "List every configuration key: dotted path, type, unit, "
                                             "default and meaning (paper equation); with --stage, the keys of "
                                             "a study stage kind's section, which are also its subcommand's flags.");
  cmd->add_option("--controller", *type, "list the keys of this controller type");
  auto layout = std::make_shared<std::string>("quarter");
  cmd->add_option("--layout", *layout, "list the vehicle keys of this vehicle.layout")
      ->check(CLI::IsMember(vehicle_layout_names()));
  std::vector<std::string> kinds = {"all"};
  for (const auto& k : stage_kinds())
    if (!k.section.empty()) kinds.push_back(k.name);
  cmd->add_option("--stage", *stage, "list the section keys of this stage kind (or all)")->check(CLI::IsMember(kinds));
  cmd->callback([type, stage, layout] {
    if (!stage->empty()) {
      for (const auto& k : stage_kinds()) {
        if (k.section.empty() || (*stage != "all" && *stage != k.name)) continue;
        StudyStage st;
        FieldRegistry reg;
        k.describe(st, reg);
        for (const auto& f : reg.fields()) {
          YAML::Emitter em;
          em << YAML::Flow << f.get();
          std::cout << k.section << "." << f.path << "  [" << f.type << (f.unit.empty() || f.unit == "-" ? "" : ", " + f.unit)
                    << "]  default " << em.c_str() << "  flag " << cli_flag(f) << "  " << f.doc << "\n";
        }
      }
      return;
    }
    ScenarioConfig cfg;
    ConfigSources src;
    apply_value("controller.type", YAML::Node(*type), {"--controller " + *type, 0, 0}, cfg, src);
    apply_value("vehicle.layout", YAML::Node(*layout), {"--layout " + *layout, 0, 0}, cfg, src);
    const FieldRegistry reg = cfg.registry();
    for (const auto& f : reg.fields()) {
      YAML::Emitter em;
      em << YAML::Flow << f.get();
      std::cout << f.path << "  [" << f.type << (f.unit.empty() ? "" : ", " + f.unit) << "]  default "
                << em.c_str() << "  " << f.doc << "\n";
    }
  });
}

}  // namespace raisc::cli
