// Every subcommand of `raisc`, and one of them run in this process.
#include <algorithm>
#include <memory>

#include "core/config/config_error.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/provenance.hpp"

namespace raisc::cli {

void add_commands(CLI::App& app, int& exit_code) {
  add_simulate(app, exit_code);
  add_keys(app, exit_code);
  add_passive_study(app, exit_code);
  add_tune(app, exit_code);
  add_pareto(app, exit_code);
  add_compare_optimizers(app, exit_code);
  add_design_bench(app, exit_code);
  add_bench_data(app, exit_code);
  add_fit_actuator(app, exit_code);
  add_train_classifier(app, exit_code);
  add_classify(app, exit_code);
  add_features(app, exit_code);
  add_classifier_robustness(app, exit_code);
  add_run(app, exit_code);
  add_check(app, exit_code);
  add_limits(app, exit_code);
  add_report(app, exit_code);
}

const std::vector<std::string>& in_process_commands() {
  // The workflows that write files and print at most a summary; `run`
  // (which installs a SIGINT handler that ends the process) is not one.
  static const std::vector<std::string> v = {"tune", "pareto", "train-classifier", "fit-actuator", "bench-data"};
  return v;
}

int run_in_process(const std::vector<std::string>& args) {
  const auto& ok = in_process_commands();
  if (args.empty() || std::find(ok.begin(), ok.end(), args.front()) == ok.end())
    throw ConfigError("run_in_process: '" + (args.empty() ? std::string() : args.front()) + "' is not a command run in process");
  CLI::App app{"raisc"};
  app.require_subcommand(1);
  int exit_code = 0;
  add_commands(app, exit_code);
  std::vector<std::string> argv_text = {"raisc-python"};  // the provenance's command
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  set_command_line(static_cast<int>(argv.size()), argv.data());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    throw ConfigError(e.what());
  }
  return exit_code;
}

}  // namespace raisc::cli
