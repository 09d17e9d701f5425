// Kill and resume, as the audit ran it: every stage kind killed with
// SIGKILL at several points and resumed; the study changed between kill and
// resume; a torn or damaged journal tail; a full disk under the journal;
// two runs on one output directory. After each, the files must equal a
// clean run of the study as it stands at the resume, byte for byte.
#include <catch2/catch.hpp>

#include <chrono>
#include <functional>
#include <csignal>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "studies/runner/stage_journal.hpp"
#include "tests/support/cli_run.hpp"

using raisc::StageJournal;
using raisc::test::put;
using raisc::test::raisc_cli;
using raisc::test::slurp;
namespace fs = std::filesystem;

namespace {

const char* kSimStudy =
    "raisc: study\nname: mc\nseed: 8\nbase: {simulation: {duration: 6}, controller: {type: hosm}}\n"
    "stages:\n  - name: mc\n    sweep: {replicates: REPS}\n    summary: true\n";

/// A study template with its one placeholder replaced by a number.
std::string filled(const std::string& tmpl, const std::string& key, int value) {
  std::string s = tmpl;
  s.replace(s.find(key), key.size(), std::to_string(value));
  return s;
}

std::string sim_study(int reps) { return filled(kSimStudy, "REPS", reps); }

const char* kTuneStudy =
    "raisc: study\nname: tu\nseed: 3\nbase: {simulation: {duration: 3, settle_time: 1}}\n"
    "stages:\n  - {name: tu, kind: tune, set: {controller.type: skyhook}, tune: {roads: [A, B, C], swarm: 6, "
    "iterations: ITER, held_out: 1}}\n";

std::string tune_study(int iterations) { return filled(kTuneStudy, "ITER", iterations); }

const char* kFitClassifierStudy =
    "raisc: study\nname: fc\nseed: 5\n"
    "stages:\n"
    "  - {name: fit, kind: fit-actuator, fit: {record: 2}}\n"
    "  - {name: cls, kind: train-classifier, gains_from: tune, classifier: {train_duration: 12, test_duration: 4, "
    "validation_segment: 3}}\n"
    "  - {name: tune, kind: tune, set: {controller.type: hosm}, tune: {roads: [A, B, C], swarm: 2, iterations: 1, "
    "held_out: 0}}\n";

pid_t start(const std::string& study, const std::string& out, const std::string& extra = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = std::string(RAISC_BINARY) + " run " + study + " --out " + out + " " + extra + " > /dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), (char*)nullptr);
    _exit(127);
  }
  return pid;
}

std::size_t journal_rows(const std::string& journal) {
  if (!fs::exists(journal)) return 0;
  const std::string t = slurp(journal);
  std::size_t n = 0;
  for (char c : t) n += c == '\n';
  return n > 0 ? n - 1 : 0;  // the header
}

/// Waits until `ready()` or a few seconds pass, then kills the run.
void kill_when(pid_t pid, const std::function<bool()>& ready) {
  for (int i = 0; i < 1500 && !ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
}

void same_files(const fs::path& a, const fs::path& b, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    INFO(n);
    REQUIRE(fs::exists(b / n));
    CHECK(slurp((a / n).string()) == slurp((b / n).string()));
  }
}

/// The 40-case simulate study written to `study`, its run into d/cut killed
/// once the journal holds `rows` cases; returns d/cut.
fs::path killed_with_rows(const fs::path& d, const std::string& study, std::size_t rows) {
  put(study, sim_study(40));
  const fs::path cut = d / "cut";
  fs::remove_all(cut);
  const std::string journal = (cut / ".journal" / "mc.csv").string();
  kill_when(start(study, cut.string(), "--threads 1"), [&] { return journal_rows(journal) >= rows; });
  REQUIRE(journal_rows(journal) >= rows);
  return cut;
}

}  // namespace

TEST_CASE("simulate stage: killed at several points and resumed, the tables equal a clean run", "[resume]") {
  const fs::path d = raisc::test::scratch("resume_sim");
  const std::string study = (d / "mc.yaml").string();
  put(study, sim_study(40));
  fs::remove_all(d / "ref");
  REQUIRE(raisc_cli("run " + study + " --out ref --threads 2", d.string()).code == 0);
  for (std::size_t at : {1u, 20u}) {
    const fs::path cut = d / ("cut" + std::to_string(at));
    fs::remove_all(cut);
    const std::string journal = (cut / ".journal" / "mc.csv").string();
    kill_when(start(study, cut.string(), "--threads 1"), [&] { return journal_rows(journal) >= at; });
    REQUIRE(journal_rows(journal) >= at);
    CHECK_FALSE(fs::exists(cut / "mc.csv"));
    const auto r = raisc_cli("run " + study + " --out " + cut.string() + " --threads 2 --resume", d.string());
    INFO(r.out);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("from the journal"));
    same_files(d / "ref", cut, {"mc.csv", "mc_summary.csv"});
    CHECK_FALSE(fs::exists(journal));
  }
}

