#include "optimize/classifier/classifier_training.hpp"

#include "core/config/work_limits.hpp"
#include "core/scenario/controller_data.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "core/classify/frame_features.hpp"
#include "core/classify/mrmr.hpp"
#include "core/config/config_error.hpp"
#include "core/parallel/bytes.hpp"
#include "core/road/harmonic_road.hpp"
#include "core/road/iso8608.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/run_scenario.hpp"

namespace raisc {

namespace {

int class_index(const ClassifierModel& m, char c) {
  for (std::size_t i = 0; i < m.class_names.size(); ++i)
    if (m.class_names[i].size() == 1 && m.class_names[i][0] == c) return static_cast<int>(i);
  return -1;
}

ScenarioConfig with_gain_set(const ScenarioConfig& base, const ControllerDatabase& db, const std::string& set) {
  ScenarioConfig c = base;
  ConfigSources src;
  const GainSet* g = db.find(set);
  if (!g) throw ConfigError(db.file + ": no gain set '" + set + "' (sets: " + db.set_names() + ")");
  apply_gain_set(db, *g, c, src);
  check_valid(c, src);
  return c;
}

/// Runs done of the whole training, reported through cfg.progress.
struct RunCounter {
  const std::function<void(std::size_t, std::size_t)>* report;
  std::size_t done = 0, total = 0;
  void tick() {
#pragma omp critical(raisc_classifier_progress)
    {
      ++done;
      if (report && *report) (*report)(done, total);
    }
  }
};

/// The n closed-loop runs over the threads and, when configured, the MPI
/// ranks, in groups of at most `lanes` runs that share simulator lanes
/// (map_task_groups): group(first, count) gives their bytes. Progress
/// counts this process's runs as their groups end and the rest at the end.
template <class F>
std::vector<std::string> spread_groups(std::size_t n, std::size_t lanes, const ClassifierTrainingConfig& cfg, F&& group,
                                       RunCounter& runs) {
  std::atomic<std::size_t> local{0};
  auto out = map_task_groups(cfg.ranks ? *cfg.ranks : Ranks::self(), n, lanes,
                             cfg.threads > 0 ? cfg.threads : omp_get_max_threads(),
                             [&](std::size_t first, std::size_t count) {
                               auto b = group(first, count);
                               for (std::size_t i = 0; i < count; ++i) ++local, runs.tick();
                               return b;
                             }, cfg.load);
  for (std::size_t k = local; k < n; ++k) runs.tick();
  return out;
}

std::string signal_bytes(const CapturedSignal& s) {
  ByteWriter w;
  w.put<double>(s.rate).put<double>(s.in.speed).put<double>(s.in.filter_rate).put<std::uint64_t>(s.in.size());
  for (double v : s.in.wheel_acc) w.put<double>(v);
  for (double v : s.in.body_acc) w.put<double>(v);
  w.put_text(std::string(s.label.begin(), s.label.end()));
  return w.take();
}

CapturedSignal signal_from_bytes(const std::string& b) {
  ByteReader r(b);
  CapturedSignal s;
  s.rate = r.get<double>();
  s.in.speed = r.get<double>();
  s.in.filter_rate = r.get<double>();
  const auto n = r.get<std::uint64_t>();
  s.in.wheel_acc.resize(n);
  s.in.body_acc.resize(n);
  for (double& v : s.in.wheel_acc) v = r.get<double>();
  for (double& v : s.in.body_acc) v = r.get<double>();
  const std::string l = r.get_text();
  s.label.assign(l.begin(), l.end());
  return s;
}

/// The signals of configurations make(first) .. make(first + count - 1),
/// captured together, as bytes; a failed run throws, as capture_signal.
template <class Make>
std::vector<std::string> capture_group(std::size_t first, std::size_t count, const ClassifierModel& m, Make&& make) {
  std::vector<ScenarioConfig> cfgs;
  for (std::size_t i = first; i < first + count; ++i) cfgs.push_back(make(i));
  std::vector<std::string> bytes;
  for (const CapturedSignal& s : capture_signals(cfgs, m)) {
    if (!s.failure.empty()) throw ConfigError(s.failure);
    bytes.push_back(signal_bytes(s));
  }
  return bytes;
}

/// Features (as the model reads them: speed-scaled) and labels of every complete frame.
void frames_of(const ClassifierModel& m, const CapturedSignal& s, std::vector<std::vector<double>>& x,
               std::vector<int>& y) {
  const int n = m.frame_samples(), hop = m.hop_samples();
  for (long end = n; end <= static_cast<long>(s.in.size()); end += hop) {
    x.push_back(model_features(m, s.in, static_cast<std::size_t>(end)));
    y.push_back(class_index(m, s.label[static_cast<std::size_t>(end - 1)]));
  }
}

/// One excitation of the insensitive index (eq 36): a sine road of class
/// road's amplitude at frequency f1 + (p + 0.5) df under design ctrl.
struct ExcitationJob {
  std::size_t road, ctrl;
  int p;
  double wheel = 0, body = 0;  ///< the run's RMS wheel and body acceleration [m/s^2]
};

/// Runs every job (one sine road each, in lane groups) and fills its RMS
/// wheel and body acceleration.
void measure_excitations(std::vector<ExcitationJob>& jobs, const std::vector<ScenarioConfig>& index_cfg,
                         const std::vector<std::string>& classes, double f1, double df,
                         const ClassifierTrainingConfig& cfg, RunCounter& runs) {
  using Job = ExcitationJob;
  const long excitation_steps = [&] {
    SimulationParams sp = index_cfg[0].simulation;
    sp.duration = cfg.excitation_duration;
    return sp.steps();
  }();
  const auto excitation = spread_groups(jobs.size(), classifier_lane_group(excitation_steps), cfg,
                                        [&](std::size_t first, std::size_t count) {
    std::vector<RoadSignal> roads(count);
    std::vector<std::unique_ptr<QuarterCar>> plants;
    std::vector<std::unique_ptr<Controller>> ctrls;
    std::vector<SimulationSetup> setups;
    for (std::size_t j = first; j < first + count; ++j) {
      const Job& job = jobs[j];
      const ScenarioConfig& c = index_cfg[job.ctrl];
      const double f = f1 + (job.p + 0.5) * df;
      const double a = std::sqrt(2.0 * iso8608_temporal_psd(iso8608_gq0(classes[job.road][0]), f, c.road.speed(),
                                                            c.road.waviness) * df);
      RoadSignal& road = roads[j - first];
      road.dt = 1.0 / c.road.sample_rate;
      const std::size_t n = static_cast<std::size_t>(cfg.excitation_duration * c.road.sample_rate) + 3;
      road.x = synthesize_harmonics({{f, a, 0.0}}, road.dt, n);
      plants.push_back(std::make_unique<QuarterCar>(c.vehicle, c.actuator));
      ctrls.push_back(make_scenario_controller(c.controller, DesignModel{c.vehicle, c.actuator}));
      SimulationSetup su;
      su.plant = plants.back().get();
      su.road = &road;
      su.controller = ctrls.back().get();
      su.sim = c.simulation;
      su.sim.duration = cfg.excitation_duration;
      su.sim.settle_time = 0.5 * cfg.excitation_duration;
      su.limits = c.limits;
      setups.push_back(su);
    }
    std::vector<std::string> bytes;
    for (const SimResult& r : simulate_lanes(setups))
      bytes.push_back(ByteWriter().put<double>(r.metrics.rms_wheel_acc).put<double>(r.metrics.rms_body_acc).take());
    return bytes;
  }, runs);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    ByteReader r(excitation[j]);
    jobs[j].wheel = r.get<double>();
    jobs[j].body = r.get<double>();
  }
}

}  // namespace

