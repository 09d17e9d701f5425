#include "studies/runner/study_runner.hpp"

#include <filesystem>
#include <sstream>

#include "core/config/build_info.hpp"
#include "core/io/content_hash.hpp"
#include "core/scenario/yaml_config.hpp"
#include "studies/runner/output_lock.hpp"
#include "studies/runner/stage_context.hpp"
#include "studies/runner/stage_kinds.hpp"

namespace raisc {

namespace fs = std::filesystem;

StudyOutcome run_study(const StudySpec& s, const StudyRunOptions& o) {
  StageContext cx{s, o, o.out_dir.empty() ? "results/" + s.name : o.out_dir, {}, content_hash(read_file(s.file))};
  fs::create_directories(cx.dir);
  const OutputLock lock(cx.dir);  // one run per output directory
  StudyOutcome out;
  ScenarioConfig base = s.base;
  const std::string base_text = yaml_text(resolved_yaml(base));
  for (const auto& st : s.stages) {
    // The build's commit is part of the key: a new commit recomputes every stage.
    std::string key = yaml_text(st.node) + "\n" + base_text + "\n" + s.profile + "\n" + raisc_version() + "\n" +
                      raisc_git_commit();
    for (const auto& d : st.needs) key += "\n" + cx.hashes[d];
    if (!st.gains_file.empty()) key += "\n" + content_hash(read_file(st.gains_file));  // an edited database recomputes
    const std::string hash = content_hash(key);
    cx.hashes[st.name] = hash;
    const std::string table = cx.dir + "/" + st.name + ".csv";
    if (cached(table, hash)) {
      StageOutcome c = outcome_of(st);
      c.cached = true;
      c.files.push_back(table);
      out.stages.push_back(c);
      continue;
    }
    StageOutcome r = find_stage_kind(st.kind)->run(cx, st, hash);
    out.any_failed = out.any_failed || r.failed > 0;
    out.stages.push_back(r);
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
