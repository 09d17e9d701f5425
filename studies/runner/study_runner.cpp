#include "studies/runner/study_runner.hpp"

#include "core/io/atomic_file.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "core/io/content_hash.hpp"
#include "core/io/run_environment.hpp"
#include "core/scenario/yaml_config.hpp"
#include "studies/runner/output_lock.hpp"
#include "studies/runner/stage_context.hpp"
#include "studies/runner/stage_kinds.hpp"

namespace raisc {

namespace fs = std::filesystem;

StudyOutcome run_study(const StudySpec& s, const StudyRunOptions& o) {
  const Ranks& ranks = o.ranks ? *o.ranks : Ranks::self();
  StageContext cx{s, o, o.out_dir.empty() ? "results/" + s.name : o.out_dir, {}, content_hash(read_file(s.file)), ranks, {}};
  // One rank writes: the root makes the directory and holds its lock; the
  // others read only what the root has committed (a barrier ends a stage).
  std::optional<OutputLock> lock;
  std::string refused;  // the root's reason, so that every rank stops with it
  bool input = false;   // a refused input (exit 2) rather than a failed write (exit 1)
  if (ranks.root()) try {
      fs::create_directories(cx.dir);
      lock.emplace(cx.dir);  // one run per output directory
      // Holding the lock, nothing else writes here: a killed run's
      // temporaries go (a stage's commit is renames of them).
      (void)remove_leftover_temporaries(cx.dir);
    } catch (const ConfigError& e) {
      if (!ranks.distributed()) throw;
      refused = e.what();
      input = true;
    } catch (const std::exception& e) {  // e.g. a directory that cannot be made: every rank must hear it
      if (!ranks.distributed()) throw;
      refused = e.what();
    }
  ranks.broadcast(refused);
  input = ranks.broadcast_flag(input);
  if (!refused.empty()) {
    if (input) throw ConfigError(refused);
    throw std::runtime_error(refused);
  }
  begin_collective_work();
  StudyOutcome out;
  ScenarioConfig base = s.base;
  const std::string base_text = yaml_text(resolved_yaml(base));
  for (const auto& st : s.stages) {
    // The binary is part of the key (FNV-1a of its bytes): any change of
    // the code that computes a stage, committed or not, recomputes it; so
    // is the C library's math (another CPU's variants of exp, sin, ...).
    std::string key = yaml_text(st.node) + "\n" + base_text + "\n" + s.profile + "\n" + raisc_version() + "\n" +
                      binary_identity() + "\n" + math_library_identity();
    for (const auto& d : st.needs) key += "\n" + cx.hashes[d];
    if (!st.gains_file.empty()) key += "\n" + content_hash(read_file(st.gains_file));  // an edited database recomputes
    const std::string hash = content_hash(key);
    cx.hashes[st.name] = hash;
    const std::string table = cx.dir + "/" + st.name + ".csv";
    if (!o.only.empty() && !o.only.count(st.name)) {
      StageOutcome c = outcome_of(st);
      c.skipped = true;
      out.stages.push_back(c);
      continue;
    }
    if (!o.force && ranks.broadcast_flag(ranks.root() && cached(table, hash))) {
      StageOutcome c = outcome_of(st);
      c.cached = true;
      c.files.push_back(table);
      out.stages.push_back(c);
      continue;
    }
    // The stage is recomputed: its old sidecar, the cache's key, goes
    // first, so that a run that fails half-way through the commit never
    // leaves new tables under the old version's key.
    if (ranks.root()) {
      std::error_code ec;
      fs::remove(table + ".json", ec);
    }
    share_stage_inputs(cx, st);  // the other ranks never open the output directory
    cx.load = LoadReport();
    const auto t0 = std::chrono::steady_clock::now();
    StageOutcome r = find_stage_kind(st.kind)->run(cx, st, hash);
    r.load = cx.load;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Every file of the stage has its provenance: the stage's sidecar beside
    // each of its other files too, each written whole (atomically); the
    // cache check reads them all, so a kill between two leaves the stage to
    // be recomputed.
    if (ranks.root() && fs::exists(table + ".json")) {
      const std::string side = read_file(table + ".json");
      for (const auto& f : r.files)
        if (f != table && !sidecar_of(f, hash)) write_file_atomically(f + ".json", [&](std::ostream& os) { os << side; });
    }
    ranks.barrier();  // the stage's files are committed before any rank reads them
    out.any_failed = ranks.broadcast_flag(out.any_failed || r.failed > 0);
    out.stages.push_back(r);
  }
  return out;
}

std::set<std::string> stages_with_needs(const StudySpec& s, const std::vector<std::string>& names) {
  std::set<std::string> out;
  std::vector<std::string> todo = names;
  while (!todo.empty()) {
    const std::string n = todo.back();
    todo.pop_back();
    const StudyStage* st = s.find(n);
    if (!st) {
      std::string all;
      for (const auto& x : s.stages) all += (all.empty() ? "" : ", ") + x.name;
      throw ConfigError(s.file + ": --only " + n + ": no stage of that name (stages: " + all + ")");
    }
    if (out.insert(n).second)
      for (const auto& d : st->needs) todo.push_back(d);
  }
  return out;
}

std::string describe_study_plan(const StudySpec& s) {
  std::ostringstream os;
  os << "study " << s.name << " (" << s.file << ")" << (s.profile.empty() ? "" : ", profile " + s.profile)
     << ", seed " << s.seed << "\n";
  std::size_t sims = 0;
  for (const auto& st : s.stages) {
    os << "  stage " << st.name << " [" << st.kind << "]";
    if (!st.needs.empty()) {
      os << " needs";
      for (const auto& n : st.needs) os << ' ' << n;
    }
    os << find_stage_kind(st.kind)->plan(s, st, sims);
    os << "\n";
  }
  os << "  about " << sims << " closed-loop simulations in all\n";
  return os.str();
}

}  // namespace raisc