std::string speeds_rule(const std::vector<double>& speeds_kmh) {
  for (double v : speeds_kmh)
    if (!(v > 0 && v <= 300)) {
      std::ostringstream os;
      os << "--speeds (speeds): " << v << " km/h: every speed must lie in (0, 300] km/h";
      return os.str();
    }
  return {};
}

std::string designs_rule(const std::vector<std::string>& designs) {
  for (const auto& c : designs)
    if (c.empty() || c.front() == ':' || c.back() == ':')
      return "--controllers (controllers): " + shown_value(c) + ": must be a controller type or TYPE:SET";
  return {};
}

ScenarioConfig with_design(const ScenarioConfig& base, const ControllerDatabase& db, const std::string& spec) {
  try {
    const auto colon = spec.find(':');
    ScenarioConfig c = base;
    c.controller.type = spec.substr(0, colon);
    if (colon != std::string::npos) {
      if (db.controller != c.controller.type)
        throw ConfigError("the controller database " + db.file + " holds " + db.controller + " gains, not " +
                          c.controller.type);
      return with_gain_set(c, db, spec.substr(colon + 1));
    }
    ConfigSources src;
    check_valid(c, src);
    return c;
  } catch (const ConfigError& e) {
    throw ConfigError("controllers: " + shown_value(spec) + ": " + e.what());
  }
}