TEST_CASE("a journal written with another C math library is not resumed", "[resume]") {
  // glibc's math variants without FMA (its tunables) stand for another
  // machine: the journal's rows were computed with other bits, so a resume
  // there starts the stage afresh and gives that machine's own files.
  const char* tunables = "glibc.cpu.hwcaps=-AVX2,-FMA";
  const auto plain = raisc_cli("--version");
  setenv("GLIBC_TUNABLES", tunables, 1);
  const auto other = raisc_cli("--version");
  unsetenv("GLIBC_TUNABLES");
  if (plain.out == other.out) {
    WARN("skipped: this CPU's C math library gives the same bits with and without " << tunables);
    return;
  }
  const fs::path d = raisc::test::scratch("resume_libm");
  const std::string study = (d / "mc.yaml").string();
  const fs::path cut = killed_with_rows(d, study, 5);
  setenv("GLIBC_TUNABLES", tunables, 1);
  const auto r = raisc_cli("run " + study + " --out " + cut.string() + " --resume", d.string());
  fs::remove_all(d / "ref");
  const auto ref = raisc_cli("run " + study + " --out ref", d.string());
  unsetenv("GLIBC_TUNABLES");
  INFO(r.out);
  REQUIRE(r.code == 0);
  REQUIRE(ref.code == 0);
  CHECK_THAT(r.out, Catch::Contains("another version of this stage") && Catch::Contains("C math"));
  same_files(d / "ref", cut, {"mc.csv", "mc_summary.csv"});
}

TEST_CASE("a study changed between kill and resume never mixes rows of the two", "[resume]") {
  const fs::path d = raisc::test::scratch("resume_changed");
  const std::string study = (d / "mc.yaml").string();
  const fs::path cut = killed_with_rows(d, study, 5);
  // The user edits the study (fewer replicates, another seed) and resumes.
  put(study, sim_study(12));
  {
    std::string t = slurp(study);
    t.replace(t.find("seed: 8"), 7, "seed: 9");
    put(study, t);
  }
  const auto r = raisc_cli("run " + study + " --out " + cut.string() + " --resume", d.string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("another version of this stage"));
  fs::remove_all(d / "ref");
  REQUIRE(raisc_cli("run " + study + " --out ref", d.string()).code == 0);
  same_files(d / "ref", cut, {"mc.csv", "mc_summary.csv"});
  // And the new stage hash counts as cached only for the new table.
  const auto again = raisc_cli("run " + study + " --out " + cut.string(), d.string());
  CHECK_THAT(again.out, Catch::Contains("unchanged, not recomputed"));
}

TEST_CASE("a torn or damaged journal tail is dropped and those cases run again", "[resume]") {
  const fs::path d = raisc::test::scratch("resume_torn");
  const std::string study = (d / "mc.yaml").string();
  put(study, sim_study(16));
  fs::remove_all(d / "ref");
  REQUIRE(raisc_cli("run " + study + " --out ref", d.string()).code == 0);
  for (const std::string how : {"cut", "flip", "glue"}) {
    const fs::path cut = d / how;
    fs::remove_all(cut);
    const std::string journal = (cut / ".journal" / "mc.csv").string();
    kill_when(start(study, cut.string(), "--threads 1"), [&] { return journal_rows(journal) >= 6; });
    std::string t = slurp(journal);
    REQUIRE(journal_rows(journal) >= 6);
    if (how == "cut") t.resize(t.size() - 7);                     // a kill or a full disk mid-row
    else if (how == "flip") t[t.rfind('\t') + 3] ^= 0x01;          // a damaged byte in the last row
    else t += "3\t40\t0000000000000000\tpartial row without its end";  // what the old resume glued onto
    put(journal, t);
    const auto r = raisc_cli("run " + study + " --out " + cut.string() + " --resume", d.string());
    INFO(how << "\n" << r.out);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("dropped a damaged or cut-off tail"));
    same_files(d / "ref", cut, {"mc.csv", "mc_summary.csv"});
  }
}

