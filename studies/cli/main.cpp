// raisc: road-adaptive active suspension design studies.
#include <functional>
#include <iostream>
#include <new>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "core/config/field_registry.hpp"
#include "core/io/run_environment.hpp"
#include "core/parallel/ranks.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/provenance.hpp"

namespace {

/// The subcommands that run on several MPI ranks together (docs/scaling.md).
bool runs_on_ranks(const std::string& sub) { return sub == "run" || sub == "tune" || sub == "pareto"; }

/// An error already decided: printed by the root (every rank has the same
/// one before collective work begins; after, the rank that has it says so),
/// then the exit code, or MPI_Abort for every rank once they work together.
int fail(int code, const std::string& message) {
  const raisc::Ranks& w = raisc::Ranks::world();
  const bool alone = w.distributed() && raisc::collective_work_begun();
  if (w.root() || alone)
    std::cerr << "raisc: " << (w.distributed() && !w.root() ? "rank " + std::to_string(w.rank()) + ": " : "") << message
              << "\n";
  if (alone) raisc::end_run_after_error(code);
  return code;
}

int run_cli(int argc, char** argv) {
  CLI::App app{
      "raisc: road-adaptive active suspension design studies\n"
      "(nonlinear quarter car with a hydraulic actuator, ISO 8608 roads, HOSM-NSTSM and\n"
      "baseline controllers). Units are SI unless an option says otherwise; every\n"
      "config key is listed by 'raisc keys'."};
  raisc::cli::set_command_line(argc, argv);
  app.set_version_flag("--version", std::function<std::string()>([] {
    return std::string("raisc ") + raisc::raisc_version() + " (" + raisc::raisc_git_commit() + "), C math library " +
           raisc::math_library_identity();
  }));
  app.require_subcommand(1);
  int exit_code = 0;
  raisc::cli::add_commands(app, exit_code);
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
    if (!known)
      return fail(raisc::cli::kExitBadInput, "error: '" + given + "' is not a raisc subcommand" +
                                                 (bd <= 3 ? " (did you mean '" + best + "'?)" : "") +
                                                 "; 'raisc --help' lists them");
    if (raisc::Ranks::world().distributed() && !runs_on_ranks(given))
      return fail(raisc::cli::kExitBadInput,
                  "error: raisc " + given + " runs on one process; launched on " +
                      std::to_string(raisc::Ranks::world().size()) +
                      " MPI ranks. Under mpirun / srun use 'raisc run STUDY' or 'raisc tune' (docs/scaling.md)");
  }
  try {
    app.parse(argc, argv);
    // Every command's output on stdout (a table with --metrics -, keys,
    // a plan) is checked once here: a full disk or a closed pipe is an error
    // (exit 1), not data lost with exit 0.
    std::cout.flush();
    if (!std::cout) return fail(1, "error: the standard output could not be written (a full disk, or a closed pipe)");
  } catch (const CLI::ParseError& e) {
    if (!raisc::Ranks::world().root()) return e.get_exit_code() == 0 ? 0 : raisc::cli::kExitBadInput;
    return app.exit(e) == 0 ? 0 : raisc::cli::kExitBadInput;
  } catch (const raisc::ConfigError& e) {
    return fail(raisc::cli::kExitBadInput, std::string("error: ") + e.what());
  } catch (const YAML::Exception& e) {
    // Every loader reads through typed, located accessors; this is the net
    // under them, so a YAML value is never a bare crash or exit 1.
    return fail(raisc::cli::kExitBadInput, "error: line " + std::to_string(e.mark.line + 1) + ", column " +
                                               std::to_string(e.mark.column + 1) + ": invalid value: " + e.msg);
  } catch (const std::bad_alloc&) {
    return fail(1, "error: out of memory ('raisc limits' lists the sizes raisc accepts)");
  } catch (const std::exception& e) {
    return fail(1, std::string("error: ") + e.what());
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // MPI, when this build has it and a launcher started us (core/parallel/ranks.hpp).
  std::optional<raisc::ParallelSession> session;
  try {
    session.emplace(argc, argv);
  } catch (const raisc::ParallelLaunchError& e) {
    if (raisc::Ranks::world().root()) std::cerr << "raisc: error: " << e.what() << std::endl;  // said once
    raisc::finish_failed_launch();
    return raisc::cli::kExitBadInput;
  }
  return run_cli(argc, argv);
}
