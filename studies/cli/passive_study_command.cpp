// raisc passive-study: the passive car (spring and damper, actuator absent)
// on ISO classes A, B, C and the A-B-C sequence, over several road
// realisations, beside the exact linear (k_n = 0) answer and the paper's
// Table 4 passive column.
#include <omp.h>

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/csv_row.hpp"
#include "core/model/linear_passive_response.hpp"
#include "core/parallel/bytes.hpp"
#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/road/harmonic_road.hpp"
#include "core/road/road_config.hpp"
#include "core/scenario/metric_columns.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/stats/sample_summary.hpp"
#include "core/config/work_limits.hpp"
#include "core/config/config_error.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/workflow/paper_reference.hpp"
#include "studies/cli/scenario_options.hpp"

namespace raisc::cli {

namespace {
struct PassiveStudyOptions {
  ScenarioOptions scenario;
  std::string out_dir = "results/passive";
  int realisations = 8;
  int threads = 0;
};
}  // namespace

void add_passive_study(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<PassiveStudyOptions>();
  opt->scenario.duration = 60.0;
  CLI::App* cmd = app.add_subcommand(
      "passive-study",
      "Passive car on ISO 8608 classes A, B, C (--duration each, default 60 s) and the A-B-C\n"
      "sequence (10 s per class):\n"
      "mean and 95 % CI over road realisations of RMS body acceleration [m/s^2],\n"
      "stroke [m], S_c [-], beside the exact linear (k_n = 0) RMS and the paper's\n"
      "Table 4 passive column. Writes OUT/passive.csv.");
  opt->scenario.add_to(*cmd, ScenarioOptions::kSpeed | ScenarioOptions::kDuration | ScenarioOptions::kSeed);
  cmd->add_option("--out", opt->out_dir, "output directory (default results/passive)");
  cmd->add_option("--realisations", opt->realisations, "road realisations per class (default 8)")
      ->check(CLI::Range(1, kMaxRealisations));
  cmd->add_option("--threads", opt->threads, "OpenMP threads (default: all cores)")->check(CLI::Range(0, kMaxThreads));
  cmd->callback([opt, &exit_code] {
    ConfigSources src;
    const ScenarioConfig base = opt->scenario.resolve(src);
    if (base.vehicle.layout != VehicleLayout::quarter)
      throw ConfigError(std::string("vehicle.layout = ") + to_string(base.vehicle.layout) +
                        ": passive-study is the paper's quarter car beside its exact answer and the paper's; a half or "
                        "full car's passive runs are a simulate stage (studies/vehicle.yaml)");
    const std::vector<std::string> roads = {"A", "B", "C", "All"};
    const int k = opt->realisations;
    // Every case and its seed fixed on the main thread, results by index:
    // the file does not depend on the thread count.
    std::vector<ScenarioConfig> cases;
    for (const auto& r : roads)
      for (int i = 0; i < k; ++i) {
        ScenarioConfig c = base;
        c.controller.type = "passive";
        if (r == "All") {
          c.road.type = "sequence";
          c.road.sequence = {{"A", 10.0}, {"B", 10.0}, {"C", 10.0}};
          c.simulation.duration = 30.0;
        } else {
          c.road.type = "iso";
          c.road.road_class = r;
        }
        c.simulation.seed = derive_seed(base.simulation.seed, "realisation", static_cast<std::uint64_t>(i));
        cases.push_back(c);
      }
    // Each case a task of the pool; its outcome and exact RMS come back as bytes.
    const int threads = opt->threads > 0 ? opt->threads : omp_get_max_threads();
    const std::vector<std::string> bytes = map_tasks(Ranks::self(), cases.size(), threads, [&](std::size_t i) {
      const ScenarioRun run = run_scenario(cases[i]);
      double exact = 0.0;
      if (cases[i].road.type == "iso") {
        const HarmonicRoadSpec spec = harmonic_spec(cases[i].road, cases[i].road.road_class[0]);
        Rng rng(run.road_seed);
        VehicleParams lin = cases[i].vehicle;
        lin.spring_cubic = 0.0;
        exact = linear_passive_rms(lin, iso8608_harmonics(spec, rng)).body_acc;
      }
      ByteWriter w;
      put_run_outcome(w, run.result);
      w.put(exact);
      return w.take();
    });
    std::vector<ScenarioRun> runs(cases.size());
    std::vector<double> exact(cases.size(), 0.0);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      ByteReader r(bytes[i]);
      runs[i].result = get_run_outcome(r);
      exact[i] = r.get<double>();
    }
    std::ostringstream os;
    os << std::setprecision(6);
    os << "controller,road,realisations,duration_s,speed_kmh,rms_body_acc_m_s2,rms_body_acc_m_s2_ci95,"
          "rms_body_acc_wk_m_s2,max_abs_stroke_m,max_tire_load_ratio,constraints_ok,status,"
          "linear_exact_rms_body_acc_m_s2,paper_rms_body_acc_m_s2,base_seed\n";
    bool all_ok = true;
    for (std::size_t r = 0; r < roads.size(); ++r) {
      std::vector<double> acc, wk, ex;
      double max_stroke = 0, max_tlr = 0;
      bool ok = true, statuses_ok = true;
      for (int i = 0; i < k; ++i) {
        const auto& run = runs[r * k + i];
        acc.push_back(run.result.metrics.rms_body_acc);
        wk.push_back(run.result.metrics.rms_body_acc_wk);
        ex.push_back(exact[r * k + i]);
        max_stroke = std::max(max_stroke, run.result.metrics.max_abs_stroke);
        max_tlr = std::max(max_tlr, run.result.metrics.max_tire_load_ratio);
        ok = ok && run.result.metrics.constraints_ok;
        statuses_ok = statuses_ok && run.result.status == SimStatus::ok;
      }
      all_ok = all_ok && statuses_ok;
      const auto s = summarize(acc);
      const auto paper = paper_value({"table4", "passive", roads[r]});
      os << "passive," << roads[r] << ',' << k << ',' << cases[r * k].simulation.duration << ','
         << base.road.speed_kmh << ',' << csv_number(s.mean, 6) << ',' << csv_number(s.ci95_half, 6) << ',' << summarize(wk).mean << ','
         << max_stroke << ',' << max_tlr << ',' << (ok ? "true" : "false") << ','
         << (statuses_ok ? "ok" : "failed") << ',';
      if (roads[r] != "All") os << summarize(ex).mean;
      os << ',';
      if (paper) os << *paper;
      os << ',' << seed_text(base.simulation.seed) << '\n';
    }
    const std::string path = opt->out_dir + "/passive.csv";
    AtomicFileSet files;
    files.add(path, os.str());
    commit_with_provenance(files, opt->threads);
    std::cerr << "raisc: wrote " << path << "\n" << os.str();
    if (!all_ok) exit_code = kExitRunFailed;
  });
}

}  // namespace raisc::cli