TEST_CASE("a journal write that fails (full disk) stops the stage with the reason, no table", "[resume]") {
  const fs::path d = raisc::test::scratch("resume_full");
  const std::string study = (d / "mc.yaml").string();
  put(study, sim_study(12));
  const fs::path out = d / "out";
  fs::remove_all(out);
  // A disk that fills while the journal grows: files of at most 1 KiB
  // (RLIMIT_FSIZE, its signal ignored, so a write past it fails with
  // EFBIG). The journal goes past it by its eighth row; the lock and the
  // error message stay under it. (The journal is no longer opened through
  // a link to /dev/full: a journal's place must be a regular file.)
  const std::string log = (d / "full.txt").string();
  const std::string cmd = "cd '" + d.string() + "' && trap '' XFSZ && ulimit -f 1 && timeout 300 " + std::string(RAISC_BINARY) +
                          " run " + study + " --out " + out.string() + " > '" + log + "' 2>&1";
  const int st = std::system(cmd.c_str());
  const std::string said = raisc::test::slurp(log);
  INFO(said);
  CHECK(WIFEXITED(st));
  CHECK(WEXITSTATUS(st) == 1);
  CHECK_THAT(said, Catch::Contains("journal write failed") && Catch::Contains("File too large"));
  CHECK_FALSE(fs::exists(out / "mc.csv"));
}

namespace {

/// Leaves `out`'s journal of the tune study holding its first road class
/// only: the stage runs to its end with a directory where its table goes
/// (the files cannot be committed, so the journal stays), then the journal
/// is cut after its first row, as a kill between two roads' ends leaves it.
/// A kill cannot promise that state: the roads run side by side and end
/// within milliseconds of each other.
void journal_with_first_road(const std::string& study, const fs::path& out, const fs::path& dir) {
  fs::remove_all(out);
  fs::create_directories(out / "tu.csv");
  const auto r = raisc_cli("run " + study + " --out " + out.string(), dir.string());
  INFO(r.out);
  REQUIRE(r.code != 0);
  fs::remove(out / "tu.csv");
  const std::string journal = (out / ".journal" / "tu.csv").string();
  REQUIRE(journal_rows(journal) == 3);
  const std::string t = slurp(journal);
  const std::size_t header = t.find('\n');
  put(journal, t.substr(0, t.find('\n', header + 1) + 1));
  REQUIRE(journal_rows(journal) == 1);
}

}  // namespace

TEST_CASE("tune stage: resumed after a road class or a kill, and a changed tune parameter is not resumed", "[resume]") {
  const fs::path d = raisc::test::scratch("resume_tune");
  const std::string study = (d / "tu.yaml").string();
  put(study, tune_study(3));
  fs::remove_all(d / "ref");
  REQUIRE(raisc_cli("run " + study + " --out ref", d.string()).code == 0);
  const std::vector<std::string> files = {"tu.csv", "tu.yaml", "tu_log.csv", "tu_gains.csv"};

  const fs::path cut = d / "cut";
  journal_with_first_road(study, cut, d);
  const auto r = raisc_cli("run " + study + " --out " + cut.string() + " --resume", d.string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("3 cases (1 from the journal)"));
  same_files(d / "ref", cut, files);

  // Killed wherever the kill lands (a road's end or not): the same files.
  const fs::path killed = d / "killed";
  fs::remove_all(killed);
  const std::string jk = (killed / ".journal" / "tu.csv").string();
  kill_when(start(study, killed.string()), [&] { return journal_rows(jk) >= 1 || fs::exists(killed / "tu.csv"); });
  const auto rk = raisc_cli("run " + study + " --out " + killed.string() + " --resume", d.string());
  INFO(rk.out);
  REQUIRE(rk.code == 0);
  same_files(d / "ref", killed, files);

  const fs::path cut2 = d / "cut2";
  journal_with_first_road(study, cut2, d);
  put(study, tune_study(4));
  const auto r2 = raisc_cli("run " + study + " --out " + cut2.string() + " --resume", d.string());
  INFO(r2.out);
  REQUIRE(r2.code == 0);
  CHECK_THAT(r2.out, Catch::Contains("another version of this stage"));
  fs::remove_all(d / "ref4");
  REQUIRE(raisc_cli("run " + study + " --out ref4", d.string()).code == 0);
  same_files(d / "ref4", cut2, files);
}

