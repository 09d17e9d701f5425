#include "studies/runner/study_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "core/config/allowed_keys.hpp"
#include "core/config/config_error.hpp"
#include "core/config/yaml_config.hpp"
#include "core/random/rng.hpp"

namespace raisc {

namespace {

SourceMark mark(const YAML::Node& n, const std::string& file) { return {file, n.Mark().line + 1, n.Mark().column + 1}; }

[[noreturn]] void fail(const YAML::Node& n, const std::string& file, const std::string& msg) {
  throw ConfigError(mark(n, file).str() + ": " + msg);
}

template <class T>
T scalar(const YAML::Node& n, const std::string& file, const std::string& what) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(n, file, what);
  }
}

/// Deep merge of a profile into the study document; stages match by name.
void merge(YAML::Node dst, const YAML::Node& src, const std::string& file) {
  for (const auto& kv : src) {
    const std::string k = kv.first.as<std::string>();
    if (k == "stages" && dst["stages"] && dst["stages"].IsSequence()) {
      if (!kv.second.IsMap()) fail(kv.second, file, "profile stages: map stage names to overrides");
      for (const auto& sv : kv.second) {
        const std::string name = sv.first.as<std::string>();
        bool found = false;
        for (auto st : dst["stages"])
          if (st["name"] && st["name"].as<std::string>() == name) {
            merge(st, sv.second, file);
            found = true;
          }
        if (!found) fail(sv.first, file, "profile names stage '" + name + "', which the study does not have");
      }
    } else if (kv.second.IsMap() && dst[k] && dst[k].IsMap()) {
      merge(dst[k], kv.second, file);
    } else {
      dst[k] = YAML::Clone(kv.second);
    }
  }
}

void apply_checked(const std::string& path, const YAML::Node& v, const std::string& file, ScenarioConfig& cfg) {
  ConfigSources src;
  apply_value(path, v, mark(v, file), cfg, src);
}

