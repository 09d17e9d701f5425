// The YAML study engine: sweeps, seeds, stage order and caching, every
// schema error, resume after a real kill -9, thread-count independence,
// failed cases as rows.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "core/config/config_error.hpp"
#include "core/random/rng.hpp"
#include "studies/runner/stage_kinds.hpp"
#include "studies/runner/study_runner.hpp"
#include "tests/support/scratch_dir.hpp"

using namespace raisc;
namespace fs = std::filesystem;

namespace {
fs::path dir() {
  return raisc::test::scratch("study_test");
}
std::string write(const std::string& name, const std::string& text) {
  const std::string p = (dir() / name).string();
  std::ofstream(p) << text;
  return p;
}
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
const char* kHead = "raisc: study\nname: t\nseed: 4\nbase: {simulation: {duration: 1.5, settle_time: 0.5}}\n";
}  // namespace

TEST_CASE("sweeps: grid, zip, random, replicates, and case seeds", "[study]") {
  const auto f = write("sweeps.yaml", std::string(kHead) +
                                          "stages:\n"
                                          "  - name: s\n"
                                          "    sweep:\n"
                                          "      grid: {vehicle.sprung_mass: [300, 400], vehicle.damping: [800, 900, 1000]}\n"
                                          "      zip: {vehicle.spring_stiffness: [15000, 20000], vehicle.tire_stiffness: [250000, 280000]}\n"
                                          "      random: {count: 4, seed: 2, params: {vehicle.unsprung_mass: {uniform: [35, 45]},"
                                          " vehicle.gravity: {normal: [9.81, 0.01]}, vehicle.spring_cubic: {relative: 0.2}}}\n"
                                          "      replicates: 2\n");
  const StudySpec s = load_study(f);
  const auto cases = expand_cases(s, s.stages[0]);
  REQUIRE(cases.size() == 2 * 3 * 2 * 4 * 2);
  // Grid: last path fastest; zip paired; replicates innermost.
  CHECK(cases[0].assignments[0].second.as<double>() == 300);
  CHECK(cases[0].assignments[1].second.as<double>() == 800);
  CHECK(cases[16].assignments[1].second.as<double>() == 900);
  CHECK(cases[0].assignments[2].second.as<double>() == 15000);
  CHECK(cases[0].assignments[3].second.as<double>() == 250000);
  CHECK(cases[8].assignments[2].second.as<double>() == 20000);
  CHECK(cases[8].assignments[3].second.as<double>() == 280000);
  CHECK(cases[1].replicate == 1);
  CHECK(cases[1].assignments[4].second.as<double>() == cases[0].assignments[4].second.as<double>());
  for (const auto& c : cases) {
    CHECK(c.seed == derive_seed(4, "s", c.index));
    const double m = c.assignments[4].second.as<double>();
    CHECK((m >= 35 && m < 45));
    const double k = c.assignments[6].second.as<double>();
    CHECK((k >= 1800 * 0.8 && k <= 1800 * 1.2));
    CHECK(std::abs(c.assignments[5].second.as<double>() - 9.81) < 0.06);
  }
  CHECK(case_config(s, s.stages[0], cases[3]).simulation.seed == cases[3].seed);
}