std::vector<CapturedSignal> capture_signals(const std::vector<ScenarioConfig>& cfgs, const ClassifierModel& m) {
  // Each run's filters and signal, at a fixed address for its observer.
  struct Capture {
    ButterworthLowpass wheel, body;
    long ratio = 1, k = 0;
    CapturedSignal out;
    Capture(const ClassifierModel& m, double fs, long ratio)
        : wheel(m.filter_order, m.cutoff, fs), body(m.filter_order, m.cutoff, fs), ratio(ratio) {}
  };
  std::vector<std::unique_ptr<Capture>> caps(cfgs.size());
  std::vector<CapturedSignal> out(cfgs.size());
  std::vector<std::unique_ptr<PreparedRun>> runs;
  std::vector<std::size_t> of_run;
  for (std::size_t i = 0; i < cfgs.size(); ++i) {
    const ScenarioConfig& cfg = cfgs[i];
    try {
      if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
      const double fs = 1.0 / cfg.simulation.dt;
      const long ratio = std::lround(fs / m.rate);
      if (ratio < 1 || std::abs(ratio * m.rate - fs) > 1e-6 * fs)
        throw ConfigError("classifier rate " + std::to_string(m.rate) + " Hz must divide the simulation rate " +
                          std::to_string(fs) + " Hz");
      auto run = prepare_run(cfg);
      auto c = std::make_unique<Capture>(m, fs, ratio);
      c->out.rate = m.rate;
      c->out.in.speed = cfg.road.speed();
      c->out.in.filter_rate = fs;
      run->setup.on_step = [p = c.get()](double, double ab, double aw, char cls) {
        const double yw = p->wheel.step(aw), yb = p->body.step(ab);
        if (p->k++ % p->ratio == 0) {
          p->out.in.wheel_acc.push_back(yw);
          p->out.in.body_acc.push_back(yb);
          p->out.label.push_back(cls);
        }
      };
      caps[i] = std::move(c);
      runs.push_back(std::move(run));
      of_run.push_back(i);
    } catch (const ConfigError& e) {
      out[i].failure = e.what();
    }
  }
  run_prepared(runs);
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const SimResult& r = runs[j]->run.result;
    CapturedSignal& s = out[of_run[j]];
    if (r.status != SimStatus::ok) {
      s.failure = "classifier data run diverged: " + r.message;
      continue;
    }
    s = std::move(caps[of_run[j]]->out);
    s.constraints_ok = r.metrics.constraints_ok;
    s.max_tire_load_ratio = r.metrics.max_tire_load_ratio;
  }
  return out;
}

CapturedSignal capture_signal(const ScenarioConfig& cfg, const ClassifierModel& m) {
  CapturedSignal s = std::move(capture_signals({cfg}, m)[0]);
  if (!s.failure.empty()) throw ConfigError(s.failure);
  return s;
}

std::size_t classifier_lane_group(long steps) {
  constexpr double kTableDoubles = 33554432.0;  // 2^25 doubles, 256 MB
  const double per_run = 2.0 * static_cast<double>(steps) + 3.0;
  return static_cast<std::size_t>(std::clamp(std::floor(kTableDoubles / per_run), 1.0, static_cast<double>(lane_count())));
}

