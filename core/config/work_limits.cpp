#include "core/config/work_limits.hpp"

#include <cmath>
#include <sstream>

#include "core/config/config_error.hpp"

namespace raisc {

const std::vector<WorkLimit>& work_limits() {
  static const std::vector<WorkLimit> v = {
      {"threads", kMaxThreads, "--threads of run, tune, train-classifier, compare-optimizers", "one OpenMP thread each"},
      {"YAML file size [bytes]", static_cast<double>(kMaxYamlBytes), "--config, study files, includes, controller databases, classifier models", "held in memory while parsed"},
      {"YAML nesting depth", kMaxYamlDepth, "every YAML input", "stack depth of the loaders"},
      {"YAML nodes (aliases expanded)", static_cast<double>(kMaxYamlNodes), "every YAML input", "visits of the strict key checks"},
      {"CSV file size [bytes]", static_cast<double>(kMaxCsvBytes), "road profiles, bench records, recorded signals", "about the same again in memory"},
      {"cases per stage", static_cast<double>(kMaxStageCases), "sweep grid x zip x random.count x replicates", "one closed-loop run and about 200 bytes of table each"},
      {"steps per run", kMaxStepsPerRun, "simulation.duration / simulation.dt", "about 0.1-0.3 us of CPU each"},
      {"trace rows", kMaxTraceRows, "simulate --trace: duration / dt / trace_decimation", "about 150 bytes of memory and CSV each"},
      {"PSO particles", kMaxSwarm, "tune --swarm, tune stage swarm", "one closed-loop run per iteration each"},
      {"PSO iterations", kMaxIterations, "tune --iterations, tune stage iterations", "one swarm of runs each"},
      {"closed-loop runs per tuning", kMaxTuneRuns, "swarm x iterations (or budget) x realisations", "one closed-loop run each"},
      {"road realisations", kMaxRealisations, "--realisations, --held-out, realisations, held_out", "one closed-loop run per evaluation each"},
      {"bench samples", kMaxBenchSamples, "bench-data --record x --sample-rate", "32 bytes of memory and about 80 bytes of CSV each"},
      {"fit sub-steps", kMaxFitSubsteps, "fit-actuator: record length / max_step (and the valve term's stiffness)", "56 bytes of memory each, RK4 steps of every evaluation"},
      {"design samples", kMaxDesignSamples, "design-bench --max-samples, a fit stage's max_samples", "one Jet RK4 sub-step per 2.5e-4 s of record for each PSO evaluation"},
      {"classifier data seconds", kMaxClassifierSeconds, "--train-duration, --test-duration, validation_segment", "simulated seconds per class or pair"},
      {"preview points", kMaxPreviewPoints, "preview.horizon_s, preview.horizon_m over simulation.control_period", "two doubles a point and a lane, one multiply-add a point per controller sample"},
  };
  return v;
}

std::string threads_rule(int threads) {
  if (threads >= 0 && threads <= kMaxThreads) return {};
  return "--threads = " + std::to_string(threads) + ": must lie in [0, " + std::to_string(kMaxThreads) + "] (0: all cores)";
}

void check_work_limit(const std::string& what, double value, double limit, double unit_bytes, double unit_seconds) {
  if (auto e = work_limit_message(what, value, limit, unit_bytes, unit_seconds); !e.empty()) throw ConfigError(e);
}

std::string work_limit_message(const std::string& what, double value, double limit, double unit_bytes,
                               double unit_seconds) {
  if (value <= limit) return {};
  std::ostringstream os;
  os.precision(4);
  os << what << " = " << value << ": must be <= " << limit;
  std::string cost;
  if (unit_bytes > 0) {
    const double gb = value * unit_bytes / 1e9;
    std::ostringstream c;
    c.precision(3);
    c << "about " << gb << " GB";
    cost = c.str();
  }
  if (unit_seconds > 0) {
    const double h = value * unit_seconds / 3600.0;
    std::ostringstream c;
    c.precision(3);
    c << (cost.empty() ? "about " : " and ") << h << " CPU hours";
    cost += c.str();
  }
  if (!cost.empty()) os << " (it would take " << cost << ")";
  os << "; 'raisc limits' lists every limit";
  return os.str();
}

}  // namespace raisc
