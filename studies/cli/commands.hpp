#pragma once
// Subcommands of the `raisc` executable. Each add_* registers its options on
// the CLI11 app and sets the callback that runs it.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace raisc::cli {

/// Exit codes: 0 success, 2 bad input (nothing written), 3 a run finished
/// with a non-ok status (results were written, with the status in them).
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRunFailed = 3;

/// Every subcommand below, in the order `raisc --help` lists them.
void add_commands(CLI::App& app, int& exit_code);
/// Runs `raisc ARGS...` in this process (a front end's call, the Python
/// package's): no MPI, no signal handler, nothing printed for an error.
/// Only the subcommands in_process_commands() names. Returns the exit code
/// (0, or kExitRunFailed); throws ConfigError for bad input (a flag CLI11
/// refuses included, with its message).
int run_in_process(const std::vector<std::string>& args);
const std::vector<std::string>& in_process_commands();
void add_simulate(CLI::App& app, int& exit_code);
void add_keys(CLI::App& app, int& exit_code);
void add_passive_study(CLI::App& app, int& exit_code);
void add_tune(CLI::App& app, int& exit_code);
void add_pareto(CLI::App& app, int& exit_code);
void add_compare_optimizers(CLI::App& app, int& exit_code);
void add_design_bench(CLI::App& app, int& exit_code);
void add_bench_data(CLI::App& app, int& exit_code);
void add_fit_actuator(CLI::App& app, int& exit_code);
void add_train_classifier(CLI::App& app, int& exit_code);
void add_classify(CLI::App& app, int& exit_code);
void add_features(CLI::App& app, int& exit_code);
void add_classifier_robustness(CLI::App& app, int& exit_code);
void add_run(CLI::App& app, int& exit_code);
void add_check(CLI::App& app, int& exit_code);
void add_limits(CLI::App& app, int& exit_code);
void add_report(CLI::App& app, int& exit_code);

}  // namespace raisc::cli