std::vector<SweepParam> parse_list_params(const YAML::Node& n, const std::string& file, const std::string& kind,
                                          const ScenarioConfig& probe) {
  std::vector<SweepParam> out;
  if (!n.IsMap()) fail(n, file, "sweep." + kind + ": map dotted paths to lists of values");
  for (const auto& kv : n) {
    SweepParam p;
    p.path = kv.first.as<std::string>();
    p.kind = kind;
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      fail(kv.second, file, "sweep." + kind + "." + p.path + ": expected a non-empty list of values");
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

std::string content_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

StudySpec load_study(const std::string& file, const std::string& profile) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(file + ": cannot open file for reading");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(SourceMark{file, e.mark.line + 1, e.mark.column + 1}.str() + ": invalid YAML: " + e.msg);
  }
  if (!doc.IsMap()) throw ConfigError(file + ": a study must be a mapping");
  check_allowed_keys(doc, file, "", {"raisc", "name", "seed", "include", "base", "profiles", "stages"});
  if (!doc["raisc"] || doc["raisc"].as<std::string>() != "study") fail(doc, file, "missing 'raisc: study' (not a raisc study)");
  StudySpec s;
  s.file = file;
  s.profile = profile;
  if (!profile.empty()) {
    if (!doc["profiles"] || !doc["profiles"][profile]) {
      std::string names;
      if (doc["profiles"])
        for (const auto& kv : doc["profiles"]) names += (names.empty() ? "" : ", ") + kv.first.as<std::string>();
      throw ConfigError(file + ": no profile '" + profile + "' (profiles: " + (names.empty() ? "none" : names) + ")");
    }
    const YAML::Node p = doc["profiles"][profile];
    check_allowed_keys(p, file, "profiles." + profile + ".", {"seed", "base", "stages"});
    merge(doc, p, file);
  }
  s.document = doc;
  s.name = doc["name"] ? doc["name"].as<std::string>() : std::filesystem::path(file).stem().string();
  if (doc["seed"]) s.seed = scalar<std::uint64_t>(doc["seed"], file, "seed: expected a non-negative integer");
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  ConfigSources src;
  if (doc["include"]) {
    if (!doc["include"].IsSequence()) fail(doc["include"], file, "include: expected a list of configuration files");
    for (const auto& inc : doc["include"]) {
      const std::filesystem::path p = dir / inc.as<std::string>();
      if (!std::filesystem::exists(p)) fail(inc, file, "include: " + p.string() + " does not exist");
      load_yaml_file(p.string(), s.base, src);
    }
  }
  if (doc["base"]) apply_yaml(doc["base"], file, s.base, src);
  check_valid(s.base, src);

  const YAML::Node stages = doc["stages"];
  if (!stages || !stages.IsSequence() || stages.size() == 0) fail(doc, file, "stages: expected a non-empty list");
  std::vector<StudyStage> parsed;
  for (std::size_t si = 0; si < stages.size(); ++si) {
    const YAML::Node n = stages[si];
    check_allowed_keys(n, file, "stages[].", {"name", "kind", "needs", "set", "gains_from", "gain_set", "actuator_from",
                                      "sweep", "summary", "tune", "fit", "classifier", "classifier_from",
                                      "seed_stage", "design", "psd", "trace", "tables"});
    StudyStage st;
    st.node = n;
    if (!n["name"]) fail(n, file, "a stage needs a name");
    st.name = n["name"].as<std::string>();
    for (char c : st.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
        fail(n["name"], file, "stage name '" + st.name + "': use letters, digits, _ and -");
    for (const auto& p : parsed)
      if (p.name == st.name) fail(n["name"], file, "stage name '" + st.name + "' is used twice");
    st.kind = n["kind"] ? n["kind"].as<std::string>() : "simulate";
    if (st.kind != "simulate" && st.kind != "tune" && st.kind != "fit-actuator" && st.kind != "train-classifier" &&
        st.kind != "paper-tables")
      fail(n["kind"], file, "stages[" + st.name + "].kind = " + st.kind +
                                ": must be simulate, tune, fit-actuator, train-classifier or paper-tables");
    if (n["needs"]) {
      if (!n["needs"].IsSequence()) fail(n["needs"], file, "needs: expected a list of stage names");
      for (const auto& x : n["needs"]) st.needs.push_back(x.as<std::string>());
    }
    ScenarioConfig probe = s.base;
    if (n["set"]) {
      if (!n["set"].IsMap()) fail(n["set"], file, "set: map dotted paths to values");
      // controller.type first: it decides which controller keys exist.
      if (n["set"]["controller.type"]) apply_checked("controller.type", n["set"]["controller.type"], file, probe);
      for (const auto& kv : n["set"]) {
        const std::string path = kv.first.as<std::string>();
        apply_checked(path, kv.second, file, probe);
        st.set.emplace_back(path, kv.second);
      }
      std::stable_partition(st.set.begin(), st.set.end(), [](const auto& a) { return a.first == "controller.type"; });
    }
    if (n["gains_from"]) st.gains_from = n["gains_from"].as<std::string>();
    if (n["gain_set"]) st.gain_set = n["gain_set"].as<std::string>();
    if (n["actuator_from"]) st.actuator_from = n["actuator_from"].as<std::string>();
    if (n["classifier_from"]) st.classifier_from = n["classifier_from"].as<std::string>();
    if (n["seed_stage"]) st.seed_stage = n["seed_stage"].as<std::string>();
    if (n["design"]) {
      const std::string d = n["design"].as<std::string>();
      if (d != "nominal" && d != "case") fail(n["design"], file, "design: must be nominal or case");
      st.design_nominal = d == "nominal";
    }
    if (n["psd"]) st.psd = scalar<bool>(n["psd"], file, "psd: expected true or false");
    if (n["trace"]) st.trace = scalar<bool>(n["trace"], file, "trace: expected true or false");
    if (n["summary"]) st.summary = scalar<bool>(n["summary"], file, "summary: expected true or false");
    if (n["sweep"]) {
      const YAML::Node sw = n["sweep"];
      check_allowed_keys(sw, file, "sweep.", {"grid", "zip", "random", "replicates"});
      if (sw["grid"]) st.grid = parse_list_params(sw["grid"], file, "grid", probe);
      if (sw["zip"]) {
        st.zip = parse_list_params(sw["zip"], file, "zip", probe);
        for (const auto& p : st.zip)
          if (p.values.size() != st.zip[0].values.size())
            fail(sw["zip"][p.path], file, "sweep.zip." + p.path + ": " + std::to_string(p.values.size()) +
                                              " values, but " + st.zip[0].path + " has " +
                                              std::to_string(st.zip[0].values.size()) + " (zip pairs lists of equal length)");
      }
      if (sw["random"]) {
        const YAML::Node r = sw["random"];
        check_allowed_keys(r, file, "sweep.random.", {"count", "seed", "params"});
        st.random_count = r["count"] ? scalar<int>(r["count"], file, "sweep.random.count: expected an integer") : 0;
        if (st.random_count < 1) fail(r, file, "sweep.random.count: must be >= 1");
        st.random_seed = r["seed"] ? scalar<std::uint64_t>(r["seed"], file, "sweep.random.seed: expected an integer") : s.seed;
        if (!r["params"] || !r["params"].IsMap()) fail(r, file, "sweep.random.params: map dotted paths to distributions");
        for (const auto& kv : r["params"]) {
          SweepParam p;
          p.path = kv.first.as<std::string>();
          const YAML::Node d = kv.second;
          check_allowed_keys(d, file, "sweep.random.params." + p.path + ".", {"uniform", "normal", "relative"});
          if (d.size() != 1) fail(d, file, "sweep.random.params." + p.path + ": give one of uniform, normal, relative");
          p.kind = d.begin()->first.as<std::string>();
          const YAML::Node v = d.begin()->second;
          if (p.kind == "relative") {
            p.a = scalar<double>(v, file, "relative: expected a fraction, e.g. 0.1 for +-10 %");
            if (!(p.a >= 0 && p.a < 1)) fail(v, file, "relative: must lie in [0, 1)");
          } else {
            if (!v.IsSequence() || v.size() != 2) fail(v, file, p.kind + ": expected [a, b]");
            p.a = scalar<double>(v[0], file, p.kind + ": expected numbers");
            p.b = scalar<double>(v[1], file, p.kind + ": expected numbers");
            if (p.kind == "uniform" && !(p.b > p.a)) fail(v, file, "uniform [a, b]: needs b > a");
            if (p.kind == "normal" && !(p.b >= 0)) fail(v, file, "normal [mean, sd]: needs sd >= 0");
          }
          ScenarioConfig c = probe;
          apply_checked(p.path, YAML::Node(p.kind == "relative" ? 1.0 : p.a), file, c);  // path exists, is a number
          const Field* f = c.registry().find(p.path);
          if (!f || f->type != "number") fail(kv.first, file, "sweep.random.params." + p.path + ": random values need a number key");
          st.random.push_back(p);
        }
      }
      if (sw["replicates"]) {
        st.replicates = scalar<int>(sw["replicates"], file, "sweep.replicates: expected an integer");
        if (st.replicates < 1) fail(sw["replicates"], file, "sweep.replicates: must be >= 1");
      }
    }
    if (n["tune"]) {
      if (st.kind != "tune") fail(n["tune"], file, "tune: only a stage of kind tune takes it");
      check_allowed_keys(n["tune"], file, "tune.", {"roads", "optimizer", "swarm", "iterations", "budget", "realisations",
                                            "held_out", "objective", "seed"});
      st.params = n["tune"];
    }
    if (n["fit"]) {
      if (st.kind != "fit-actuator") fail(n["fit"], file, "fit: only a stage of kind fit-actuator takes it");
      check_allowed_keys(n["fit"], file, "fit.", {"noise", "bench_seed", "record", "fit", "initial_factor"});
      st.params = n["fit"];
    }
    if (n["classifier"]) {
      if (st.kind != "train-classifier")
        fail(n["classifier"], file, "classifier: only a stage of kind train-classifier takes it");
      check_allowed_keys(n["classifier"], file, "classifier.", {"validation_segment", "frame", "overlap", "rate", "cutoff", "wavelet", "features",
                                                        "feature_case", "train_duration", "test_duration", "seed"});
      st.params = n["classifier"];
    }
    if (n["tables"]) {
      if (st.kind != "paper-tables") fail(n["tables"], file, "tables: only a stage of kind paper-tables takes it");
      check_allowed_keys(n["tables"], file, "tables.", {"t4_replicates", "t5_replicates"});
      st.params = n["tables"];
    }
    if (st.kind == "train-classifier" && st.gains_from.empty())
      fail(n, file, "stage " + st.name + ": a train-classifier stage needs gains_from: <a tune stage with sets A, B, C>");
    if (st.kind == "tune" && probe.controller.gain_ranges().empty())
      fail(n, file, "stage " + st.name + ": a tune stage needs a controller with tuned gains (set controller.type)");
    parsed.push_back(st);
  }
  // Consumed outputs and dependencies.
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
        fail(n[what], file, what + ": no stage named '" + name + "'" + (bd <= 3 ? " (did you mean '" + best + "'?)" : ""));
      }
      if (!kind.empty() && p->kind != kind)
        fail(n[what], file, what + ": stage '" + name + "' is a " + p->kind + " stage and produces no " +
                                (kind == "tune" ? "controller database" : kind == "fit-actuator" ? "fitted actuator" : "classifier"));
      if (std::find(st.needs.begin(), st.needs.end(), name) == st.needs.end()) st.needs.push_back(name);
    };
    for (const auto& d : std::vector<std::string>(st.needs)) need("needs", d, "");
    if (!st.gains_from.empty()) need("gains_from", st.gains_from, "tune");
    if (!st.actuator_from.empty()) need("actuator_from", st.actuator_from, "fit-actuator");
    if (!st.classifier_from.empty()) need("classifier_from", st.classifier_from, "train-classifier");
  }
  // Topological order (stable: file order among ready stages); a cycle is an error.
  std::set<std::string> done;
  while (s.stages.size() < parsed.size()) {
    bool progressed = false;
    for (const auto& st : parsed) {
      if (done.count(st.name)) continue;
      if (std::all_of(st.needs.begin(), st.needs.end(), [&](const std::string& d) { return done.count(d) > 0; })) {
        s.stages.push_back(st);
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
  return s;
}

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
    rows = next;
  }
  if (!st.zip.empty()) {
    std::vector<std::vector<std::pair<std::string, YAML::Node>>> next;
    for (const auto& r : rows)
      for (std::size_t j = 0; j < st.zip[0].values.size(); ++j) {
        auto x = r;
        for (const auto& p : st.zip) x.emplace_back(p.path, p.values[j]);
        next.push_back(x);
      }
    rows = next;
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
          x.emplace_back(p.path, YAML::Node(v));
        }
        next.push_back(x);
      }
    rows = next;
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
