#include "tests/fuzz/fuzz_targets.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>

#include "core/classify/road_classifier.hpp"
#include "core/config/config_error.hpp"
#include "core/scenario/yaml_config.hpp"
#include "core/scenario/controller_database.hpp"
#include "core/io/csv_reader.hpp"
#include "core/random/rng.hpp"
#include "optimize/fitting/bench_record.hpp"
#include "studies/workflow/fit_workflow.hpp"
#include "studies/runner/study_runner.hpp"
#include "studies/runner/study_spec.hpp"

namespace raisc::fuzz {

const std::vector<TargetInfo>& targets() {
  static const std::vector<TargetInfo> v = {
      {Target::config, "config", {"results/actuator/bench_fit_actuator.yaml"}},
      {Target::study,
       "study",
       {"studies/paper.yaml", "studies/examples/passive_grid.yaml", "studies/examples/road_monte_carlo.yaml",
        "studies/examples/tune_then_evaluate.yaml"}},
      {Target::controller_database, "controller_database", {"studies/gains/paper_table2.yaml"}},
      {Target::classifier_model, "classifier_model", {"results/paper/classifier_lambda_1.yaml", "results/paper/classifier_iso_psd.yaml"}},
      {Target::numeric_csv, "numeric_csv", {"results/paper/t4_ann_psd.csv", "results/paper/t4_lqr_psd.csv"}},
      {Target::bench_csv, "bench_csv", {"results/actuator/bench_fit_default_bench.csv"}},
      {Target::bench_design, "bench_design", {"results/actuator/bench_fit_design.yaml"}},
  };
  return v;
}

namespace {

std::string write_input(std::string_view data, const std::string& dir, const char* ext) {
  const std::string p = dir + "/fuzz_input_" + std::to_string(::getpid()) + ext;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(data.data(), static_cast<std::streamsize>(data.size()));
  return p;
}

void exercise_study(const std::string& path) {
  const StudySpec s = load_study(path);
  (void)describe_study_plan(s);
  for (const auto& st : s.stages) {
    const auto cases = expand_cases(s, st);
    if (!cases.empty()) (void)case_config(s, st, cases.front());
  }
}

void exercise_config(const std::string& path) {
  ScenarioConfig cfg;
  ConfigSources src;
  load_yaml_file(path, cfg, src);
  check_valid(cfg, src);
  (void)resolved_yaml(cfg);
}

void exercise_database(const std::string& path) {
  const ControllerDatabase db = read_controller_database(path);
  for (const auto& set : db.sets) {
    ScenarioConfig cfg;
    ConfigSources src;
    apply_gain_set(db, set, cfg, src);
    check_valid(cfg, src);
  }
}

void exercise_model(const std::string& path) {
  const ClassifierModel m = load_classifier(path);
  ClassifierInput x;
  x.speed = 40 / 3.6;
  x.filter_rate = m.rate;
  for (std::size_t i = 0; i < static_cast<std::size_t>(3 * m.frame_samples()); ++i) {
    x.wheel_acc.push_back(std::sin(0.05 * static_cast<double>(i)));
    x.body_acc.push_back(0.1 * std::cos(0.03 * static_cast<double>(i)));
  }
  for (const auto& f : classify_frames(m, x))
    if (f.has_output() && (f.cls < 0 || f.cls >= static_cast<int>(m.class_names.size())))
      throw std::logic_error("classifier: class index out of range");
}

}  // namespace

bool run_one(Target t, std::string_view data, const std::string& dir) {
  try {
    switch (t) {
      case Target::config: exercise_config(write_input(data, dir, ".yaml")); break;
      case Target::study: exercise_study(write_input(data, dir, ".yaml")); break;
      case Target::controller_database: exercise_database(write_input(data, dir, ".yaml")); break;
      case Target::classifier_model: exercise_model(write_input(data, dir, ".yaml")); break;
      case Target::numeric_csv: (void)read_numeric_csv(write_input(data, dir, ".csv")); break;
      case Target::bench_csv: (void)read_bench_csv(write_input(data, dir, ".csv"), ActuatorParams{}); break;
      case Target::bench_design: (void)read_design_file(write_input(data, dir, ".yaml")); break;
    }
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

std::string mutate(const std::string& input, const std::string& other, unsigned long long seed) {
  static const char* tokens[] = {"&a ", "*a", "<<: *a\n", "{", "}", "[", "]", ": ", "- ", "\n", "  ", ",", "#",
                                 ".nan", ".inf", "-1", "0", "1e308", "-1e-308", "2000000000", "~", "!!binary ",
                                 "\"", "'", "|\n", "? ", "--- ", "\t", "kind: tune", "sweep: {replicates: 3}",
                                 "controller.type: hosm", "name: x", "sets: {A: {gains: {}}}", "stages: []",
                                 "\xff\xfe", "\0", "1,2,3\n", "time_s,force_N\n", "nan", "inf", "1e-300"};
  Rng rng(seed);
  std::string s = input;
  const int edits = 1 + static_cast<int>(rng.next_u64() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t n = s.size();
    const std::size_t at = n ? rng.next_u64() % n : 0;
    switch (rng.next_u64() % 8) {
      case 0:
        if (n) s[at] = static_cast<char>(s[at] ^ (1u << (rng.next_u64() % 8)));
        break;
      case 1: s.insert(at, tokens[rng.next_u64() % (sizeof tokens / sizeof *tokens)]); break;
      case 2: s.erase(at, std::min<std::size_t>(n - at, 1 + rng.next_u64() % 64)); break;
      case 3: {  // duplicate a line
        const auto b = s.rfind('\n', at), en = s.find('\n', at);
        const std::size_t lb = b == std::string::npos ? 0 : b + 1;
        const std::size_t le = en == std::string::npos ? n : en;
        s.insert(lb, s.substr(lb, le - lb) + "\n");
        break;
      }
      case 4:
        s.resize(at);
        break;
      case 5: {  // splice a piece of the other seed
        if (other.empty()) break;
        const std::size_t ob = rng.next_u64() % other.size();
        s.insert(at, other.substr(ob, 1 + rng.next_u64() % 200));
        break;
      }
      case 6: {  // a digit run replaced by an extreme number
        const auto d = s.find_first_of("0123456789", at);
        if (d != std::string::npos) s.replace(d, 1, tokens[15 + rng.next_u64() % 6]);
        break;
      }
      default:
        if (n) s.insert(at, std::string(1 + rng.next_u64() % 8, s[at]));
        break;
    }
  }
  return s;
}

}  // namespace raisc::fuzz