DatasetScore evaluate_classifier(const ClassifierModel& m, const CapturedSignal& s, const std::string& name) {
  DatasetScore d;
  d.name = name;
  for (const auto& o : classify_frames(m, s.in)) {
    const std::size_t idx = std::min(s.label.size() - 1, static_cast<std::size_t>(std::lround(o.t * m.rate)) - 1);
    d.truth.push_back(class_index(m, s.label[idx]));
    d.predicted.push_back(o.has_output() ? o.cls : -1);
    d.probabilities.push_back(o.probabilities);
    d.times.push_back(o.t);
  }
  d.score = score_classification(d.truth, d.predicted, static_cast<int>(m.class_names.size()));
  return d;
}

std::string ClassifierTrainingConfig::validate() const {
  if (auto e = model.validate(); !e.empty()) return e;
  try {
    make_wavelet(model.wavelet);
  } catch (const ConfigError& e) {
    return std::string("--wavelet (wavelet): ") + e.what();
  }
  auto seconds = [&](const char* name, double v) -> std::string {
    std::ostringstream os;
    os << name << " = " << v;
    if (!(std::isfinite(v) && v > 0)) return os.str() + ": must be a finite number > 0 s";
    if (v < model.frame) return os.str() + ": must be at least one frame (" + std::to_string(model.frame) + " s)";
    return work_limit_message(name, v, kMaxClassifierSeconds, 0, 1e-4);
  };
  if (auto e = seconds("--train-duration (train_duration)", train_duration); !e.empty()) return e;
  if (auto e = seconds("--test-duration (test_duration)", test_duration); !e.empty()) return e;
  if (auto e = seconds("validation_segment", validation_segment); !e.empty()) return e;
  if (feature_count < 1)
    return "--features (features) = " + std::to_string(feature_count) + ": must be >= 1 (features selected by mRMR)";
  if (feature_case != "insensitive" && feature_case != "all" && feature_case != "time")
    return "--feature-case (feature_case) = " + shown_value(feature_case) + ": must be insensitive, all or time";
  if (!force_signal.empty() && force_signal != "wheel_acc" && force_signal != "body_acc")
    return "--signal = " + shown_value(force_signal) + ": must be wheel_acc or body_acc";
  if (auto e = threads_rule(threads); !e.empty()) return e;
  if (auto e = speeds_rule(speeds); !e.empty()) return e;
  if (!(speed_reference >= 0 && speed_reference <= 300))
    return "--speed-reference (speed_reference): must lie in [0, 300] km/h (0: features not scaled)";
  if (auto e = designs_rule(controllers); !e.empty()) return e;
  if (model.method == "iso_psd" && (!controllers.empty() || !speeds.empty() || speed_reference > 0))
    return "--method iso_psd (method): speeds, controllers and speed_reference are training options; an iso_psd "
           "model is not trained";
  const double per_class = static_cast<double>(std::max<std::size_t>(1, speeds.size()) *
                                              std::max<std::size_t>(1, controllers.size())) * train_duration;
  if (auto e = work_limit_message("--train-duration x speeds x controllers", per_class, kMaxClassifierSeconds, 0, 1e-4);
      !e.empty())
    return e;
  return {};
}