TEST_CASE("every schema error is caught before any work, with location and suggestion", "[study]") {
  auto err = [&](const std::string& name, const std::string& body) {
    const auto f = write(name, std::string(kHead) + body);
    try {
      load_study(f);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(err("k.yaml", "stages:\n  - name: a\n    sweeep: {}\n"),
             Catch::Contains("k.yaml:7:5") && Catch::Contains("unknown key 'stages[].sweeep'") && Catch::Contains("did you mean 'stages[].sweep'"));
  CHECK_THAT(err("p.yaml", "stages:\n  - name: a\n    sweep: {grid: {vehicle.sprung_mas: [300]}}\n"),
             Catch::Contains("p.yaml:7:") && Catch::Contains("unknown key 'vehicle.sprung_mas'") && Catch::Contains("did you mean 'vehicle.sprung_mass'"));
  CHECK_THAT(err("t.yaml", "stages:\n  - name: a\n    sweep: {grid: {vehicle.sprung_mass: [heavy]}}\n"),
             Catch::Contains("t.yaml:7:") && Catch::Contains("expected a number"));
  CHECK_THAT(err("n.yaml", "stages:\n  - name: a\n    needs: [b]\n"), Catch::Contains("n.yaml:7:") && Catch::Contains("no stage named 'b'"));
  CHECK_THAT(err("g.yaml", "stages:\n  - name: a\n  - name: b\n    gains_from: a\n"),
             Catch::Contains("g.yaml:8:") && Catch::Contains("produces no controller database"));
  CHECK_THAT(err("c.yaml", "stages:\n  - name: a\n    needs: [b]\n  - name: b\n    needs: [a]\n"),
             Catch::Contains("cycle") && Catch::Contains("a, b"));
  CHECK_THAT(err("z.yaml", "stages:\n  - name: a\n    sweep: {zip: {vehicle.damping: [1, 2], vehicle.sprung_mass: [300]}}\n"),
             Catch::Contains("z.yaml:7:") && Catch::Contains("zip pairs lists of equal length"));
  CHECK_THAT(err("r.yaml", "stages:\n  - name: a\n    sweep: {random: {count: 2, params: {road.class: {uniform: [0, 1]}}}}\n"),
             Catch::Contains("random values need a number key"));
  CHECK_THAT(err("s.yaml", "stages:\n  - name: a\n    set: {controller.kappa1: 3}\n"),
             Catch::Contains("s.yaml:7:") && Catch::Contains("not a key of controller type 'passive'"));
  CHECK_THAT(err("d.yaml", "stages:\n  - name: a\n  - name: a\n"), Catch::Contains("used twice"));
  const auto bad_base = write("b.yaml", "raisc: study\nbase: {vehicle: {sprung_mass: -1}}\nstages:\n  - name: a\n");
  CHECK_THROWS_WITH(load_study(bad_base), Catch::Contains("b.yaml:2:31") && Catch::Contains("vehicle.sprung_mass = -1"));
  const auto f = write("m.yaml", "name: x\nstages: [{name: a}]\n");
  CHECK_THROWS_WITH(load_study(f), Catch::Contains("raisc: study"));
  const auto g = write("prof.yaml", std::string(kHead) + "stages:\n  - name: a\n");
  CHECK_THROWS_WITH(load_study(g, "quick"), Catch::Contains("no profile 'quick'"));
}

TEST_CASE("stages run in dependency order and unchanged stages are not recomputed", "[study]") {
  const std::string body = std::string(kHead) +
                           "stages:\n"
                           "  - name: late\n    needs: [early]\n    sweep: {grid: {vehicle.damping: [900, 1100]}}\n"
                           "  - name: early\n    sweep: {replicates: 2}\n";
  const auto f = write("order.yaml", body);
  const StudySpec s = load_study(f);
  REQUIRE(s.stages.size() == 2);
  CHECK(s.stages[0].name == "early");
  StudyRunOptions o;
  o.out_dir = (dir() / "order_out").string();
  fs::remove_all(o.out_dir);
  const auto r1 = run_study(s, o);
  CHECK_FALSE(r1.stages[0].cached);
  const auto r2 = run_study(load_study(f), o);
  CHECK(r2.stages[0].cached);
  CHECK(r2.stages[1].cached);
  // Changing the upstream stage recomputes it and everything downstream.
  const std::string changed = body.substr(0, body.size() - 2) + "3}\n";
  write("order.yaml", changed);
  const auto r3 = run_study(load_study(f), o);
  CHECK_FALSE(r3.stages[0].cached);
  CHECK_FALSE(r3.stages[1].cached);
  const std::string side = slurp(o.out_dir + "/early.csv.json");
  CHECK_THAT(side, Catch::Contains("\"stage_hash\"") && Catch::Contains("\"git_commit\"") &&
                       Catch::Contains("\"resolved_configuration\"") && Catch::Contains("\"study_hash\""));
}

TEST_CASE("a failed case is a row with its status and the study goes on", "[study]") {
  const auto f = write("fail.yaml", std::string(kHead) +
                                        "stages:\n  - name: a\n    set: {controller.type: constant}\n"
                                        "    sweep: {zip: {simulation.dt: [1.0e-4, 0.01], simulation.control_period: [1.0e-4, 0.01]}}\n");
  StudyRunOptions o;
  o.out_dir = (dir() / "fail_out").string();
  fs::remove_all(o.out_dir);
  const auto r = run_study(load_study(f), o);
  CHECK(r.any_failed);
  const std::string t = slurp(o.out_dir + "/a.csv");
  CHECK_THAT(t, Catch::Contains(",ok,1.0e-4,") && Catch::Contains(",diverged,0.01,") && Catch::Contains("diverged at t = "));
}

TEST_CASE("resume after kill -9 gives the same table as an uninterrupted run, for any thread count", "[study][resume]") {
  const auto f = write("long.yaml",
                       "raisc: study\nname: long\nseed: 8\nbase: {simulation: {duration: 8}, controller: {type: hosm}}\n"
                       "stages:\n  - name: mc\n    sweep: {replicates: 60}\n    summary: true\n");
  const std::string ref = (dir() / "ref").string(), cut = (dir() / "cut").string();
  fs::remove_all(ref);
  fs::remove_all(cut);
  StudyRunOptions o;
  o.out_dir = ref;
  o.threads = 2;
  run_study(load_study(f), o);
  // Start a real run with one thread and kill it while it works.
  const pid_t pid = fork();
  if (pid == 0) {
    execl(RAISC_BINARY, RAISC_BINARY, "run", f.c_str(), "--out", cut.c_str(), "--threads", "1", (char*)nullptr);
    _exit(127);
  }
  const std::string journal = cut + "/.journal/mc.csv";
  for (int i = 0; i < 400; ++i) {  // wait until some cases are journaled
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (fs::exists(journal) && fs::file_size(journal) > 300) break;
  }
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  REQUIRE(WIFSIGNALED(st));
  REQUIRE(fs::exists(journal));
  CHECK_FALSE(fs::exists(cut + "/mc.csv"));  // no half-written table
  // Resume with the same binary (a journal from another binary is not resumed).
  const std::string log = cut + ".log";
  const std::string cmd = std::string(RAISC_BINARY) + " run " + f + " --out " + cut + " --threads 1 --resume 2> " + log;
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string said = slurp(log);
  const auto at = said.find(" from the journal)");
  REQUIRE(at != std::string::npos);
  const int resumed = std::stoi(said.substr(said.rfind('(', at) + 1));
  CHECK(resumed > 0);
  CHECK(resumed < 60);
  CHECK(slurp(cut + "/mc.csv") == slurp(ref + "/mc.csv"));
  CHECK(slurp(cut + "/mc_summary.csv") == slurp(ref + "/mc_summary.csv"));
  CHECK_FALSE(fs::exists(journal));
}

TEST_CASE("two stages on one output file are refused by check and run before any stage runs", "[study][hardening]") {
  // Failed before the fix: s's summary and stage s_summary's table were
  // both s_summary.csv; check and run accepted it and one was overwritten.
  const fs::path d = raisc::test::scratch("stage_collision");
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string study = (d / "c.yaml").string();
  std::ofstream(study) << "raisc: study\nname: c\nseed: 1\nbase: {simulation: {duration: 1, settle_time: 0.2}}\nstages:\n"
                          "  - {name: s, summary: true, sweep: {replicates: 2}}\n"
                          "  - {name: s_summary, sweep: {replicates: 2}}\n";
  try {
    (void)load_study(study);
    FAIL("the collision was accepted");
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("c.yaml:7:") != std::string::npos);
    CHECK(m.find("stage s_summary would write s_summary.csv, which stage s (simulate) writes too") != std::string::npos);
  }
  const std::string cmd = std::string(RAISC_BINARY) + " run " + study + " --out " + (d / "out").string() + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(st) == 2);
  CHECK_FALSE(fs::exists(d / "out" / "s.csv"));
}

