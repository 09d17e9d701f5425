#include "studies/runner/study_spec.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "core/config/allowed_keys.hpp"
#include "core/config/work_limits.hpp"
#include "core/config/value_rules.hpp"
#include "core/config/yaml_input.hpp"
#include "core/road/iso8608.hpp"
#include "core/config/option_section.hpp"
#include "core/scenario/controller_database.hpp"
#include "studies/runner/stage_kinds.hpp"
#include "core/config/config_error.hpp"
#include "core/scenario/yaml_config.hpp"
#include "core/random/rng.hpp"

namespace raisc {

namespace {

/// n.as<T>() of a scalar, or "file:line:column: what" (what names the key and the type).
template <class T>
T scalar(const YAML::Node& n, const std::string& file, const std::string& what) {
  T v{};
  if (!n.IsScalar() || !yaml_convert(n, v)) yaml_fail(n, file, what);
  return v;
}

std::string text(const YAML::Node& n, const std::string& file, const std::string& key) {
  return scalar<std::string>(n, file, key + ": expected a text value");
}

/// Names that become file names: letters, digits, _ and -, 1 to 64 of them.
void check_name(const YAML::Node& n, const std::string& file, const std::string& what, const std::string& name) {
  bool ok = !name.empty() && name.size() <= 64;
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  if (!ok) yaml_fail(n, file, what + " " + shown_value(name) + ": use 1 to 64 letters, digits, _ and - (it names files)");
}

/// Deep merge of a profile into the study document; stages match by name.
void merge(YAML::Node dst, const YAML::Node& src, const std::string& file, int depth = 0) {
  if (depth > kMaxYamlDepth) yaml_fail(src, file, "profile: nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
  if (!src.IsMap()) yaml_fail(src, file, "profile: expected a mapping");
  for (const auto& kv : src) {
    const std::string k = kv.first.Scalar();
    if (k == "stages" && dst["stages"] && dst["stages"].IsSequence()) {
      if (!kv.second.IsMap()) yaml_fail(kv.second, file, "profile stages: map stage names to overrides");
      for (const auto& sv : kv.second) {
        const std::string name = sv.first.Scalar();
        bool found = false;
        for (auto st : dst["stages"])
          if (st.IsMap() && st["name"] && st["name"].IsScalar() && st["name"].Scalar() == name) {
            if (!sv.second.IsMap()) yaml_fail(sv.second, file, "profile stages." + name + ": expected a mapping of overrides");
            merge(st, sv.second, file, depth + 1);
            found = true;
          }
        if (!found) yaml_fail(sv.first, file, "profile names stage '" + name + "', which the study does not have");
      }
    } else if (kv.second.IsMap() && dst[k] && dst[k].IsMap()) {
      merge(dst[k], kv.second, file, depth + 1);
    } else {
      dst[k] = kv.second;  // shared, not cloned: a clone loses the marks (an error would say file:1:1)
    }
  }
}

void apply_checked(const std::string& path, const YAML::Node& v, const std::string& file, ScenarioConfig& cfg) {
  ConfigSources src;
  apply_value(path, v, yaml_mark(v, file), cfg, src);
}

std::vector<SweepParam> parse_list_params(const YAML::Node& n, const std::string& file, const std::string& kind,
                                          const ScenarioConfig& probe) {
  std::vector<SweepParam> out;
  if (!n.IsMap()) yaml_fail(n, file, "sweep." + kind + ": map dotted paths to lists of values");
  for (const auto& kv : n) {
    SweepParam p;
    p.path = kv.first.Scalar();
    p.kind = kind;
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      yaml_fail(kv.second, file, "sweep." + kind + "." + p.path + ": expected a non-empty list of values");
    for (const auto& v : kv.second) {
      ScenarioConfig c = probe;
      apply_checked(p.path, v, file, c);  // the path exists and the value has its type
      p.values.push_back(v);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

std::string StudyStage::database(const std::string& dir) const {
  if (!gains_file.empty()) return gains_file;
  return gains_from.empty() ? "" : dir + "/" + gains_from + ".yaml";
}

std::vector<std::string> StudyStage::swept_paths() const {
  std::vector<std::string> v;
  for (const auto* list : {&grid, &zip, &random})
    for (const auto& p : *list) v.push_back(p.path);
  return v;
}

const StudyStage* StudySpec::find(const std::string& name) const {
  for (const auto& s : stages)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {
StudySpec load_study_checked(const std::string& file, const std::string& profile);
}

StudySpec load_study(const std::string& file, const std::string& profile) {
  try {
    return load_study_checked(file, profile);
  } catch (const YAML::Exception& e) {
    // Every read is typed with its key; this is the net under them.
    throw ConfigError(SourceMark{file, e.mark.line + 1, e.mark.column + 1}.str() + ": invalid value: " + e.msg);
  }
}

namespace {

namespace {

/// Stage si of the study (node n): its own keys, its kind's section, its
/// rules; the stages before it (parsed) for its name's uniqueness.
StudyStage parse_stage(const YAML::Node& n, std::size_t si, const std::string& file, const StudySpec& s,
                       const std::vector<StudyStage>& parsed) {
  if (!n.IsMap()) yaml_fail(n, file, "stages[" + std::to_string(si) + "]: expected a mapping (name, kind, ...)");
  // A stage's own keys, then each stage kind's section (stage_kinds.cpp).
  std::vector<std::string> allowed = {"name", "kind", "needs", "set", "gains_from", "gains_file", "gain_set",
                                      "actuator_from", "sweep", "summary", "group_by", "classifier_from",
                                      "seed_stage", "compare_to", "design", "psd", "trace"};
  for (const auto& k : stage_kinds())
    if (!k.section.empty()) allowed.push_back(k.section);
  check_allowed_keys(n, file, "stages[].", allowed);
  StudyStage st;
  st.node = n;
  if (!n["name"]) yaml_fail(n, file, "a stage needs a name");
  st.name = text(n["name"], file, "name");
  check_name(n["name"], file, "stage name", st.name);
  for (const auto& p : parsed)
    if (p.name == st.name) yaml_fail(n["name"], file, "stage name '" + st.name + "' is used twice");
  st.kind = n["kind"] ? text(n["kind"], file, "kind") : "simulate";
  const StageKind* kind = find_stage_kind(st.kind);
  if (!kind) {
    std::string all;
    for (const auto& k : stage_kinds()) all += (all.empty() ? "" : ", ") + k.name;
    yaml_fail(n["kind"], file, "stages[" + st.name + "].kind = " + shown_value(st.kind) + ": must be one of " + all);
  }
  if (n["needs"]) {
    if (!n["needs"].IsSequence()) yaml_fail(n["needs"], file, "needs: expected a list of stage names");
    for (const auto& x : n["needs"]) st.needs.push_back(text(x, file, "needs"));
  }
  ScenarioConfig probe = s.base;
  if (n["set"]) {
    if (!n["set"].IsMap()) yaml_fail(n["set"], file, "set: map dotted paths to values");
    // The keys that decide which keys exist first (keys_applied_first).
    // (The list is built in that order: yaml-cpp's Node assignment rebinds
    // the node it is assigned to, so reordering a vector of Nodes in place,
    // as std::stable_partition does, corrupts their values.)
    for (const std::string& first : keys_applied_first())
      if (n["set"][first]) {
        apply_checked(first, n["set"][first], file, probe);
        st.set.emplace_back(first, n["set"][first]);
      }
    for (const auto& kv : n["set"]) {
      const std::string path = kv.first.Scalar();
      apply_checked(path, kv.second, file, probe);
      if (!applied_first(path)) st.set.emplace_back(path, kv.second);
    }
  }
  if (n["gains_from"]) st.gains_from = text(n["gains_from"], file, "gains_from");
  if (n["gains_file"]) {
    if (n["gains_from"]) yaml_fail(n["gains_file"], file, "gains_file: give gains_from (a stage) or gains_file (a file), not both");
    const std::string g = text(n["gains_file"], file, "gains_file");
    // Relative to the study file; read now, so that a bad database is an
    // error before any work (with its own file:line:column).
    const std::filesystem::path p = std::filesystem::path(g).is_absolute() ? std::filesystem::path(g)
                                                                            : std::filesystem::path(file).parent_path() / g;
    st.gains_file = p.lexically_normal().string();
    const ControllerDatabase db = read_controller_database(st.gains_file);
    if (n["gain_set"] && !db.find(n["gain_set"].Scalar()))
      yaml_fail(n["gain_set"], file, "gain_set: " + shown_value(n["gain_set"].Scalar()) + ": " + st.gains_file +
                                         " holds the sets " + db.set_names() + " only");
  }
  if (n["gain_set"]) st.gain_set = text(n["gain_set"], file, "gain_set");
  if (n["actuator_from"]) st.actuator_from = text(n["actuator_from"], file, "actuator_from");
  if (n["classifier_from"]) st.classifier_from = text(n["classifier_from"], file, "classifier_from");
  if (n["seed_stage"]) st.seed_stage = text(n["seed_stage"], file, "seed_stage");
  if (n["compare_to"]) {
    if (st.kind != "simulate") yaml_fail(n["compare_to"], file, "compare_to: only a simulate stage takes it");
    st.compare_to = text(n["compare_to"], file, "compare_to");
  }
  if (n["design"]) {
    const std::string d = text(n["design"], file, "design");
    if (d != "nominal" && d != "case") yaml_fail(n["design"], file, "design: must be nominal or case");
    st.design_nominal = d == "nominal";
  }
  if (n["psd"]) st.psd = scalar<bool>(n["psd"], file, "psd: expected true or false");
  if (n["trace"]) st.trace = scalar<bool>(n["trace"], file, "trace: expected true or false");
  if (n["summary"]) st.summary = scalar<bool>(n["summary"], file, "summary: expected true or false");
  if (n["group_by"]) {
    if (!st.summary) yaml_fail(n["group_by"], file, "group_by: groups the summary; give summary: true");
    st.group_by = yaml_as<std::vector<std::string>>(n["group_by"], file, "group_by", "a list of swept key paths");
  }
  if (n["sweep"]) {
    const YAML::Node sw = n["sweep"];
    check_allowed_keys(sw, file, "sweep.", {"grid", "zip", "random", "replicates"});
    if (sw["grid"]) st.grid = parse_list_params(sw["grid"], file, "grid", probe);
    if (sw["zip"]) {
      st.zip = parse_list_params(sw["zip"], file, "zip", probe);
      for (const auto& p : st.zip)
        if (p.values.size() != st.zip[0].values.size())
          yaml_fail(sw["zip"][p.path], file, "sweep.zip." + p.path + ": " + std::to_string(p.values.size()) +
                                            " values, but " + st.zip[0].path + " has " +
                                            std::to_string(st.zip[0].values.size()) + " (zip pairs lists of equal length)");
    }
    if (sw["random"]) {
      const YAML::Node r = sw["random"];
      check_allowed_keys(r, file, "sweep.random.", {"count", "seed", "params"});
      st.random_count = r["count"] ? scalar<int>(r["count"], file, "sweep.random.count: expected an integer") : 0;
      if (st.random_count < 1) yaml_fail(r, file, "sweep.random.count: must be >= 1");
      st.random_seed = r["seed"] ? scalar<std::uint64_t>(r["seed"], file, "sweep.random.seed: expected an integer") : s.seed;
      if (!r["params"] || !r["params"].IsMap()) yaml_fail(r, file, "sweep.random.params: map dotted paths to distributions");
      check_work_limit("sweep.random.count", st.random_count, static_cast<double>(kMaxStageCases), 200);
      for (const auto& kv : r["params"]) {
        SweepParam p;
        p.path = kv.first.Scalar();
        const YAML::Node d = kv.second;
        check_allowed_keys(d, file, "sweep.random.params." + p.path + ".", {"uniform", "normal", "relative"});
        if (d.size() != 1) yaml_fail(d, file, "sweep.random.params." + p.path + ": give one of uniform, normal, relative");
        p.kind = d.begin()->first.Scalar();
        const YAML::Node v = d.begin()->second;
        if (p.kind == "relative") {
          p.a = scalar<double>(v, file, "relative: expected a fraction, e.g. 0.1 for +-10 %");
          if (!(p.a >= 0 && p.a < 1)) yaml_fail(v, file, "relative: must lie in [0, 1)");
        } else {
          if (!v.IsSequence() || v.size() != 2) yaml_fail(v, file, p.kind + ": expected [a, b]");
          p.a = scalar<double>(v[0], file, p.kind + ": expected numbers");
          p.b = scalar<double>(v[1], file, p.kind + ": expected numbers");
          if (!std::isfinite(p.a) || !std::isfinite(p.b)) yaml_fail(v, file, p.kind + ": expected finite numbers");
          if (p.kind == "uniform" && !(p.b > p.a)) yaml_fail(v, file, "uniform [a, b]: needs b > a");
          if (p.kind == "normal" && !(p.b >= 0)) yaml_fail(v, file, "normal [mean, sd]: needs sd >= 0");
        }
        ScenarioConfig c = probe;
        const FieldRegistry reg = c.registry();  // the Field below points into it: keep it alive
        const Field* f = reg.find(p.path);
        if (!f) apply_checked(p.path, YAML::Node(1.0), file, c);  // names the unknown key and the nearest one
        if (f->type != "number") yaml_fail(kv.first, file, "sweep.random.params." + p.path + ": random values need a number key");
        st.random.push_back(p);
      }
    }
    if (sw["replicates"]) {
      st.replicates = scalar<int>(sw["replicates"], file, "sweep.replicates: expected an integer");
      if (st.replicates < 1) yaml_fail(sw["replicates"], file, "sweep.replicates: must be >= 1");
    }
    // The stage's case count, before anything is expanded.
    double cases = st.replicates;
    for (const auto& p : st.grid) cases *= static_cast<double>(p.values.size());
    if (!st.zip.empty()) cases *= static_cast<double>(st.zip[0].values.size());
    if (!st.random.empty()) cases *= st.random_count;
    try {
      check_work_limit("stage " + st.name + ": cases (grid x zip x random.count x replicates)", cases,
                       static_cast<double>(kMaxStageCases), 200, 0.01);
    } catch (const ConfigError& e) {
      yaml_fail(sw, file, e.what());
    }
  }
  for (const auto& p : st.swept_paths())
    if (p == "vehicle.layout")
      yaml_fail(n["sweep"], file,
                "sweep: vehicle.layout cannot be swept (a table's columns are its layout's): give each layout its own "
                "stage, with set: {vehicle.layout: ...}");
  if (st.group_by)
    for (const auto& g : *st.group_by) {
      const auto sw = st.swept_paths();
      if (std::find(sw.begin(), sw.end(), g) == sw.end())
        yaml_fail(n["group_by"], file, "group_by: " + shown_value(g) + " is not a swept path of this stage");
    }
  // The configuration rules hold for every case of the stage (its set and
  // swept values together): `raisc check` refuses what `simulate --set`
  // refuses. A RAISC stage's files come from earlier stages, so they are
  // not checked here.
  if (n["set"] || n["sweep"])
    for (const auto& c : expand_cases(s, st)) {
      ScenarioConfig q = case_config(s, st, c);
      if (!st.classifier_from.empty()) {
        q.controller.type = "raisc";
        q.controller.raisc.database = q.controller.raisc.classifier = "(an earlier stage's output)";
      }
      if (auto e = q.validate(); !e.empty()) {
        std::string values;
        for (const auto& [k, v] : c.assignments) values += (values.empty() ? "" : ", ") + k + " = " + (v.IsScalar() ? v.Scalar() : "...");
        yaml_fail(n["sweep"] ? n["sweep"] : n["set"], file,
                  (n["sweep"] ? "sweep, case " + std::to_string(c.index) + (values.empty() ? "" : " (" + values + ")") : std::string("set")) +
                      ": " + e);
      }
    }
  st.tune.tune.seed = derive_seed(s.seed, st.name);
  st.classifier.seed = derive_seed(s.seed, st.name);
  st.robustness.seed = derive_seed(s.seed, st.name);
  st.pareto.seed = derive_seed(s.seed, st.name);
  // Each kind's section is its own; another kind's is an error at its key.
  for (const auto& k : stage_kinds()) {
    if (k.section.empty() || !n[k.section]) continue;
    if (&k != kind)
      yaml_fail(n[k.section], file, k.section + ": only a stage of kind " + k.name + " takes it");
    FieldRegistry reg;
    k.describe(st, reg);
    read_option_section(n[k.section], file, k.section, reg, [&] { return k.validate(st); });
  }
  if (st.kind == "classifier-robustness" && st.classifier_from.empty())
    yaml_fail(n, file, "stage " + st.name + ": a classifier-robustness stage needs classifier_from: <a train-classifier stage "
                       "of method pnn> (compared with iso_psd on the same records)");
  if (st.kind == "classifier-robustness" && st.gains_from.empty() && st.gains_file.empty())
    for (const auto& c : st.robustness.controllers)
      if (c.find(':') != std::string::npos)
        yaml_fail(n, file, "stage " + st.name + ": robustness.controllers names " + shown_value(c) +
                           ", a gain set: give gains_from (a tune stage) or gains_file");
  if (st.kind == "train-classifier" && st.gains_from.empty() && st.gains_file.empty())
    yaml_fail(n, file, "stage " + st.name + ": a train-classifier stage needs gains_from: <a tune stage with sets A, B, C>");
  if (st.kind == "tune" && probe.controller.gain_ranges().empty())
    yaml_fail(n, file, "stage " + st.name + ": a tune stage needs a controller with tuned gains (set controller.type)");
  if (st.kind == "pareto" && st.pareto.model == "simulation" && probe.controller.gain_ranges().empty())
    yaml_fail(n, file, "stage " + st.name + ": a pareto stage needs a controller with tuned gains (set controller.type) "
                       "or pareto: {model: h2}");
  return st;
}

/// Each stage's consumed outputs and dependencies: every stage it names
/// exists and is of the kind it reads from, and is in its needs.
void link_stages(std::vector<StudyStage>& parsed, const YAML::Node& stages, const std::string& file) {
  auto find = [&](const std::string& name) -> StudyStage* {
    for (auto& p : parsed)
      if (p.name == name) return &p;
    return nullptr;
  };
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    StudyStage& st = parsed[i];
    const YAML::Node n = stages[i];
    auto need = [&](const std::string& what, const std::string& name, const std::string& kind) {
      StudyStage* p = find(name);
      if (!p) {
        std::string best;
        std::size_t bd = 99;
        for (const auto& q : parsed)
          if (edit_distance(name, q.name) < bd) bd = edit_distance(name, q.name), best = q.name;
        yaml_fail(n[what], file, what + ": no stage named '" + name + "'" + (bd <= 3 ? " (did you mean '" + best + "'?)" : ""));
      }
      if (!kind.empty() && p->kind != kind)
        yaml_fail(n[what], file, what + ": stage '" + name + "' is a " + p->kind + " stage and produces no " +
                                find_stage_kind(kind)->produces);
      if (std::find(st.needs.begin(), st.needs.end(), name) == st.needs.end()) st.needs.push_back(name);
    };
    // A report stage without needs reads every other stage's files.
    if (st.kind == "report" && !n["needs"])
      for (const auto& q : parsed)
        if (q.name != st.name && q.kind != "report") st.needs.push_back(q.name);
    for (const auto& d : std::vector<std::string>(st.needs)) need("needs", d, "");
    if (!st.gains_from.empty()) need("gains_from", st.gains_from, "tune");
    if (!st.actuator_from.empty()) need("actuator_from", st.actuator_from, "fit-actuator");
    if (!st.classifier_from.empty()) need("classifier_from", st.classifier_from, "train-classifier");
    if (!st.compare_to.empty()) {
      need("compare_to", st.compare_to, "simulate");
      const StudyStage* r = find(st.compare_to);
      const std::string ours = st.seed_stage.empty() ? st.name : st.seed_stage;
      const std::string theirs = r->seed_stage.empty() ? r->name : r->seed_stage;
      if (ours != theirs)
        yaml_fail(n["compare_to"], file, "compare_to: stage " + r->name + " runs other roads; give both the same seed_stage (" +
                                             theirs + ") so that each case is compared on its own road");
    }
    if (!st.gains_from.empty()) {
      // The sets a database will hold are the tune stage's roads.
      const StudyStage* g = find(st.gains_from);
      std::string list;
      const auto& roads = g->tune.roads;
      for (const auto& r : roads) list += (list.empty() ? "" : ", ") + r;
      auto has = [&](const std::string& c) { return std::find(roads.begin(), roads.end(), c) != roads.end(); };
      if (!st.gain_set.empty() && !has(st.gain_set))
        yaml_fail(n["gain_set"], file, "gain_set: " + shown_value(st.gain_set) + ": stage " + g->name + " tunes the sets " + list + " only");
      if (st.kind == "train-classifier" &&
          std::count_if(st.classifier.model.class_names.begin(), st.classifier.model.class_names.end(), has) < 2)
        yaml_fail(n["gains_from"], file, "gains_from: a train-classifier stage needs a gain set for at least two of its "
                                         "classes (the paper: A, B, C); stage " + g->name + " tunes " + list);
    }
    if (st.kind == "paper-tables")
      for (const auto& [name, kind] : paper_tables_inputs()) {
        const StudyStage* p = find(name);
        if (!p || p->kind != kind)
          yaml_fail(n, file, "stage " + st.name + ": a paper-tables stage reads the outputs of a " + kind + " stage named " + name +
                            (p ? ", but " + name + " is a " + p->kind + " stage" : ", which the study does not have"));
        if (std::find(st.needs.begin(), st.needs.end(), name) == st.needs.end()) st.needs.push_back(name);
      }
  }
}

/// The stages in topological order (stable: file order among ready stages); a cycle is an error.
std::vector<StudyStage> stage_order(const std::vector<StudyStage>& parsed, const std::string& file) {
  std::vector<StudyStage> order;
  std::set<std::string> done;
  while (order.size() < parsed.size()) {
    bool progressed = false;
    for (const auto& st : parsed) {
      if (done.count(st.name)) continue;
      if (std::all_of(st.needs.begin(), st.needs.end(), [&](const std::string& d) { return done.count(d) > 0; })) {
        order.push_back(st);
        done.insert(st.name);
        progressed = true;
      }
    }
    if (!progressed) {
      std::string cyc;
      for (const auto& st : parsed)
        if (!done.count(st.name)) cyc += (cyc.empty() ? "" : ", ") + st.name;
      throw ConfigError(file + ": the stages " + cyc + " need each other (a cycle in 'needs')");
    }
  }
  return order;
}

}  // namespace

StudySpec load_study_checked(const std::string& file, const std::string& profile) {
  YAML::Node doc = load_yaml_input(file);
  if (!doc.IsMap()) throw ConfigError(file + ": a study must be a mapping");
  check_allowed_keys(doc, file, "", {"raisc", "name", "seed", "include", "base", "profiles", "stages"});
  if (!doc["raisc"] || !doc["raisc"].IsScalar() || doc["raisc"].Scalar() != "study")
    yaml_fail(doc, file, "missing 'raisc: study' (not a raisc study)");
  StudySpec s;
  s.file = file;
  s.profile = profile;
  if (!profile.empty()) {
    if (!doc["profiles"] || !doc["profiles"][profile]) {
      std::string names;
      if (doc["profiles"] && doc["profiles"].IsMap())
        for (const auto& kv : doc["profiles"]) names += (names.empty() ? "" : ", ") + kv.first.Scalar();
      throw ConfigError(file + ": no profile '" + profile + "' (profiles: " + (names.empty() ? "none" : names) + ")");
    }
    const YAML::Node p = doc["profiles"][profile];
    check_allowed_keys(p, file, "profiles." + profile + ".", {"seed", "base", "stages"});
    merge(doc, p, file);
  }
  s.document = doc;
  s.name = doc["name"] ? text(doc["name"], file, "name") : std::filesystem::path(file).stem().string();
  check_name(doc["name"] ? doc["name"] : doc, file, "study name", s.name);
  if (doc["seed"]) s.seed = scalar<std::uint64_t>(doc["seed"], file, "seed: expected a non-negative integer");
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  ConfigSources src;
  if (doc["include"]) {
    if (!doc["include"].IsSequence()) yaml_fail(doc["include"], file, "include: expected a list of configuration files");
    for (const auto& inc : doc["include"]) {
      const std::filesystem::path p = dir / text(inc, file, "include");
      if (!std::filesystem::exists(p)) yaml_fail(inc, file, "include: " + p.string() + " does not exist");
      load_yaml_file(p.string(), s.base, src);
    }
  }
  if (doc["base"]) apply_yaml(doc["base"], file, s.base, src);
  check_valid(s.base, src);

  const YAML::Node stages = doc["stages"];
  if (!stages || !stages.IsSequence() || stages.size() == 0) yaml_fail(doc, file, "stages: expected a non-empty list");
  std::vector<StudyStage> parsed;
  // Two stages on one output file would overwrite one table with the other
  // (`s` with summary: true and a stage `s_summary`): refused here, so that
  // check and run both refuse it before any stage runs.
  std::map<std::string, std::size_t> writer;  // output file -> the stage (index in parsed) that writes it
  for (std::size_t si = 0; si < stages.size(); ++si) {
    StudyStage st = parse_stage(stages[si], si, file, s, parsed);
    for (const std::string& f : find_stage_kind(st.kind)->outputs(st))
      if (const auto [at, fresh] = writer.emplace(f, parsed.size()); !fresh) {
        const StudyStage& p = parsed[at->second];
        yaml_fail(stages[si]["name"] ? stages[si]["name"] : stages[si], file,
                  "stage " + st.name + " would write " + f + ", which stage " + p.name + " (" + p.kind +
                      ") writes too: rename one of them");
      }
    parsed.push_back(std::move(st));
  }
  link_stages(parsed, stages, file);
  s.stages = stage_order(parsed, file);
  return s;
}

}  // namespace

std::vector<StudyCase> expand_cases(const StudySpec& s, const StudyStage& st) {
  // Grid: cartesian product, last path fastest.
  std::vector<std::vector<std::pair<std::string, YAML::Node>>> rows = {{}};
  for (const auto& p : st.grid) {
    std::vector<std::vector<std::pair<std::string, YAML::Node>>> next;
    for (const auto& r : rows)
      for (const auto& v : p.values) {
        auto x = r;
        x.emplace_back(p.path, v);
        next.push_back(x);
      }
    rows.swap(next);  // never assign Nodes in place (see the set: parsing)
  }
  if (!st.zip.empty()) {
    std::vector<std::vector<std::pair<std::string, YAML::Node>>> next;
    for (const auto& r : rows)
      for (std::size_t j = 0; j < st.zip[0].values.size(); ++j) {
        auto x = r;
        for (const auto& p : st.zip) x.emplace_back(p.path, p.values[j]);
        next.push_back(x);
      }
    rows.swap(next);  // never assign Nodes in place (see the set: parsing)
  }
  if (!st.random.empty()) {
    // Draws on one thread, in case order then parameter order.
    Rng rng(derive_seed(st.random_seed, st.name + "/random"));
    ScenarioConfig probe = s.base;
    ConfigSources src;
    for (const auto& [k, v] : st.set) apply_value(k, v, {"", 0, 0}, probe, src);
    std::vector<std::vector<std::pair<std::string, YAML::Node>>> next;
    for (const auto& r : rows)
      for (int k = 0; k < st.random_count; ++k) {
        auto x = r;
        for (const auto& p : st.random) {
          double v;
          if (p.kind == "uniform") v = rng.uniform(p.a, p.b);
          else if (p.kind == "normal") v = p.a + p.b * rng.normal();
          else {
            const double nominal = probe.registry().find(p.path)->get().as<double>();
            v = nominal * (1.0 + rng.uniform(-p.a, p.a));
          }
          x.emplace_back(p.path, YAML::Node(rules::shortest(v)));  // the same double, written shortest
        }
        next.push_back(x);
      }
    rows.swap(next);  // never assign Nodes in place (see the set: parsing)
  }
  std::vector<StudyCase> out;
  for (const auto& r : rows)
    for (int rep = 0; rep < st.replicates; ++rep) {
      StudyCase c;
      c.index = out.size();
      c.replicate = static_cast<std::size_t>(rep);
      c.seed = derive_seed(s.seed, st.seed_stage.empty() ? st.name : st.seed_stage, c.index);
      c.assignments = r;
      out.push_back(c);
    }
  return out;
}

ScenarioConfig case_config(const StudySpec& s, const StudyStage& st, const StudyCase& c) {
  ScenarioConfig cfg = s.base;
  ConfigSources src;
  for (const auto& [k, v] : st.set) apply_value(k, v, {s.file, 0, 0}, cfg, src);
  for (const auto& [k, v] : c.assignments) apply_value(k, v, {s.file, 0, 0}, cfg, src);
  cfg.simulation.seed = c.seed;
  return cfg;
}

}  // namespace raisc