namespace {

/// The testing set (every road class under every index set) and the A-B-C
/// validation run with the middle set, scored with `m`.
void test_and_validate(const ClassifierTrainingConfig& cfg, const ClassifierModel& m,
                       const std::vector<std::string>& classes, const std::vector<std::string>& sets,
                       const std::vector<ScenarioConfig>& ctrl_cfg, RunCounter& runs, ClassifierTrainingReport& rep) {
  const std::size_t S = sets.size();
  auto test_cfg = [&](std::size_t i) {
    const std::size_t r = i / S, c = i % S;
    ScenarioConfig s = ctrl_cfg[c];
    s.road.type = "iso";
    s.road.road_class = classes[r];
    s.simulation.duration = cfg.test_duration;
    s.simulation.seed = derive_seed(cfg.seed, "classifier-test", i);
    return s;
  };
  const auto test_signals =
      spread_groups(classes.size() * S, classifier_lane_group(test_cfg(0).simulation.steps()), cfg,
                    [&](std::size_t first, std::size_t count) { return capture_group(first, count, m, test_cfg); }, runs);
  std::vector<DatasetScore> tests(test_signals.size());
  map_tasks(Ranks::self(), tests.size(), cfg.threads > 0 ? cfg.threads : omp_get_max_threads(), [&](std::size_t i) {
    tests[i] = evaluate_classifier(m, signal_from_bytes(test_signals[i]), classes[i / S] + "-" + sets[i % S]);
    return std::string();
  });
  for (std::size_t i = 0; i < tests.size(); ++i)
    rep.seeds.push_back({"test-" + tests[i].name, road_seed_of(derive_seed(cfg.seed, "classifier-test", i))});
  const int K = static_cast<int>(m.class_names.size());
  DatasetScore all;
  all.name = "all";
  for (const auto& t : tests) {
    all.truth.insert(all.truth.end(), t.truth.begin(), t.truth.end());
    all.predicted.insert(all.predicted.end(), t.predicted.begin(), t.predicted.end());
    all.probabilities.insert(all.probabilities.end(), t.probabilities.begin(), t.probabilities.end());
  }
  all.score = score_classification(all.truth, all.predicted, K);
  rep.roc = one_vs_rest_roc(all.truth, all.probabilities, K);
  rep.tests = tests;
  rep.tests.push_back(all);
  ScenarioConfig v = ctrl_cfg[S / 2];
  v.road.type = "sequence";
  v.road.sequence.clear();
  for (const auto& c : classes) v.road.sequence.push_back({c, cfg.validation_segment});
  v.simulation.duration = cfg.validation_segment * static_cast<double>(classes.size());
  v.simulation.seed = derive_seed(cfg.seed, "classifier-validation");
  rep.validation = evaluate_classifier(m, capture_signal(v, m), "validation");
  runs.tick();
  rep.seeds.push_back({"validation", road_seed_of(v.simulation.seed)});
}

}  // namespace

