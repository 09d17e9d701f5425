// raisc tune: the Off-line phase (Sect 4.2, Table 2): tune a controller's
// gains per road class, write the controller database, the iteration log and
// Table-2-style summaries.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/control/controller_database.hpp"
#include "core/road/iso8608.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/atomic_file.hpp"
#include "core/stats/sample_summary.hpp"
#include "optimize/tuning/tune_controller.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/paper_reference.hpp"
#include "studies/cli/progress_line.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/cli/scenario_options.hpp"

namespace raisc::cli {

namespace {

struct TuneCliOptions {
  ScenarioOptions scenario;
  std::string roads = "B";
  TuneOptions tune;
  std::string out = "controller_db.yaml";
  std::string log;
  std::string table;
  std::string metrics;
};

std::vector<std::string> split_roads(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string r; std::getline(ss, r, ',');) {
    if (!is_iso8608_class(r)) throw ConfigError("--road " + s + ": '" + r + "' is not an ISO 8608 class A..H");
    out.push_back(r);
  }
  if (out.empty()) throw ConfigError("--road: give at least one class, e.g. --road A,B,C");
  return out;
}

YAML::Node metrics_node(const GainScore& g) {
  YAML::Node n;
  n["objective"] = g.evaluation.objective;
  n["g_stroke"] = g.evaluation.constraints.empty() ? 0.0 : g.evaluation.constraints[0];
  n["g_force"] = g.evaluation.constraints.size() > 1 ? g.evaluation.constraints[1] : 0.0;
  n["g_tire_load"] = g.evaluation.constraints.size() > 2 ? g.evaluation.constraints[2] : 0.0;
  n["feasible"] = g.evaluation.feasible();
  n["status"] = g.evaluation.status;
  return n;
}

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
      "--held-out new realisations against the passive car on the same roads.");
  opt->scenario.add_to(*cmd);
  cmd->remove_option(cmd->get_option("--road"));
  cmd->add_option("--road", opt->roads, "road class(es) to tune for, comma-separated, e.g. A,B,C (default B)");
  cmd->add_option("--optimizer", opt->tune.optimizer, "pso (default) or nlopt:NAME, e.g. nlopt:GN_ISRES, nlopt:LN_COBYLA");
  cmd->add_option("--swarm", opt->tune.pso.swarm, "PSO particles (default 20)")->check(CLI::Range(2, kMaxSwarm));
  cmd->add_option("--iterations", opt->tune.pso.iterations, "PSO iterations incl. the initial swarm (default 100)")
      ->check(CLI::Range(1, kMaxIterations));
  cmd->add_option("--budget", opt->tune.budget, "NLopt evaluations (default swarm x iterations)")
      ->check(CLI::Range(0L, static_cast<long>(kMaxTuneRuns)));
  cmd->add_option("--stall", opt->tune.pso.stall_iterations, "PSO: stop after this many iterations without improvement (0: never)");
  cmd->add_option("--time-budget", opt->tune.pso.time_budget_s, "stop after this wall time [s] (0: none)");
  cmd->add_option("--realisations", opt->tune.realisations, "road realisations in the objective (default 1)")
      ->check(CLI::Range(1, kMaxRealisations));
  cmd->add_option("--held-out", opt->tune.held_out, "held-out realisations for the check (default 3)")
      ->check(CLI::Range(0, kMaxRealisations));
  cmd->add_option("--tune-seed", opt->tune.seed, "tuning seed: optimiser and road realisations derive from it (default 1)");
  cmd->add_option("--threads", opt->tune.threads, "OpenMP threads for the batch evaluation (default all cores)")
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--objective", opt->tune.objective, "rms_body_acc (default) or rms_body_acc_wk");
  cmd->add_option("--out", opt->out, "controller database to write (default controller_db.yaml)");
  cmd->add_option("--log", opt->log, "iteration log CSV");
  cmd->add_option("--table", opt->table, "gains table CSV (parameter, range, ours, paper)");
  cmd->add_option("--metrics", opt->metrics, "per-class metrics CSV (tuning and held-out)");
  cmd->callback([opt, &exit_code] {
    const auto roads = split_roads(opt->roads);
    ConfigSources src;
    ScenarioOptions so = opt->scenario;
    so.road.clear();
    ScenarioConfig base = so.resolve(src);
    if (base.controller.gain_ranges().empty())
      throw ConfigError("--controller " + base.controller.type + ": has no tuned gains (choose hosm, ihosm, ann, skyhook or lqr)");
    if (auto e = opt->tune.validate(); !e.empty()) throw ConfigError(e);
    ControllerDatabase db;
    db.controller = base.controller.type;
    db.description = "tuned by raisc tune";
    YAML::Node prov = provenance_node(opt->tune.threads);
    prov["optimizer"] = opt->tune.optimizer;
    prov["tune_seed"] = opt->tune.seed;
    prov["swarm"] = opt->tune.pso.swarm;
    prov["iterations"] = opt->tune.pso.iterations;
    prov["objective"] = opt->tune.objective;
    prov["realisations"] = opt->tune.realisations;
    prov["held_out"] = opt->tune.held_out;
    prov["scenario"]["speed_kmh"] = base.road.speed_kmh;
    prov["scenario"]["duration_s"] = base.simulation.duration;
    prov["scenario"]["dt_s"] = base.simulation.dt;
    prov["scenario"]["control_period_s"] = base.simulation.control_period;
    prov["scenario"]["settle_time_s"] = base.simulation.settle_time;
    db.provenance = prov;

    std::ostringstream log, table, metrics;
    log << "road,iteration,evaluations,best_objective,best_violation,mean_objective,feasible_fraction,stall,elapsed_s\n";
    table << "controller,road,parameter,range_lo,range_hi,ours,paper\n";
    metrics << "controller,road,optimizer,tune_seed,evaluations,iterations,stop_reason,wall_time_s,tuning_objective,"
               "tuning_max_abs_stroke,tuning_max_abs_force,tuning_max_tire_load_ratio,tuning_feasible,"
               "held_out_rms_body_acc,held_out_rms_ci95,held_out_passive_rms_body_acc,held_out_decrease_pct,"
               "held_out_max_abs_stroke,held_out_max_abs_force,held_out_max_tire_load_ratio,held_out_constraints_ok\n";
    bool all_feasible = true;
    for (const auto& road : roads) {
      ScenarioConfig cfg = base;
      cfg.road.type = "iso";
      cfg.road.road_class = road;
      ProgressLine progress;
      const IterationCallback cb = [&](const IterationRecord& r, int max_it) {
        const double remaining = r.iteration > 0 ? r.elapsed_s * (max_it - r.iteration) / r.iteration : 0.0;
        std::ostringstream os;
        os << "[tune " << db.controller << " " << road << "] iter " << r.iteration << "/" << max_it << "  best "
           << std::setprecision(5) << r.best << (r.best_violation > 0 ? " (infeasible)" : "") << "  feasible "
           << std::setprecision(3) << 100.0 * r.feasible_fraction << " %  elapsed " << format_seconds(r.elapsed_s)
           << "  remaining " << format_seconds(remaining);
        progress.show(os.str());
      };
      const TunedSet t = tune_controller(cfg, opt->tune, cb);
      progress.finish();
      for (const auto& r : t.result.log)
        log << road << ',' << r.iteration << ',' << r.evaluations << ',' << std::setprecision(9) << r.best << ','
            << r.best_violation << ',' << r.mean << ',' << r.feasible_fraction << ',' << r.stall << ',' << r.elapsed_s
            << '\n';
      const auto ranges = cfg.controller.gain_ranges();
      GainSet set;
      set.name = road;
      for (std::size_t i = 0; i < t.keys.size(); ++i) {
        set.gains.emplace_back(t.keys[i], t.gains[i]);
        const auto paper = db.controller == "hosm" ? paper_value({"table2", road, t.keys[i]}) : std::nullopt;
        table << db.controller << ',' << road << ',' << t.keys[i] << ',' << ranges[i].lo << ',' << ranges[i].hi << ','
              << std::setprecision(6) << t.gains[i] << ',';
        if (paper) table << *paper;
        table << '\n';
      }
      // Held-out statistics.
      std::vector<double> ho;
      double ho_stroke = 0, ho_force = 0, ho_sc = 0;
      bool ho_ok = t.held_out.evaluation.ok;
      for (const auto& m : t.held_out.runs) {
        ho.push_back(m.rms_body_acc);
        ho_stroke = std::max(ho_stroke, m.max_abs_stroke);
        ho_force = std::max(ho_force, m.max_abs_force);
        ho_sc = std::max(ho_sc, m.max_tire_load_ratio);
        ho_ok = ho_ok && m.constraints_ok;
      }
      const auto hs = summarize(ho);
      const auto ps = summarize(t.passive_held_out);
      const double dec = ps.mean > 0 ? 100.0 * (1.0 - hs.mean / ps.mean) : 0.0;
      double t_stroke = 0, t_force = 0, t_sc = 0;
      for (const auto& m : t.tuning.runs) {
        t_stroke = std::max(t_stroke, m.max_abs_stroke);
        t_force = std::max(t_force, m.max_abs_force);
        t_sc = std::max(t_sc, m.max_tire_load_ratio);
      }
      all_feasible = all_feasible && t.result.best.feasible();
      std::string stop = t.result.stop_reason;
      for (auto& c : stop)
        if (c == ',') c = ';';
      metrics << db.controller << ',' << road << ',' << opt->tune.optimizer << ',' << opt->tune.seed << ','
              << t.result.evaluations << ',' << t.result.iterations << ',' << stop << ',' << std::setprecision(6)
              << t.result.wall_time_s << ',' << t.tuning.evaluation.objective << ',' << t_stroke << ',' << t_force << ','
              << t_sc << ',' << (t.tuning.evaluation.feasible() ? "true" : "false") << ',' << hs.mean << ','
              << hs.ci95_half << ',' << ps.mean << ',' << dec << ',' << ho_stroke << ',' << ho_force << ',' << ho_sc
              << ',' << (ho_ok ? "true" : "false") << '\n';
      YAML::Node m = metrics_node(t.tuning);
      m["held_out_rms_body_acc"] = hs.mean;
      m["held_out_passive_rms_body_acc"] = ps.mean;
      m["held_out_decrease_pct"] = dec;
      m["held_out_constraints_ok"] = ho_ok;
      set.metrics = m;
      YAML::Node sp;
      sp["stop_reason"] = t.result.stop_reason;
      sp["evaluations"] = t.result.evaluations;
      sp["wall_time_s"] = t.result.wall_time_s;
      for (auto s : t.tuning_seeds) sp["tuning_seeds"].push_back(s);
      for (auto s : t.held_out_seeds) sp["held_out_seeds"].push_back(s);
      set.provenance = sp;
      db.sets.push_back(set);
      std::fprintf(stderr,
                   "raisc tune %s %s: objective %.5g m/s^2 (%s), held-out %.5g vs passive %.5g (%.1f %%), %ld "
                   "evaluations, %s, stop: %s\n",
                   db.controller.c_str(), road.c_str(), t.tuning.evaluation.objective,
                   t.result.best.feasible() ? "feasible" : "INFEASIBLE", hs.mean, ps.mean, dec, t.result.evaluations,
                   format_seconds(t.result.wall_time_s).c_str(), t.result.stop_reason.c_str());
    }
    AtomicFileSet files;  // the database and every table, or none of them
    files.add(opt->out, controller_database_text(db));
    if (!opt->log.empty()) files.add(opt->log, log.str());
    if (!opt->table.empty()) files.add(opt->table, table.str());
    if (!opt->metrics.empty()) files.add(opt->metrics, metrics.str());
    files.commit();
    if (!all_feasible) exit_code = kExitRunFailed;
  });
}

}  // namespace raisc::cli
