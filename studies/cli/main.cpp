// raisc: road-adaptive active suspension design studies.
#include <iostream>
#include <new>

#include <yaml-cpp/yaml.h>

#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "core/config/field_registry.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/provenance.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "raisc: road-adaptive active suspension design studies\n"
      "(nonlinear quarter car with a hydraulic actuator, ISO 8608 roads, HOSM-NSTSM and\n"
      "baseline controllers). Units are SI unless an option says otherwise; every\n"
      "config key is listed by 'raisc keys'."};
  raisc::cli::set_command_line(argc, argv);
  app.set_version_flag("--version", std::string("raisc ") + raisc::raisc_version() + " (" + raisc::raisc_git_commit() + ")");
  app.require_subcommand(1);
  int exit_code = 0;
  raisc::cli::add_simulate(app, exit_code);
  raisc::cli::add_keys(app, exit_code);
  raisc::cli::add_passive_study(app, exit_code);
  raisc::cli::add_tune(app, exit_code);
  raisc::cli::add_compare_optimizers(app, exit_code);
  raisc::cli::add_bench_data(app, exit_code);
  raisc::cli::add_fit_actuator(app, exit_code);
  raisc::cli::add_train_classifier(app, exit_code);
  raisc::cli::add_classify(app, exit_code);
  raisc::cli::add_features(app, exit_code);
  raisc::cli::add_run(app, exit_code);
  raisc::cli::add_check(app, exit_code);
  raisc::cli::add_limits(app, exit_code);
  // An unknown subcommand is named, with the nearest one.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string given = argv[1];
    std::string best;
    std::size_t bd = std::string::npos;
    bool known = false;
    for (const auto* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == given;
      const std::size_t d = raisc::edit_distance(given, sub->get_name());
      if (d < bd) bd = d, best = sub->get_name();
    }
    if (!known) {
      std::cerr << "raisc: error: '" << given << "' is not a raisc subcommand"
                << (bd <= 3 ? " (did you mean '" + best + "'?)" : "") << "; 'raisc --help' lists them\n";
      return raisc::cli::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : raisc::cli::kExitBadInput;
  } catch (const raisc::ConfigError& e) {
    std::cerr << "raisc: error: " << e.what() << "\n";
    return raisc::cli::kExitBadInput;
  } catch (const YAML::Exception& e) {
    // Every loader reads through typed, located accessors; this is the net
    // under them, so a YAML value is never a bare crash or exit 1.
    std::cerr << "raisc: error: line " << e.mark.line + 1 << ", column " << e.mark.column + 1 << ": invalid value: " << e.msg
              << "\n";
    return raisc::cli::kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "raisc: error: out of memory ('raisc limits' lists the sizes raisc accepts)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "raisc: error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
