// `raisc simulate` as a user runs it: output contract, exit codes, nothing
// written on rejected input.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {
struct Run {
  int code;
  std::string out;
};
Run run(const std::string& args) {
  const fs::path dir = raisc::test::scratch("cli_test");
  static int counter = 0;  // (the directory is this process's own)
  const std::string out = (dir / ("stdout_" + std::to_string(counter++) + ".txt")).string();
  const std::string cmd = std::string(RAISC_BINARY) + " " + args + " > " + out + " 2>&1";
  const int st = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}
std::string tmp(const std::string& name) {
  return (raisc::test::scratch("cli_test") / name).string();
}
}  // namespace

TEST_CASE("metrics to stdout print a header and one row", "[cli]") {
  const Run r = run("simulate --road A --duration 2 --metrics -");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("controller,road,speed_kmh,duration_s"));
  for (const char* col : {",rms_body_acc_m_s2,", ",rms_body_acc_wk_m_s2,", ",max_abs_stroke_m,", ",rms_stroke_m,",
                          ",max_abs_force_N,", ",max_tire_load_ratio,", ",rms_tire_load_ratio,", ",constraints_ok,", ",status,"})
    CHECK_THAT(r.out, Catch::Contains(col));
  CHECK_THAT(r.out, Catch::Contains("\npassive,A,40,2,"));
}

TEST_CASE("rejected input writes nothing and exits 2", "[cli]") {
  const std::string cfg = tmp("bad.yaml");
  std::ofstream(cfg) << "vehicle:\n  sprung_mass: 350\n  dampng: 3\n";
  const std::string metrics = tmp("never.csv");
  fs::remove(metrics);
  const Run r = run("simulate --config " + cfg + " --metrics " + metrics + " --trace " + tmp("never_trace.csv"));
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("bad.yaml:3:3") && Catch::Contains("did you mean 'vehicle.damping'"));
  CHECK_FALSE(fs::exists(metrics));
  CHECK_FALSE(fs::exists(tmp("never_trace.csv")));
  const Run s = run("simulate --set simulation.dt=0 --metrics " + metrics);
  CHECK(s.code == 2);
  CHECK_THAT(s.out, Catch::Contains("simulation.dt = 0"));
  CHECK_FALSE(fs::exists(metrics));
  CHECK(run("simulate --road Q").code == 2);
}

TEST_CASE("a diverged run writes its row and exits 3", "[cli]") {
  const std::string metrics = tmp("diverged.csv");
  const Run r = run("simulate --controller constant --set simulation.dt=0.01 --set simulation.control_period=0.01 "
                    "--metrics " + metrics);
  CHECK(r.code == 3);
  std::ifstream in(metrics);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK_THAT(ss.str(), Catch::Contains(",diverged,") && Catch::Contains("diverged at t = "));
}

TEST_CASE("help explains the options with units", "[cli]") {
  const Run r = run("simulate --help");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("--speed") && Catch::Contains("km/h") && Catch::Contains("--trace"));
  const Run k = run("keys");
  CHECK_THAT(k.out, Catch::Contains("vehicle.sprung_mass  [number, kg]"));
}

TEST_CASE("raisc tune writes a database that simulate --gains reads", "[cli][tune]") {
  const std::string db = tmp("tuned.yaml"), table = tmp("table.csv"), log = tmp("log.csv");
  const Run t = run("tune --controller skyhook --road B,A --swarm 4 --iterations 3 --duration 1.5 "
                    "--set simulation.settle_time=0.5 --held-out 1 --out " + db + " --table " + table + " --log " + log);
  REQUIRE(t.code == 0);
  // Not a terminal: one summary per road, in the order of --road (the
  // roads run side by side and end in any order; the log does not).
  const auto at_b = t.out.find("raisc tune skyhook B:"), at_a = t.out.find("raisc tune skyhook A:");
  REQUIRE(at_b != std::string::npos);
  REQUIRE(at_a != std::string::npos);
  CHECK(at_b < at_a);
  const Run s = run("simulate --road B --duration 1.5 --gains " + db);
  CHECK(s.code == 0);
  CHECK_THAT(s.out, Catch::Contains("\nskyhook,B,"));
  std::ifstream in(table);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK_THAT(ss.str(), Catch::StartsWith("controller,road,parameter,range_lo,range_hi,ours,paper\nskyhook,B,c_sky,0,20000,"));
  // Bad options: nothing written.
  const std::string never = tmp("never_db.yaml");
  CHECK(run("tune --controller passive --out " + never).code == 2);
  CHECK(run("tune --controller hosm --optimizer nlopt:NOPE --out " + never).code == 2);
  CHECK(run("tune --controller hosm --road X --out " + never).code == 2);
  CHECK_FALSE(fs::exists(never));
}