TEST_CASE("every file a study run writes is one its stage kind declares (StageKind::outputs)", "[study]") {
  // Quick profiles: the preview study (simulate, pareto, report) and the
  // chained example (fit-actuator, tune, simulate, train-classifier).
  for (const char* name : {"preview.yaml", "examples/tune_then_evaluate.yaml"}) {
    const std::string study = std::string(RAISC_SOURCE_DIR) + "/studies/" + name;
    const fs::path out = raisc::test::scratch("declared_outputs") / fs::path(name).stem();
    fs::remove_all(out);
    const std::string cmd = std::string(RAISC_BINARY) + " run " + study + " --profile quick --out " + out.string() + " > /dev/null 2>&1";
    REQUIRE(WEXITSTATUS(std::system(cmd.c_str())) == 0);
    const StudySpec s = load_study(study, "quick");
    std::set<std::string> declared;
    for (const StudyStage& st : s.stages)
      for (const auto& f : find_stage_kind(st.kind)->outputs(st)) declared.insert(f), declared.insert(f + ".json");
    int files = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string n = e.path().filename().string();
      if (n == ".lock" || n == ".journal") continue;
      INFO(name << ": " << n);
      CHECK(declared.count(n) == 1);
      ++files;
    }
    CHECK(files > 20);
  }
}

