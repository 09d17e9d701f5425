// raisc pareto: an adapter over the pareto workflow (studies/workflow/pareto_workflow.hpp):
// the scenario flags, the workflow's keys as flags, and where its files go.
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
#include "studies/workflow/pareto_workflow.hpp"

namespace raisc::cli {

namespace {

struct ParetoCliOptions {
  ScenarioOptions scenario;
  ParetoWorkflowOptions workflow;
  ParetoFiles files{"pareto_front.csv", "", ""};
};

}  // namespace

void add_pareto(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ParetoCliOptions>();
  opt->scenario.duration = 10.0;
  CLI::App* cmd = app.add_subcommand(
      "pareto",
      "The Pareto front of a design's gains per road class by NSGA-II (pagmo2), e.g.\n"
      "  raisc pareto --controller hosm --road C --objectives rms_body_acc,max_tire_load_ratio --out front.csv\n"
      "beside the passive car on the same roads, with its hypervolume; --model h2 gives the reference\n"
      "front (LQR with an ideal force actuator, closed form). The limits not named as objectives stay\n"
      "constraints. The same keys are a study's pareto: section (docs/tuning.md 'Pareto fronts').");
  opt->scenario.add_to(*cmd, ScenarioOptions::kAll & ~ScenarioOptions::kRoad & ~ScenarioOptions::kGains);
  FieldRegistry reg;
  opt->workflow.describe(reg);
  auto flags = OptionFlags::add(*cmd, reg, [opt] { return opt->workflow.validate(); });
  cmd->add_option("--threads", opt->workflow.threads, "OpenMP threads for the batch evaluation (default all cores)")
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--out", opt->files.front, "front CSV to write, one row per non-dominated point (default pareto_front.csv)");
  cmd->add_option("--summary", opt->files.summary, "summary CSV: per road class the points, the passive point, the hypervolume");
  cmd->add_option("--log", opt->files.log, "generation log CSV");
  cmd->callback([opt, flags, &exit_code] {
    flags->apply();
    check_outputs_apart({{"--out", opt->files.front}, {"--summary", opt->files.summary}, {"--log", opt->files.log}});
    if (opt->workflow.model != "h2" && opt->scenario.controller.empty() && opt->scenario.config_file.empty())
      throw ConfigError("--controller is required: the design whose front is computed (one of " +
                        joined(tuned_controller_types()) + "), or --model h2 for the reference front");
    ConfigSources src;
    ScenarioOptions so = opt->scenario;
    so.road.clear();
    const ScenarioConfig base = so.resolve(src);
    if (opt->workflow.model != "h2" && base.controller.gain_ranges().empty())
      throw ConfigError("--controller " + base.controller.type + ": has no tuned gains (choose one of " +
                        joined(tuned_controller_types()) + ")");
    // Under mpirun every rank runs the same NSGA-II, each generation's runs
    // spread over them; the root alone prints and writes.
    const Ranks& world = Ranks::world();
    LoadReport load;
    ParetoWorkflowOptions o = opt->workflow;
    o.ranks = &world;
    o.load = &load;
    std::vector<FrontRoad> roads;
    bool all_found = true;
    const bool live = world.root() && isatty(2);
    if (!live) {  // no display follows one front: every road side by side, the summaries in road order at the end
      roads = pareto_roads(base, o.roads, o, {});
      for (const auto& f : roads) {
        if (world.root()) std::cerr << "raisc pareto " << f.summary << "\n";
        all_found = all_found && f.found;
      }
    } else {  // the display follows each front: one road at a time
      for (const auto& road : o.roads) {
        ProgressLine progress;
        const GenerationCallback cb = [&](int g, long evals, std::size_t points) {
          std::ostringstream os;
          os << "[pareto " << base.controller.type << " " << road << "] generation " << g << "/" << o.nsga2.generations
             << "  evaluations " << evals << "  front " << points;
          progress.show(os.str());
        };
        roads.push_back(pareto_road(base, road, o, cb));
        progress.finish();
        all_found = all_found && roads.back().found;
        std::cerr << "raisc pareto " << roads.back().summary << "\n";
      }
    }
    if (!world.root()) return;
    AtomicFileSet files;  // every file, or none of them
    add_pareto_files(files, opt->files, o, roads);
    commit_with_provenance(files, o.threads);
    if (!all_found) exit_code = kExitRunFailed;
  });
}

}  // namespace raisc::cli