TEST_CASE("fit-actuator and train-classifier stages: killed mid-stage, rerun identical, and a lost output is redone",
          "[resume]") {
  const fs::path d = raisc::test::scratch("resume_fc");
  const std::string study = (d / "fc.yaml").string();
  put(study, kFitClassifierStudy);
  fs::remove_all(d / "ref");
  REQUIRE(raisc_cli("run " + study + " --out ref", d.string()).code == 0);
  const std::vector<std::string> outputs = {"fit.csv", "fit_actuator.yaml", "tune.csv", "tune.yaml",
                                            "cls.csv", "cls.yaml",          "cls_fig6a.csv", "cls_roc.csv"};
  for (int ms : {50, 400, 1200}) {  // during the fit, the tuning, the classifier
    const fs::path cut = d / ("cut" + std::to_string(ms));
    fs::remove_all(cut);
    const pid_t pid = start(study, cut.string());
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    const auto r = raisc_cli("run " + study + " --out " + cut.string() + " --resume", d.string());
    INFO(ms << " ms\n" << r.out);
    REQUIRE(r.code == 0);
    same_files(d / "ref", cut, outputs);
  }
  // An output the sidecar lists is gone: the stage is not "unchanged".
  fs::remove(d / "ref" / "cls_roc.csv");
  const auto r = raisc_cli("run " + study + " --out ref", d.string());
  CHECK_THAT(r.out, Catch::Contains("stage cls [train-classifier] 1 cases"));
  CHECK(fs::exists(d / "ref" / "cls_roc.csv"));
}

TEST_CASE("two runs on one output directory: the second stops at once and says why", "[resume]") {
  const fs::path d = raisc::test::scratch("resume_lock");
  const std::string study = (d / "mc.yaml").string();
  put(study, sim_study(16));
  const fs::path out = d / "out";
  fs::remove_all(out);
  const pid_t first = start(study, out.string(), "--threads 1");
  for (int i = 0; i < 1000 && !fs::exists(out / ".lock"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto second = raisc_cli("run " + study + " --out " + out.string(), d.string());
  INFO(second.out);
  CHECK(second.code == 2);
  CHECK_THAT(second.out, Catch::Contains("another raisc run (pid " + std::to_string(first)));
  int st = 0;
  waitpid(first, &st, 0);
  CHECK(WIFEXITED(st));
  CHECK(WEXITSTATUS(st) == 0);
  fs::remove_all(d / "ref");
  REQUIRE(raisc_cli("run " + study + " --out ref", d.string()).code == 0);
  same_files(d / "ref", out, {"mc.csv", "mc_summary.csv"});
}

TEST_CASE("journal rows check themselves: length, checksum, index, header", "[resume][journal]") {
  const fs::path d = raisc::test::scratch("journal_unit");
  const std::string p = (d / "j.csv").string();
  fs::remove(p);
  {
    StageJournal j(p, "s", "k1", false, 5);
    j.append(0, "zero");
    j.append(3, "three,with,commas");
  }
  {
    StageJournal j(p, "s", "k1", true, 5);
    CHECK(j.notice().empty());
    REQUIRE(j.rows().size() == 2);
    CHECK(j.rows().at(3) == "three,with,commas");
  }
  {
    StageJournal j(p, "s", "k2", true, 5);  // another stage hash
    CHECK_THAT(j.notice(), Catch::Contains("another version"));
    CHECK(j.rows().empty());
  }
  put(p, slurp(p));  // now empty of rows (a fresh header only)
  {
    StageJournal j(p, "s", "k1", false, 5);
    j.append(1, "one");
  }
  std::string t = slurp(p);
  put(p, t + StageJournal::row(7, "index beyond the cases") + StageJournal::row(2, "after a bad row"));
  {
    StageJournal j(p, "s", "k1", true, 5);
    CHECK(j.rows().size() == 1);  // the bad row and everything after it are dropped
    CHECK_THAT(j.notice(), Catch::Contains("dropped"));
    j.append(2, "two");
  }
  {
    StageJournal j(p, "s", "k1", true, 5);
    CHECK(j.notice().empty());  // the torn tail was cut before the append
    CHECK(j.rows().size() == 2);
  }
  put(p, "not a journal\n");
  StageJournal j(p, "s", "k1", true, 5);
  CHECK_THAT(j.notice(), Catch::Contains("no valid header"));
}