TEST_CASE("the fitted actuator file plugs into simulate and tune unchanged", "[cli][fit]") {
  const std::string bench = tmp("bench.csv"), truth = tmp("truth.yaml"), fitted = tmp("fitted.yaml"), rep = tmp("fit.csv");
  REQUIRE(run("bench-data --out " + bench + " --truth " + truth + " --noise 0.01 --set actuator.alpha=4e13").code == 0);
  const Run f = run("fit-actuator --data " + bench + " --truth " + truth + " --out " + fitted + " --report " + rep +
                    " --initial alpha=1e14");
  REQUIRE(f.code == 0);
  const Run s = run("simulate --controller hosm --duration 1.5 --config " + fitted);
  CHECK(s.code == 0);
  const Run t = run("tune --controller skyhook --road B --swarm 3 --iterations 2 --duration 1.5 --held-out 0 --config " +
                    fitted + " --out " + tmp("fit_db.yaml"));
  CHECK(t.code == 0);
  // Nothing held out: the summary says so, not NaN.
  CHECK_THAT(t.out, Catch::Contains("no held-out roads") && !Catch::Contains("nan"));
  std::ifstream in(fitted);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto at = text.find("# alpha = ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(text.substr(at + 10)) == Approx(4e13).epsilon(0.01));  // the record's truth, 1 % noise
  // Partly identified (valve closed: Cd_w weak): exit 0, the file says so
  // with weak: [Cd_w], and simulate notes it when it reads the file.
  const std::string flat = tmp("flat.csv"), partly = tmp("partly_fit.yaml");
  REQUIRE(run("bench-data --out " + flat + " --command-amplitude 0").code == 0);
  const Run p = run("fit-actuator --data " + flat + " --out " + partly);
  CHECK(p.code == 0);
  CHECK_THAT(p.out, Catch::Contains("partly identified") && Catch::Contains("weak: Cd_w"));
  {
    std::ifstream pin(partly);
    std::stringstream ps;
    ps << pin.rdbuf();
    CHECK_THAT(ps.str(), Catch::Contains("weak: [Cd_w]"));
  }
  const Run ps = run("simulate --controller passive --duration 1.5 --config " + partly);
  CHECK(ps.code == 0);
  CHECK_THAT(ps.out, Catch::Contains("weak: Cd_w") && Catch::Contains("did not determine"));
  // Nothing identifiable (no piston motion: alpha only in products): exit 3, no fitted file.
  const std::string still = tmp("still.csv"), never = tmp("never_fit.yaml");
  REQUIRE(run("bench-data --out " + still + " --stroke 0").code == 0);
  const Run n = run("fit-actuator --data " + still + " --out " + never);
  CHECK(n.code == 3);
  CHECK_THAT(n.out, Catch::Contains("not identifiable") && Catch::Contains("nothing is identifiable"));
  CHECK_FALSE(fs::exists(never));
  CHECK(run("fit-actuator --data " + bench + " --fix Q=3").code == 2);
  CHECK(run("fit-actuator --data " + bench + " --fit alpha --fix alpha=1e13").code == 2);
}

TEST_CASE("classify and features read a measured signal and reject bad ones", "[cli][classify]") {
  const std::string model = tmp("cls.yaml");
  REQUIRE(run("train-classifier --train-duration 12 --test-duration 4 --out " + model).code == 0);
  // A 3 s signal at 1 kHz (above the classifier's 200 Hz).
  const std::string sig = tmp("sig.csv");
  {
    std::ofstream o(sig);
    o << "time_s,acceleration_m_s2\n";
    for (int i = 0; i <= 3000; ++i) o << i * 1e-3 << "," << std::sin(i * 0.031) + 0.3 * std::sin(i * 0.11) << "\n";
  }
  const Run c = run("classify --model " + model + " --in " + sig);
  REQUIRE(c.code == 0);
  CHECK_THAT(c.out, Catch::StartsWith("t_s,class,p_A,p_B,p_C,status,reason\n0.5,,,,,none,\n"));
  CHECK_THAT(c.out, Catch::Contains("\n1,"));
  const Run f = run("features --model " + model + " --in " + sig);
  REQUIRE(f.code == 0);
  CHECK_THAT(f.out, Catch::StartsWith("t_s,VAR(time),SRA(time),RMS(time),VAR("));
  auto bad = [&](const std::string& name, const std::string& text) {
    const std::string p = tmp(name);
    std::ofstream(p) << text;
    return run("classify --model " + model + " --in " + p);
  };
  const Run cols = bad("cols.csv", "t,a,b\n0,1,2\n");
  CHECK(cols.code == 2);
  CHECK_THAT(cols.out, Catch::Contains("cols.csv:1: no column 't_s'"));
  const Run nan = bad("nan.csv", "t,a\n0,1\n0.001,nan\n");
  CHECK_THAT(nan.out, Catch::Contains("nan.csv:3:2"));
  std::string shortsig = "t,a\n";
  for (int i = 0; i < 100; ++i) shortsig += std::to_string(i * 0.005) + ",0.1\n";
  CHECK_THAT(bad("short.csv", shortsig).out, Catch::Contains("shorter than one frame"));
  std::string slow = "t,a\n";
  for (int i = 0; i < 400; ++i) slow += std::to_string(i * 0.01) + ",0.1\n";
  CHECK_THAT(bad("slow.csv", slow).out, Catch::Contains("below the classifier"));
  CHECK_THAT(run("classify --model " + sig + " --in " + sig).out, Catch::Contains("not a raisc road classifier"));
}

TEST_CASE("classify reads raisc's own trace, at any speed, with a status per frame", "[cli][classify]") {
  const std::string trace = tmp("trace_c.csv"), metrics = tmp("trace_c_metrics.csv");
  REQUIRE(run("simulate --controller passive --road C --speed 55 --duration 6 --trace " + trace + " --metrics " + metrics).code == 0);
  const Run iso = run("classify --method iso_psd --in " + trace + " --speed 55");
  REQUIRE(iso.code == 0);
  CHECK_THAT(iso.out, Catch::StartsWith("t_s,class,p_A,p_B,p_C,p_D,p_E,p_F,p_G,p_H,status,reason\n0.5,,,,,,,,,,none,\n1,C,"));
  int frames = 0, right = 0;
  std::istringstream lines(iso.out);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    if (line.find(",ok,") == std::string::npos) continue;
    ++frames;
    right += line.substr(a + 1, b - a - 1) == "C";
  }
  CHECK(frames == 11);  // output instants 1, 1.5, ..., 6 s
  CHECK(right >= 10);
  CHECK(iso.out.find(",unknown,") == std::string::npos);
  // A model trained at 40 km/h says 'unknown' at 55 instead of a class.
  const std::string model = tmp("cls40.yaml");
  REQUIRE(run("train-classifier --train-duration 12 --test-duration 4 --out " + model).code == 0);
  const Run pnn = run("classify --model " + model + " --in " + trace + " --speed 55");
  REQUIRE(pnn.code == 0);
  CHECK_THAT(pnn.out, Catch::Contains(",,,,unknown,speed 55 km/h outside the trained 40-40 km/h\n"));
  CHECK_THAT(run("classify --model " + model + " --in " + trace + " --column body_acc_m_s2").out,
             Catch::Contains("\n1,"));
}