TEST_CASE("a stage that fails during its commit leaves no table under the old version's key", "[study][resume][hardening]") {
  // Failed before the fix: the old sidecar (the cache's key) stayed beside
  // the new table, so going back to the old study with --resume took the
  // new table for the old one's.
  const fs::path d = raisc::test::scratch("commit_key");
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string study = (d / "k.yaml").string();
  auto write_study = [&](int reps) {
    std::ofstream(study) << "raisc: study\nname: k\nseed: 1\nbase: {simulation: {duration: 1, settle_time: 0.2}}\nstages:\n"
                            "  - {name: s, summary: true, sweep: {replicates: " << reps << "}}\n";
  };
  const fs::path out = d / "out";
  auto run = [&](const std::string& extra) {
    const std::string cmd = std::string(RAISC_BINARY) + " run " + study + " --out " + out.string() + extra + " > /dev/null 2>&1";
    return WEXITSTATUS(std::system(cmd.c_str()));
  };
  auto rows = [&] {
    std::ifstream in(out / "s.csv");
    int n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n - 1;
  };
  write_study(2);
  REQUIRE(run("") == 0);
  REQUIRE(rows() == 2);
  fs::copy_file(out / "s_summary.csv", d / "keep.csv");
  fs::copy_file(out / "s_summary.csv.json", d / "keep.csv.json");
  // Version 2 commits its table, then cannot write its summary (a directory there).
  write_study(3);
  fs::remove(out / "s_summary.csv");
  fs::create_directory(out / "s_summary.csv");
  CHECK(run("") == 1);
  CHECK(rows() == 3);
  CHECK_FALSE(fs::exists(out / "s.csv.json"));
  // Back to version 1, its summary as it was: the stage is recomputed.
  fs::remove(out / "s_summary.csv");
  fs::copy_file(d / "keep.csv", out / "s_summary.csv");
  fs::copy_file(d / "keep.csv.json", out / "s_summary.csv.json", fs::copy_options::overwrite_existing);
  write_study(2);
  CHECK(run(" --resume") == 0);
  CHECK(rows() == 2);
}
