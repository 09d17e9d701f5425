// raisc tune: an adapter over the tune workflow (studies/workflow/tune_workflow.hpp):
// the scenario flags, the workflow's keys as flags, and where its files go.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "core/config/work_limits.hpp"
#include "core/control/controller_registry.hpp"
#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/option_flags.hpp"
#include "studies/cli/progress_line.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/cli/scenario_options.hpp"
#include "studies/workflow/tune_workflow.hpp"

namespace raisc::cli {

namespace {

struct TuneCliOptions {
  ScenarioOptions scenario;
  TuneWorkflowOptions workflow;
  TuneFiles files{"", "controller_db.yaml", "", ""};
  std::string display = "auto";
};

}  // namespace

void add_tune(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<TuneCliOptions>();
  opt->scenario.duration = 10.0;
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "Tune a controller's gains per road class (the paper's Off-line phase, Table 2).\n"
      "Objective: mean RMS body acceleration [m/s^2] over --realisations road realisations;\n"
      "constraints max|stroke| <= 0.08 m, max|F_a| <= 1500 N, max S_c < 1 (feasibility rules).\n"
      "Writes the controller database (--out) with provenance; the gains are then checked on\n"
      "--held-out new realisations against the passive car on the same roads. The same keys\n"
      "are a study's tune: section (docs/studies.md).");
  opt->scenario.add_to(*cmd, ScenarioOptions::kAll & ~ScenarioOptions::kRoad & ~ScenarioOptions::kGains);  // --road: the workflow's roads; the gains are what it tunes
  FieldRegistry reg;
  opt->workflow.describe(reg);
  auto flags = OptionFlags::add(*cmd, reg, [opt] { return opt->workflow.validate(); });
  cmd->add_option("--threads", opt->workflow.tune.threads, "OpenMP threads for the batch evaluation (default all cores)")
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--display", opt->display,
                  "off; final (one line per road class); iter (a MATLAB particleswarm-like table per iteration: "
                  "iteration, f-count, best, mean, stall, feasible %); auto (default): a live line on a terminal, "
                  "final otherwise")
      ->check(CLI::IsMember({"auto", "off", "final", "iter"}));
  cmd->add_option("--out", opt->files.database, "controller database to write (default controller_db.yaml)");
  cmd->add_option("--metrics", opt->files.table, "per-class table CSV: tuning and held-out metrics, gains");
  cmd->add_option("--log", opt->files.log, "iteration log CSV");
  cmd->add_option("--table", opt->files.gains, "gains table CSV (parameter, range, ours, paper)");
  cmd->callback([opt, flags, &exit_code] {
    flags->apply();
    check_outputs_apart({{"--out", opt->files.database}, {"--metrics", opt->files.table}, {"--log", opt->files.log},
                         {"--table", opt->files.gains}});
    if (opt->scenario.controller.empty() && opt->scenario.config_file.empty())
      throw ConfigError("--controller is required: the design whose gains are tuned (one of " +
                        joined(tuned_controller_types()) + ")");
    ConfigSources src;
    ScenarioOptions so = opt->scenario;
    so.road.clear();
    const ScenarioConfig base = so.resolve(src);
    if (base.controller.gain_ranges().empty())
      throw ConfigError("--controller " + base.controller.type + ": has no tuned gains (choose one of " +
                        joined(tuned_controller_types()) + ")");
    // Under mpirun every rank runs this same tuning, each generation's runs
    // spread over them; the root alone prints and writes.
    const Ranks& world = Ranks::world();
    LoadReport load;
    TuneOptions t = opt->workflow.tune;
    t.ranks = &world;
    t.load = &load;
    ControllerDatabase db;
    db.controller = base.controller.type;
    db.description = "tuned by raisc tune";
    YAML::Node prov = provenance_node(t.threads);
    prov["optimizer"] = t.optimizer;
    prov["tune_seed"] = t.seed;
    prov["swarm"] = t.pso.swarm;
    prov["iterations"] = t.pso.iterations;
    prov["objective"] = t.objective;
    prov["realisations"] = t.realisations;
    if (t.sprung_mass_scatter > 0) prov["sprung_mass_scatter"] = t.sprung_mass_scatter;
    prov["held_out"] = t.held_out;
    prov["scenario"]["speed_kmh"] = base.road.speed_kmh;
    prov["scenario"]["duration_s"] = base.simulation.duration;
    prov["scenario"]["dt_s"] = base.simulation.dt;
    prov["scenario"]["control_period_s"] = base.simulation.control_period;
    prov["scenario"]["settle_time_s"] = base.simulation.settle_time;
    db.provenance = prov;
    std::vector<TunedRoad> roads;
    bool all_feasible = true;
    const std::string display =
        !world.root() ? "off" : opt->display == "auto" ? (isatty(2) ? "live" : "final") : opt->display;
    if (display == "off" || display == "final") {
      // Nothing follows one optimiser: every road side by side (tune_roads),
      // the summaries in the order of the roads once all have ended (roads
      // side by side end in any order: the log does not).
      roads = tune_roads(base, opt->workflow.roads, t, {}, {});
      for (const auto& r : roads) {
        if (display != "off") std::cerr << "raisc tune " << r.summary << "\n";
        all_feasible = all_feasible && r.feasible;
      }
    } else {  // a display that follows the optimiser: one road at a time
      for (const auto& road : opt->workflow.roads) {
        ProgressLine progress;
        if (display == "iter")
          std::fprintf(stderr, "[tune %s %s]\n %9s %9s %14s %14s %6s %10s\n", db.controller.c_str(), road.c_str(), "Iteration",
                       "f-count", "Best f(x)", "Mean f(x)", "Stall", "Feasible %");
        const IterationCallback cb = [&](const IterationRecord& r, int max_it) {
          if (display == "iter") {
            std::fprintf(stderr, " %9d %9ld %14.6g %14.6g %6d %10.1f%s\n", r.iteration, r.evaluations, r.best, r.mean, r.stall,
                         100.0 * r.feasible_fraction, r.best_violation > 0 ? "  (best infeasible)" : "");
            return;
          }
          if (display != "live") return;
          const double remaining = r.iteration > 0 ? r.elapsed_s * (max_it - r.iteration) / r.iteration : 0.0;
          std::ostringstream os;
          os << "[tune " << db.controller << " " << road << "] iter " << r.iteration << "/" << max_it << "  best "
             << std::setprecision(5) << r.best << (r.best_violation > 0 ? " (infeasible)" : "") << "  feasible "
             << std::setprecision(3) << 100.0 * r.feasible_fraction << " %  elapsed " << format_seconds(r.elapsed_s)
             << "  remaining " << format_seconds(remaining);
          progress.show(os.str());
        };
        roads.push_back(tune_road(base, road, t, cb));
        progress.finish();
        all_feasible = all_feasible && roads.back().feasible;
        std::cerr << "raisc tune " << roads.back().summary << "\n";
      }
    }
    if (!world.root()) return;
    if (world.distributed()) {  // where the work went (docs/scaling.md)
      for (const auto& r : load.ranks) {
        db.provenance["load"]["busy_s_per_rank"].push_back(r.busy_s);
        db.provenance["load"]["tasks_per_rank"].push_back(r.tasks);
      }
      db.provenance["load"]["imbalance_max_over_mean"] = load.imbalance();
    }
    AtomicFileSet files;  // the database and every table, or none of them
    add_tune_files(files, opt->files, db, roads, base.controller.gain_ranges());
    commit_with_provenance(files, opt->workflow.tune.threads);
    if (!all_feasible) exit_code = kExitRunFailed;
  });
}

}  // namespace raisc::cli