TEST_CASE("shipped studies validate, run and check report errors and failures by exit code", "[cli][study]") {
  for (const char* s : {"passive_grid", "road_monte_carlo", "tune_then_evaluate"}) {
    const Run c = run(std::string("check ") + RAISC_SOURCE_DIR + "/studies/examples/" + s + ".yaml");
    INFO(s << ": " << c.out);
    CHECK(c.code == 0);
    CHECK_THAT(c.out, Catch::Contains("closed-loop simulations in all"));
    CHECK(run(std::string("check ") + RAISC_SOURCE_DIR + "/studies/examples/" + s + ".yaml --profile quick").code == 0);
  }
  const std::string out = tmp("study_out");
  const Run r = run(std::string("run ") + RAISC_SOURCE_DIR + "/studies/examples/passive_grid.yaml --profile quick --out " + out);
  CHECK(r.code == 0);
  CHECK(fs::exists(out + "/grid.csv"));
  CHECK(fs::exists(out + "/grid_summary.csv.json"));
  // Every stage kind, chained: fit-actuator -> tune -> simulate, tune -> train-classifier.
  const std::string chain = tmp("chain_out");
  const Run t = run(std::string("run ") + RAISC_SOURCE_DIR + "/studies/examples/tune_then_evaluate.yaml --profile quick --out " + chain);
  CHECK(t.code == 0);
  for (const char* f : {"actuator_actuator.yaml", "tune.yaml", "evaluate_summary.csv", "classifier.yaml", "classifier.csv.json"})
    CHECK(fs::exists(chain + "/" + f));
  const std::string bad = tmp("bad_study.yaml");
  std::ofstream(bad) << "raisc: study\nstages:\n  - name: a\n    sweep: {grid: {vehicle.dampng: [1]}}\n";
  const std::string never = tmp("never_study");
  const Run b = run("run " + bad + " --out " + never);
  CHECK(b.code == 2);
  CHECK_THAT(b.out, Catch::Contains("did you mean 'vehicle.damping'"));
  CHECK_FALSE(fs::exists(never));
}
