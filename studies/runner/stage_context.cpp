#include "studies/runner/stage_context.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/csv_row.hpp"
#include "core/io/run_environment.hpp"
#include "core/scenario/metric_columns.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/scenario/yaml_config.hpp"
#include "core/signal/welch_psd.hpp"
#include "core/stats/sample_summary.hpp"
#include "studies/runner/stage_journal.hpp"

namespace raisc {

namespace fs = std::filesystem;

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter em;
  em.SetDoublePrecision(12);
  em << n;
  return em.c_str();
}

std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string value_text(const YAML::Node& n) { return csv_field(n.IsScalar() ? n.Scalar() : yaml_text(n)); }

StageOutcome outcome_of(const StudyStage& st) {
  StageOutcome o;
  o.name = st.name;
  o.kind = st.kind;
  return o;
}

void write_sidecar(const StageContext& cx, const StudyStage& st, const std::string& table, const std::string& hash,
                   const std::string& start, std::size_t cases, std::size_t failed, const ScenarioConfig& resolved,
                   const std::vector<std::string>& files) {
  ScenarioConfig r = resolved;
  std::ostringstream j;
  j << "{\n  \"raisc_version\": " << json_string(raisc_version()) << ",\n  \"git_commit\": "
    << json_string(raisc_git_commit()) << ",\n  \"study_file\": " << json_string(cx.spec.file)
    << ",\n  \"study_hash\": " << json_string(cx.study_hash) << ",\n  \"study\": " << json_string(cx.spec.name)
    << ",\n  \"profile\": " << json_string(cx.spec.profile) << ",\n  \"study_seed\": " << cx.spec.seed
    << ",\n  \"stage\": " << json_string(st.name) << ",\n  \"kind\": " << json_string(st.kind)
    << ",\n  \"stage_hash\": " << json_string(hash) << ",\n  \"seeds\": \"per case in the table's seed column, "
    << "derive_seed(study_seed, stage, case)\",\n  \"threads\": "
    << (cx.opt.threads > 0 ? cx.opt.threads : omp_get_max_threads()) << ",\n  \"start_utc\": " << json_string(start)
    << ",\n  \"end_utc\": " << json_string(utc_now()) << ",\n  \"host\": " << json_string(host_name())
    << ",\n  \"cases\": " << cases << ",\n  \"failed_cases\": " << failed;
  if (!files.empty()) {
    // The stage's outputs: a stage counts as cached only when all exist.
    j << ",\n  \"files\": [";
    for (std::size_t i = 0; i < files.size(); ++i)
      j << (i ? ", " : "") << json_string(fs::path(files[i]).filename().string());
    j << "]";
  }
  j
    << ",\n  \"resolved_configuration\": " << json_string(yaml_text(resolved_yaml(r))) << "\n}\n";
  write_file_atomically(table + ".json", [&](std::ostream& o) { o << j.str(); });
}

/// The stage's sidecar (written last, after every output) names this hash,
/// and every output file it lists is there.
bool cached(const std::string& table, const std::string& hash) {
  if (!fs::exists(table) || !fs::exists(table + ".json")) return false;
  const std::string side = read_file(table + ".json");
  if (side.find("\"stage_hash\": \"" + hash + "\"") == std::string::npos) return false;
  const auto f = side.find("\"files\": [");
  if (f == std::string::npos) return true;
  const auto end = side.find(']', f);
  const fs::path dir = fs::path(table).parent_path();
  for (std::size_t q = side.find('"', f + 9); q != std::string::npos && q < end; q = side.find('"', q + 1)) {
    const auto q2 = side.find('"', q + 1);
    if (q2 == std::string::npos || q2 > end) return false;
    if (!fs::exists(dir / side.substr(q + 1, q2 - q - 1))) return false;
    q = q2;
  }
  return true;
}


StageInputs load_stage_inputs(const StageContext& cx, const StudyStage& st) {
  StageInputs in{cx.spec.base, std::nullopt};
  ConfigSources src;
  if (!st.actuator_from.empty()) load_yaml_file(cx.dir + "/" + st.actuator_from + "_actuator.yaml", in.base, src);
  if (!st.database(cx.dir).empty() && st.classifier_from.empty()) in.db = read_controller_database(st.database(cx.dir));
  return in;
}

/// Base of a stage before its cases: the study base, a fitted actuator, the
/// gain set for the road class (or, for RAISC, the database and classifier).
ScenarioConfig stage_base(const StageContext& cx, const StudyStage& st, const StageInputs& in,
                          const std::string& road_class_hint) {
  ScenarioConfig cfg = in.base;
  ConfigSources src;
  if (in.db) {
    RoadConfig road = cfg.road;
    if (!road_class_hint.empty()) road.road_class = road_class_hint;
    apply_gain_set(*in.db, choose_gain_set(*in.db, st.gain_set, road), cfg, src);
  }
  if (!st.classifier_from.empty()) {
    // RAISC: the whole database and the classifier model.
    apply_value("controller.type", YAML::Node("raisc"), {cx.spec.file, 0, 0}, cfg, src);
    if (!st.database(cx.dir).empty())
      apply_value("controller.database", YAML::Node(st.database(cx.dir)), {cx.spec.file, 0, 0}, cfg, src);
    apply_value("controller.classifier", YAML::Node(cx.dir + "/" + st.classifier_from + ".yaml"), {cx.spec.file, 0, 0}, cfg, src);
  }
  return cfg;
}

ScenarioConfig stage_base(const StageContext& cx, const StudyStage& st, const std::string& road_class_hint) {
  return stage_base(cx, st, load_stage_inputs(cx, st), road_class_hint);
}

ScenarioConfig stage_config(const StageContext& cx, const StudyStage& st) {
  ScenarioConfig base = stage_base(cx, st, "");
  ConfigSources src;
  for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, base, src);
  return base;
}

}  // namespace raisc