ClassifierModel train_road_classifier(const ClassifierTrainingConfig& given, ClassifierTrainingReport& rep) {
  const auto t0 = std::chrono::steady_clock::now();
  // A half or full car's classifier reads one corner (its wheel and the
  // body over it): it is trained on the front corner as its quarter car
  // (VehicleParams::corner_car; docs/vehicle.md "RAISC on the car").
  ClassifierTrainingConfig cfg = given;
  if (given.base.vehicle.layout != VehicleLayout::quarter) cfg.base.vehicle = given.base.vehicle.corner_car(0);
  if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
  ClassifierModel m = cfg.model;
  if (cfg.gains.controller != "hosm" && cfg.gains.controller != cfg.base.controller.type)
    throw ConfigError(cfg.gains.file + ": gains for " + cfg.gains.controller);
  const std::vector<std::string> classes = m.class_names;
  // The index's and the testing set's controller sets C_i: the classes with
  // a gain set (the paper: A, B, C); the middle one is the reference of eq (37).
  std::vector<std::string> sets;
  for (const auto& c : classes)
    if (cfg.gains.find(c)) sets.push_back(c);
  if (sets.size() < 2)
    throw ConfigError(cfg.gains.file + ": needs a gain set for at least two of the classes " + [&] {
      std::string t;
      for (const auto& c : classes) t += (t.empty() ? "" : ", ") + c;
      return t;
    }() + " (sets: " + cfg.gains.set_names() + ")");
  const std::size_t S = sets.size(), ref = S / 2;
  std::vector<ScenarioConfig> ctrl_cfg;
  for (const auto& c : sets) ctrl_cfg.push_back(with_gain_set(cfg.base, cfg.gains, c));
  // Training designs and speeds.
  std::vector<std::string> designs = cfg.controllers;
  std::vector<ScenarioConfig> design_cfg;
  for (const auto& d : designs) design_cfg.push_back(with_design(cfg.base, cfg.gains, d));
  if (designs.empty()) {
    designs.push_back("hosm:" + sets[ref]);
    design_cfg.push_back(ctrl_cfg[ref]);
  }
  std::vector<double> speeds = cfg.speeds.empty() ? std::vector<double>{cfg.base.road.speed_kmh} : cfg.speeds;
  m.speed_min = *std::min_element(speeds.begin(), speeds.end());
  m.speed_max = *std::max_element(speeds.begin(), speeds.end());

  if (m.method == "iso_psd") {  // no training: the vehicle's model, then the same testing set
    m = iso_psd_model(cfg.base.vehicle.sprung_mass, cfg.base.vehicle.unsprung_mass, cfg.base.vehicle.tire_stiffness, m);
    m.speed_min = m.speed_max = 0;  // valid at any speed the spatial band allows
    RunCounter runs{&cfg.progress, 0, classes.size() * S + 1};
    test_and_validate(cfg, m, classes, sets, ctrl_cfg, runs, rep);
    rep.train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return m;
  }
  m.speed_reference = cfg.speed_reference;
  const int levels = m.levels;
  const double width = 0.5 * m.rate / static_cast<double>(1 << levels);

  // 1. Insensitive index (eq 36-39).
  const int P = cfg.excitation_frequencies;
  const double f1 = cfg.base.road.f_min, f2 = cfg.base.road.f_max, df = (f2 - f1) / P;
  using Job = ExcitationJob;
  // The index's designs: the gain sets (the paper), or every training design
  // when the training names them (bands insensitive to all of them).
  const bool over_designs = !cfg.controllers.empty();
  const std::vector<ScenarioConfig>& index_cfg = over_designs ? design_cfg : ctrl_cfg;
  const std::size_t SI = index_cfg.size();
  std::vector<Job> jobs;
  for (std::size_t r = 0; r < classes.size(); ++r)
    for (std::size_t c = 0; c < SI; ++c)
      for (int p = 0; p < P; ++p) jobs.push_back({r, c, p});
  const std::size_t records = classes.size() * speeds.size() * designs.size();
  // Runs: the excitations, the training records, the test pairs and the validation run.
  RunCounter runs{&cfg.progress, 0, jobs.size() + records + classes.size() * S + 1};  // jobs: classes x SI x P
  measure_excitations(jobs, index_cfg, classes, f1, df, cfg, runs);
  const int nodes = static_cast<int>(std::floor(f2 / width));
  // theta of eq (37) over the gain sets: |1 - mean over the other sets of
  // sum Gamma_i / sum Gamma_ref| (for the paper's A, B, C: |1 - 0.5 Gamma_A /
  // Gamma_B - 0.5 Gamma_C / Gamma_B|). Over the training designs (which
  // have no middle reference, and whose deviations the paper's signed mean
  // would let cancel): the coefficient of variation of sum Gamma_i.
  auto theta = [&](const std::string& sig, std::size_t road, int k) {
    std::vector<double> sum(SI, 0.0);
    int cnt = 0;
    for (const auto& j : jobs) {
      if (j.road != road) continue;
      const double f = f1 + (j.p + 0.5) * df;
      if (f < k * width || f >= (k + 1) * width) continue;
      sum[j.ctrl] += sig == "wheel_acc" ? j.wheel : j.body;
      cnt += j.ctrl == 0;
    }
    if (over_designs) {
      double mean = 0, var = 0;
      for (double v : sum) mean += v / static_cast<double>(SI);
      for (double v : sum) var += (v - mean) * (v - mean) / static_cast<double>(SI);
      return cnt == 0 || mean <= 0 ? -1.0 : std::sqrt(var) / mean;
    }
    if (cnt == 0 || sum[ref] <= 0) return -1.0;
    double t = 1.0;
    for (std::size_t c = 0; c < S; ++c)
      if (c != ref) t -= sum[c] / sum[ref] / static_cast<double>(S - 1);
    return std::abs(t);
  };
  std::map<std::string, std::vector<std::pair<double, int>>> ranking;  // signal -> (mean theta, k)
  for (const std::string sig : {"wheel_acc", "body_acc"}) {
    for (int k = 0; k < nodes; ++k) {
      const std::string path = packet_path_for_frequency_index(k, levels);
      double mean = 0;
      bool ok = true;
      for (std::size_t r = 0; r < classes.size(); ++r) {
        const double th = theta(sig, r, k);
        if (th < 0) ok = false;
        const bool adm = k * width >= 3.0 / m.frame - 1e-9;
        rep.index.push_back({sig, classes[r], path, k * width, (k + 1) * width, th, adm});
        mean += th / static_cast<double>(classes.size());
      }
      if (ok && k * width >= 3.0 / m.frame - 1e-9) ranking[sig].push_back({mean, k});
    }
    auto& v = ranking[sig];
    std::stable_sort(v.begin(), v.end());
    if (v.size() < 3) throw ConfigError("insensitive index: fewer than 3 admissible bands (eq 38) for " + sig);
  }
  auto gamma_of = [&](const std::string& sig) {
    const auto& v = ranking[sig];
    return (v[0].first + v[1].first + v[2].first) / 3.0;
  };
  rep.gamma_wheel = gamma_of("wheel_acc");
  rep.gamma_body = gamma_of("body_acc");
  m.signal = !cfg.force_signal.empty() ? cfg.force_signal : (rep.gamma_wheel <= rep.gamma_body ? "wheel_acc" : "body_acc");
  rep.bands.clear();
  for (int i = 0; i < 3; ++i) rep.bands.push_back(packet_path_for_frequency_index(ranking[m.signal][static_cast<std::size_t>(i)].second, levels));

  // 2. Candidate features for the feature case.
  if (cfg.feature_case == "insensitive") m.bands = rep.bands;
  else if (cfg.feature_case == "all") {
    m.bands.clear();
    for (int k = 0; k < nodes; ++k) m.bands.push_back(packet_path_for_frequency_index(k, levels));
  } else if (cfg.feature_case == "time") m.bands.clear();
  else throw ConfigError("feature case '" + cfg.feature_case + "': must be insensitive, all or time");
  m.feature_names = feature_names(m.bands);

  // Training set: each class at each speed under each design.
  const std::size_t D = designs.size(), V = speeds.size();
  auto record_name = [&](std::size_t i) {
    const std::size_t c = i % classes.size(), sd = i / classes.size();
    std::string n = "train-" + classes[c];
    if (V * D > 1) {
      std::ostringstream os;
      os << "@" << speeds[sd / D] << "kmh/" << designs[sd % D];
      n += os.str();
    }
    return n;
  };
  auto train_cfg = [&](std::size_t i) {
    const std::size_t c = i % classes.size(), sd = i / classes.size();
    ScenarioConfig s = design_cfg[sd % D];
    s.road.type = "iso";
    s.road.road_class = classes[c];
    s.road.speed_kmh = speeds[sd / D];
    s.simulation.duration = cfg.train_duration;
    s.simulation.seed = derive_seed(cfg.seed, "classifier-train", i);
    return s;
  };
  std::vector<CapturedSignal> train;
  for (const auto& b : spread_groups(records, classifier_lane_group(train_cfg(0).simulation.steps()), cfg,
                                     [&](std::size_t first, std::size_t count) {
                                       return capture_group(first, count, m, train_cfg);
                                     }, runs))
    train.push_back(signal_from_bytes(b));
  for (std::size_t i = 0; i < records; ++i)
    rep.seeds.push_back({record_name(i), road_seed_of(derive_seed(cfg.seed, "classifier-train", i))});
  std::vector<std::vector<double>> X;
  std::vector<int> Y;
  for (const auto& s : train) frames_of(m, s, X, Y);
  const int count = std::min<int>(cfg.feature_count, static_cast<int>(m.feature_names.size()));
  m.selected = mrmr_select(X, Y, count, cfg.mrmr_bins);
  rep.selected_features.clear();
  for (int i : m.selected) rep.selected_features.push_back(m.feature_names[static_cast<std::size_t>(i)]);
  std::vector<std::vector<double>> Xs;
  m.feature_lo.assign(m.selected.size(), INFINITY);
  m.feature_hi.assign(m.selected.size(), -INFINITY);
  for (const auto& row : X) {
    std::vector<double> r;
    for (int i : m.selected) r.push_back(row[static_cast<std::size_t>(i)]);
    for (std::size_t k = 0; k < r.size(); ++k) {
      m.feature_lo[k] = std::min(m.feature_lo[k], r[k]);
      m.feature_hi[k] = std::max(m.feature_hi[k], r[k]);
    }
    Xs.push_back(r);
  }
  const double sigma = choose_pnn_sigma(Xs, Y, static_cast<int>(classes.size()), 5, &rep.cv_accuracy);
  m.pnn = Pnn::train(Xs, Y, static_cast<int>(classes.size()), sigma);

  // 3. Testing: every road under every set; validation A-B-C with the middle set.
  test_and_validate(cfg, m, classes, sets, ctrl_cfg, runs, rep);
  rep.train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

}  // namespace raisc
