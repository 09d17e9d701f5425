#include "studies/runner/stage_context.hpp"

#include <omp.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_row.hpp"
#include "core/io/input_file.hpp"
#include "core/io/run_environment.hpp"
#include "core/parallel/bytes.hpp"
#include "core/config/work_limits.hpp"
#include "core/scenario/yaml_config.hpp"

namespace raisc {

namespace fs = std::filesystem;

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

/// A YAML tree as JSON: maps and lists as objects and arrays, scalars as
/// numbers, true/false or text (what they read as).
nlohmann::json yaml_to_json(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& kv : n) o[kv.first.Scalar()] = yaml_to_json(kv.second);
    return o;
  }
  if (n.IsSequence()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& x : n) a.push_back(yaml_to_json(x));
    return a;
  }
  if (!n.IsScalar()) return nullptr;
  const std::string& t = n.Scalar();
  if (t == "true" || t == "false") return t == "true";
  if (n.Tag() != "!") {  // a plain scalar: a number when it reads as one
    long long i;
    const auto ri = std::from_chars(t.data(), t.data() + t.size(), i);
    if (ri.ec == std::errc() && ri.ptr == t.data() + t.size()) return i;
    double d;
    const auto rd = std::from_chars(t.data(), t.data() + t.size(), d);
    if (rd.ec == std::errc() && rd.ptr == t.data() + t.size() && std::isfinite(d)) return d;
  }
  return t;
}

void write_sidecar(const StageContext& cx, const StudyStage& st, const std::string& table, const std::string& hash,
                   const std::string& start, std::size_t cases, std::size_t failed, const ScenarioConfig& resolved,
                   const std::vector<std::string>& files) {
  ScenarioConfig r = resolved;
  nlohmann::ordered_json j;
  j["raisc_version"] = raisc_version();
  j["git_commit"] = raisc_git_commit();
  j["binary"] = binary_identity();
  j["math_library"] = math_library_identity();
  j["study_file"] = cx.spec.file;
  j["study_hash"] = cx.study_hash;
  j["study"] = cx.spec.name;
  j["profile"] = cx.spec.profile;
  j["study_seed"] = std::to_string(cx.spec.seed);  // text: 64 bits survive every JSON reader
  j["stage"] = st.name;
  j["kind"] = st.kind;
  j["stage_hash"] = hash;
  j["seeds"] = "per case in the table's seed column (hex), derive_seed(study_seed, stage, case)";
  j["threads"] = cx.opt.threads > 0 ? cx.opt.threads : omp_get_max_threads();
  j["mpi_ranks"] = cx.ranks.size();
  if (cx.load.batches() > 0) {
    // Where the stage's tasks ran (docs/scaling.md): per rank, the seconds
    // spent in tasks (summed over its threads) and the tasks it ran.
    nlohmann::ordered_json l;
    l["batches"] = cx.load.batches();
    l["tasks"] = cx.load.tasks.size();
    l["wall_s"] = cx.load.wall_s();
    nlohmann::json busy = nlohmann::json::array(), count = nlohmann::json::array();
    for (const auto& r : cx.load.ranks) busy.push_back(r.busy_s), count.push_back(r.tasks);
    l["busy_s_per_rank"] = busy;
    l["tasks_per_rank"] = count;
    l["imbalance_max_over_mean"] = cx.load.imbalance();
    j["load"] = l;
  }
  j["start_utc"] = start;
  j["end_utc"] = utc_now();
  j["host"] = host_name();
  j["cases"] = cases;
  j["failed_cases"] = failed;
  if (!files.empty()) {
    // The stage's outputs: a stage counts as cached only when all exist.
    nlohmann::json f = nlohmann::json::array();
    for (const auto& x : files) f.push_back(fs::path(x).filename().string());
    j["files"] = f;
  }
  j["resolved_configuration"] = yaml_to_json(resolved_yaml(r));
  const std::string text = j.dump(2) + "\n";
  write_file_atomically(table + ".json", [&](std::ostream& o) { o << text; });
}

namespace {
/// FILE.json as an object, or a discarded value when it is missing or cut.
nlohmann::json read_sidecar(const std::string& file) {
  if (!fs::exists(file + ".json")) return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(read_file(file + ".json"), nullptr, false);
}
bool of_stage(const nlohmann::json& side, const std::string& hash) {
  return !side.is_discarded() && side.is_object() && side.value("stage_hash", std::string()) == hash;
}
}  // namespace

bool sidecar_of(const std::string& file, const std::string& hash) { return of_stage(read_sidecar(file), hash); }

bool cached(const std::string& table, const std::string& hash) {
  if (!fs::exists(table)) return false;
  const auto side = read_sidecar(table);
  if (!of_stage(side, hash)) return false;
  if (!side.contains("files")) return true;
  if (!side["files"].is_array()) return false;
  const fs::path dir = fs::path(table).parent_path();
  for (const auto& f : side["files"]) {
    if (!f.is_string() || !fs::exists(dir / f.get<std::string>())) return false;
    if (!sidecar_of((dir / f.get<std::string>()).string(), hash)) return false;  // whole, of this stage version
  }
  return true;
}

std::map<std::size_t, std::string> open_stage_journal(const StageContext& cx, const StudyStage& st,
                                                      const std::string& hash, std::size_t count,
                                                      std::optional<StageJournal>& journal) {
  std::string finished;
  if (cx.ranks.root()) {
    journal.emplace(cx.dir + "/.journal/" + st.name + ".csv", st.name, hash, cx.opt.resume, count);
    if (!journal->notice().empty()) std::cerr << "raisc run: stage " << st.name << ": " << journal->notice() << "\n";
    if (!cx.ranks.distributed()) return journal->rows();
    ByteWriter w;
    for (const auto& [i, payload] : journal->rows()) w.put<std::uint64_t>(i).put_text(payload);
    finished = w.take();
  }
  cx.ranks.broadcast(finished);
  std::map<std::size_t, std::string> rows;
  for (ByteReader r(finished); !r.done();) {
    const auto i = r.get<std::uint64_t>();
    rows[i] = r.get_text();
  }
  return rows;
}

void share_stage_inputs(const StageContext& cx, const StudyStage& st) {
  if (!cx.ranks.distributed()) return;
  std::string all;
  if (cx.ranks.root()) {
    std::vector<std::string> files;
    if (!st.actuator_from.empty()) files.push_back(cx.dir + "/" + st.actuator_from + "_actuator.yaml");
    if (!st.database(cx.dir).empty()) files.push_back(st.database(cx.dir));
    if (!st.classifier_from.empty()) files.push_back(cx.dir + "/" + st.classifier_from + ".yaml");
    ByteWriter w;
    for (const auto& f : files)
      if (fs::exists(f)) w.put_text(f).put_text(read_input_file(f, kMaxYamlBytes));  // a missing one: the root's error
    all = w.take();
  }
  cx.ranks.broadcast(all);
  if (cx.ranks.root()) return;
  clear_input_overlay();
  for (ByteReader r(all); !r.done();) {
    const std::string path = r.get_text();
    set_input_overlay(path, r.get_text());
  }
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
