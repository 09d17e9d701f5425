// One workflow layer: a workflow's keys are registered once and read the
// same way by a study stage and by its subcommand, which write the same
// files; the docs' key table is the registry's.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <set>

#include "studies/runner/stage_kinds.hpp"
#include "studies/runner/study_spec.hpp"
#include "support/cli_run.hpp"

using namespace raisc;
using raisc::test::put;
using raisc::test::raisc_cli;
using raisc::test::slurp;
namespace fs = std::filesystem;

namespace {

std::set<std::string> registered_keys() {
  std::set<std::string> keys;
  for (const auto& k : stage_kinds()) {
    if (k.section.empty()) continue;
    StudyStage st;
    FieldRegistry reg;
    k.describe(st, reg);
    for (const auto& f : reg.fields()) keys.insert(k.section + "." + f.path);
  }
  return keys;
}

}  // namespace

TEST_CASE("docs/studies.md lists every stage section key and no other", "[workflow][docs]") {
  const std::string doc = slurp(RAISC_SOURCE_DIR "/docs/studies.md");
  std::set<std::string> documented;
  const std::regex row(R"(\n\| `([a-z0-9_]+\.[a-z0-9_]+)` \[)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator(); ++it)
    documented.insert((*it)[1]);
  const auto keys = registered_keys();
  CHECK(keys.size() > 20);
  for (const auto& k : keys) {
    INFO(k);
    CHECK(documented.count(k) == 1);
  }
  for (const auto& k : documented) {
    INFO(k);
    CHECK(keys.count(k) == 1);
  }
}

TEST_CASE("a study section and the subcommand's flags break the same rule the same way", "[workflow]") {
  const fs::path d = raisc::test::scratch("workflow_rules");
  struct Case {
    std::string section, flags, rule;
  };
  const std::vector<Case> cases = {
      {"tune: {swarm: 1}", "tune --controller hosm --swarm 1", "pso.swarm = 1: must be >= 2"},
      {"tune: {swarm: many}", "tune --controller hosm --swarm many", "expected an integer, got 'many'"},
      {"tune: {objective: comfort}", "tune --controller hosm --objective comfort", "'comfort' is not one of"},
      {"tune: {roads: [B, B]}", "tune --controller hosm --road B,B", "'B' appears twice"},
      {"tune: {optimizer: nlopt:NOPE}", "tune --controller hosm --optimizer nlopt:NOPE", "--optimizer nlopt:NOPE"},
  };
  for (const auto& c : cases) {
    INFO(c.section);
    put((d / "s.yaml").string(), "raisc: study\nname: s\nstages:\n  - {name: t, kind: tune, set: {controller.type: hosm}, " +
                                     c.section + "}\n");
    const auto a = raisc_cli("check s.yaml", d.string());
    const auto b = raisc_cli(c.flags + " --out db.yaml", d.string());
    CHECK(a.code == 2);
    CHECK(b.code == 2);
    CHECK_THAT(a.out, Catch::Contains(c.rule));
    CHECK_THAT(b.out, Catch::Contains(c.rule));
    CHECK_FALSE(fs::exists(d / "db.yaml"));
  }
}

TEST_CASE("raisc tune and a tune stage with the same keys write the same tables", "[workflow]") {
  const fs::path d = raisc::test::scratch("workflow_tune");
  put((d / "t.yaml").string(),
      "raisc: study\nname: t\nbase: {simulation: {duration: 1, settle_time: 0.2}}\nstages:\n"
      "  - {name: tu, kind: tune, set: {controller.type: skyhook},\n"
      "     tune: {roads: [A, C], swarm: 4, iterations: 3, held_out: 1, seed: 5}}\n");
  fs::remove_all(d / "out");
  const int stage_code = raisc_cli("run t.yaml --out out", d.string()).code;
  REQUIRE((stage_code == 0 || stage_code == 3));  // 3: a road's tuning is infeasible (a row says so)
  const auto r = raisc_cli("tune --controller skyhook --duration 1 --set simulation.settle_time=0.2 --road A,C --swarm 4 "
                           "--iterations 3 --held-out 1 --tune-seed 5 --out db.yaml --metrics table.csv --log log.csv "
                           "--table gains.csv",
                           d.string());
  INFO(r.out);
  REQUIRE(r.code == stage_code);
  CHECK(slurp((d / "table.csv").string()) == slurp((d / "out" / "tu.csv").string()));
  CHECK(slurp((d / "log.csv").string()) == slurp((d / "out" / "tu_log.csv").string()));
  CHECK(slurp((d / "gains.csv").string()) == slurp((d / "out" / "tu_gains.csv").string()));
  // The databases differ only in description and provenance: the sets are the same text.
  const std::string a = slurp((d / "db.yaml").string()), b = slurp((d / "out" / "tu.yaml").string());
  CHECK(a.substr(a.find("\nsets:")) == b.substr(b.find("\nsets:")));
}

TEST_CASE("raisc fit-actuator and a fit-actuator stage write the same report", "[workflow]") {
  const fs::path d = raisc::test::scratch("workflow_fit");
  put((d / "f.yaml").string(), "raisc: study\nname: f\nstages:\n"
                               "  - {name: fa, kind: fit-actuator, fit: {noise: 0.01, bench_seed: 3, record: 2, initial_factor: 3}}\n");
  fs::remove_all(d / "out");
  REQUIRE(raisc_cli("run f.yaml --out out", d.string()).code == 0);
  REQUIRE(raisc_cli("bench-data --noise 0.01 --bench-seed 3 --record 2 --out b.csv --truth truth.yaml", d.string()).code == 0);
  // The stage's start: alpha and Cd_w x 3, C_tp / 3 of the paper's actuator.
  const auto r = raisc_cli("fit-actuator --data b.csv --truth truth.yaml --initial-factor 3 --out fitted.yaml --report report.csv",
                           d.string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(slurp((d / "report.csv").string()) == slurp((d / "out" / "fa.csv").string()));
  // Every file a command writes has its provenance beside it, as JSON.
  for (const char* f : {"b.csv", "truth.yaml", "report.csv", "fitted.yaml"}) {
    INFO(f);
    const std::string side = slurp((d / (std::string(f) + ".json")).string());
    CHECK_THAT(side, Catch::StartsWith("{") && Catch::Contains("\"command\":") && Catch::Contains("\"binary\":") &&
                         Catch::Contains(std::string("\"file\": \"") + f + "\""));
  }
}

TEST_CASE("raisc run --only runs a stage and what it needs, --force recomputes what is up to date", "[workflow][cli]") {
  const fs::path d = raisc::test::scratch("workflow_only");
  put((d / "s.yaml").string(), "raisc: study\nname: s\nbase: {simulation: {duration: 1, settle_time: 0.2}}\nstages:\n"
                               "  - {name: a, sweep: {replicates: 2}}\n"
                               "  - {name: b, compare_to: a, seed_stage: a, set: {controller.type: skyhook}, sweep: {replicates: 2}}\n"
                               "  - {name: c, sweep: {replicates: 1}}\n");
  fs::remove_all(d / "o");
  const auto r1 = raisc_cli("run s.yaml --out o --only b", d.string());
  INFO(r1.out);
  REQUIRE(r1.code == 0);
  CHECK(fs::exists(d / "o" / "a.csv"));  // b needs a (compare_to)
  CHECK(fs::exists(d / "o" / "b.csv"));
  CHECK_FALSE(fs::exists(d / "o" / "c.csv"));
  CHECK_THAT(r1.out, Catch::Contains("stage c [simulate] not asked for (--only), not run"));
  CHECK_THAT(slurp((d / "o" / "b.csv").string()), Catch::Contains("rms_body_acc_decrease_pct"));
  const auto r2 = raisc_cli("run s.yaml --out o", d.string());
  CHECK_THAT(r2.out, Catch::Contains("stage a [simulate] unchanged, not recomputed"));
  CHECK_THAT(r2.out, Catch::Contains("stage c [simulate] 1 cases"));
  const std::string before = slurp((d / "o" / "a.csv").string());
  const auto r3 = raisc_cli("run s.yaml --out o --force --only a", d.string());
  CHECK_THAT(r3.out, Catch::Contains("stage a [simulate] 2 cases, 0 failed"));
  CHECK(slurp((d / "o" / "a.csv").string()) == before);  // recomputed, the same
}

TEST_CASE("a summary groups by the group_by paths and pools the random draws", "[workflow][summary]") {
  const fs::path d = raisc::test::scratch("workflow_group_by");
  put((d / "g.yaml").string(),
      "raisc: study\nname: g\nbase: {simulation: {duration: 1, settle_time: 0.2}}\nstages:\n"
      "  - name: mc\n    summary: true\n    group_by: [vehicle.damping]\n"
      "    sweep: {grid: {vehicle.damping: [800, 1200]}, random: {count: 3, seed: 2, params: {vehicle.sprung_mass: {relative: 0.1}}}}\n");
  fs::remove_all(d / "o");
  const auto r = raisc_cli("run g.yaml --out o", d.string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  const std::string s = slurp((d / "o" / "mc_summary.csv").string());
  CHECK_THAT(s, Catch::StartsWith("group,vehicle_damping,cases,ok,rms_body_acc_m_s2_mean,"));
  CHECK_THAT(s, Catch::Contains("\n0,800,3,3,") && Catch::Contains("\n1,1200,3,3,"));
  // A path that is not swept is refused at load.
  put((d / "bad.yaml").string(), "raisc: study\nname: b\nstages:\n  - {name: a, summary: true, group_by: [vehicle.gravity], sweep: {replicates: 2}}\n");
  const auto b = raisc_cli("check bad.yaml", d.string());
  CHECK(b.code == 2);
  CHECK_THAT(b.out, Catch::Contains("bad.yaml:4:") && Catch::Contains("'vehicle.gravity' is not a swept path"));
}
