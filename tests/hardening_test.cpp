// The audit's defects (issue: hardening), one regression each, and the bad-
// input catalogue: every entry is a command a user could type with a file
// they could give; each must exit 2 with a message that names where and
// which rule, write nothing, and never crash.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/classify/road_classifier.hpp"
#include "core/config/config_error.hpp"
#include "core/scenario/yaml_config.hpp"
#include "core/scenario/controller_database.hpp"
#include "studies/runner/study_spec.hpp"
#include "tests/support/cli_run.hpp"

using namespace raisc;
using raisc::test::put;
using raisc::test::raisc_cli;
namespace fs = std::filesystem;

namespace {

const std::string kModel = std::string(RAISC_SOURCE_DIR) + "/results/paper/classifier_lambda_1.yaml";
const std::string kHead = "raisc: study\nname: s\nstages:\n";
std::string slurp_model() { return raisc::test::slurp(kModel); }

std::string emit(const YAML::Node& n) {
  YAML::Emitter em;
  em.SetDoublePrecision(17);
  em << n;
  return em.c_str();
}

/// The shipped model with one change.
std::string damaged_model(const std::function<void(YAML::Node&)>& change) {
  YAML::Node n = YAML::LoadFile(kModel);
  change(n);
  return emit(n);
}

/// A bench record with line ends of a carriage return alone, long enough
/// that echoing it as one line would be a 200 kB message.
std::string cr_only_record() {
  std::string s = "time_s,valve_command_m,piston_velocity_m_s,force_N\r";
  for (int i = 0; i < 8000; ++i) s += std::to_string(i * 0.001) + ",0,0," + std::to_string(i) + "\r";
  return s;
}

/// A bench record whose force column is all zero (a disconnected load cell).
std::string zero_force_record() {
  std::string s = "time_s,valve_command_m,piston_velocity_m_s,force_N\n";
  for (int i = 0; i < 4000; ++i)
    s += std::to_string(i * 5e-4) + "," + std::to_string(2e-6 * std::sin(i * 0.01)) + "," +
         std::to_string(0.004 * std::cos(i * 0.005)) + ",0\n";
  return s;
}

/// A signal whose acceleration column is named twice (different values).
std::string duplicate_column_csv() {
  std::string s = "t_s,wheel_acc_m_s2,wheel_acc_m_s2\n";
  for (int i = 0; i < 2000; ++i) s += std::to_string(i / 200.0) + "," + std::to_string(std::sin(i * 0.3)) + ",0\n";
  return s;
}

std::string signal_csv(double rate, double seconds) {
  std::ostringstream os;
  os << "t_s,wheel_acc_m_s2\n";
  for (long i = 0; i <= static_cast<long>(rate * seconds); ++i)
    os << i / rate << ',' << std::sin(2 * M_PI * 3.0 * i / rate) + 0.3 * std::sin(2 * M_PI * 17.0 * i / rate) << '\n';
  return os.str();
}

/// raisc's trace columns that classify reads, with a text column and,
/// when speed > 0, a speed_kmh column (its third value `bad_speed` when given).
std::string trace_csv(double rate, double seconds, double speed = 0, double bad_speed = 0, bool body = true) {
  std::ostringstream os;
  os << "t_s,true_class," << (body ? "body_acc_m_s2," : "") << "wheel_acc_m_s2" << (speed > 0 ? ",speed_kmh" : "") << '\n';
  for (long i = 0; i <= static_cast<long>(rate * seconds); ++i) {
    os << i / rate << ",B,";
    if (body) os << 0.2 * std::sin(2 * M_PI * 1.3 * i / rate) << ',';
    os << std::sin(2 * M_PI * 3.0 * i / rate);
    if (speed > 0) os << ',' << (i == 2 && bad_speed != 0 ? bad_speed : speed);
    os << '\n';
  }
  return os.str();
}

struct BadInput {
  std::string command;                        ///< the subcommand, for the count
  std::string args;                           ///< run in a fresh directory
  std::map<std::string, std::string> files;   ///< inputs placed there first
  std::vector<std::string> expect;            ///< substrings of the message
};

std::vector<BadInput> catalogue() {
  const std::string deep = "a: " + std::string(300, '[') + std::string(300, ']') + "\n";
  const std::string big_field(10 << 20, 'x');
  const std::string sig = signal_csv(1000, 4);
  std::vector<BadInput> v = {
      // simulate
      {"simulate", "simulate --config .", {}, {"is a directory"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "vehicle:\n  sprung_mass: 300\n  sprung_mass: 400\n"}}, {"c.yaml:3:3", "appears twice"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", deep}}, {"c.yaml:1:", "nested"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "vehicle: &v {sprung_mass: *v}\n"}}, {"c.yaml:1:", "nested deeper"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "vehicel: {sprung_mass: 300}\n"}}, {"c.yaml:1:1", "unknown key 'vehicel'"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "vehicle: {sprung_mass: " + big_field + "}\n"}}, {"c.yaml:1:", "expected a number", "characters)"}},
      {"simulate", "simulate --set vehicle.sprung_mass=.nan", {}, {"--set", "finite"}},
      {"simulate", "simulate --set controller.type=hosm --set controller.kappa1=5000", {}, {"controller.kappa1 = 5000", "[0, 1000]"}},
      {"simulate", "simulate --duration 20000 --trace t.csv", {}, {"trace rows", "5e+06", "GB"}},
      {"simulate", "simulate --duration 1e9", {}, {"steps per run", "CPU hours"}},
      {"simulate", "simulate --config missing.yaml", {}, {"missing.yaml", "No such file"}},
      // simulate: sensors and estimators (docs/sensors.md)
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  stroke: {noise: -1}\n"}}, {"c.yaml:3:19", "sensors.stroke.noise", ">= 0"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  wheel_acc: {bandwidth_hz: 4000}\n"}}, {"c.yaml:3:29", "Nyquist"}},
      {"simulate", "simulate --controller skyhook --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  estimator: levant\n"}}, {"c.yaml:3:14", "needs body_vel", "kalman"}},
      {"simulate", "simulate --controller hosm --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  estimator: levant\n  load_pressure: {fitted: false}\n"}}, {"c.yaml:3:14", "needs force"}},
      {"simulate", "simulate --controller hosm --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  estimator: kalman\n  load_pressure: {fitted: false}\n  body_acc: {fitted: false}\n  wheel_acc: {fitted: false}\n"}}, {"c.yaml:3:14", "needs force"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  estimator: luenberger\n"}}, {"c.yaml:3:14", "not one of direct, kalman, levant"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  kalman: {force_intensity: -1}\n"}}, {"c.yaml:3:29", "sensors.kalman.force_intensity", "> 0"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  body_acc: {sample_rate_hz: 161.29}\n  wheel_acc: {sample_rate_hz: 135.14}\n"}}, {"c.yaml:4:", "sensors.wheel_acc.sample_rate_hz", "at most 1000"}},
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "sensors:\n  suite: realistic\n  kalman: {force_bias_intensity: -5}\n"}}, {"c.yaml:3:34", "sensors.kalman.force_bias_intensity", ">= 0"}},
      // tune
      {"tune", "tune --controller hosm --road B --threads 100000", {}, {"--threads", "0 to 1024"}},
      {"tune", "tune --controller hosm --road B --threads -1", {}, {"--threads", "0 to 1024"}},
      {"tune", "tune --controller hosm --road B --held-out -1", {}, {"--held-out -1", "must be >= 0"}},
      {"tune", "tune --controller hosm --road B --aggregate median", {}, {"--aggregate", "worst or quantile:Q"}},
      {"tune", "tune --controller hosm --road B --evaluator simd", {}, {"--evaluator simd", "not one of lanes, scalar"}},
      {"tune", "tune --controller hosm --road B --aggregate quantile:1.5", {}, {"--aggregate", "(0, 1]"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {aggregate: 'quantile:0'}}\n"}}, {"s.yaml:4:", "tune.aggregate", "quantile:Q"}},
      {"tune", "tune --controller hosm --road B --swarm 200000000", {}, {"--swarm 200000000", "must be <= 1e+04"}},
      {"tune", "tune --controller hosm --road B --optimizer nlopt:NOPE", {}, {"nlopt:NOPE", "not an NLopt algorithm"}},
      {"tune", "tune --controller hosm --road Z", {}, {"'Z'", "ISO 8608"}},
      {"tune", "tune --controller passive --road B", {}, {"has no tuned gains"}},
      // bench-data
      {"bench-data", "bench-data --sample-rate 1e12 --out b.csv", {}, {"bench samples", "1e+07", "GB"}},
      {"bench-data", "bench-data --command-amplitude nan --out b.csv", {}, {"--command-amplitude nan", "expected a number"}},
      {"bench-data", "bench-data --record -1 --out b.csv", {}, {"--record"}},
      {"bench-data", "bench-data --noise 2 --out b.csv", {}, {"--noise"}},
      {"bench-data", "bench-data --sample-rate 100 --chirp-high 60 --out b.csv", {}, {"--chirp-high = 60", "sample_rate / 2"}},
      {"bench-data", "bench-data --glitches -3 --out b.csv", {}, {"--glitches = -3"}},
      {"bench-data", "bench-data --design d.yaml --out b.csv", {{"d.yaml", "bench:\n  record: 2\n  strok: 1e-3\n"}}, {"d.yaml:3:3", "strok", "stroke"}},
      {"bench-data", "bench-data --design d.yaml --out b.csv", {{"d.yaml", "bench: {record: 2, chirp_high: 5000}\n"}}, {"d.yaml:1:32", "bench.chirp_high", "sample_rate / 2"}},
      // design-bench
      {"design-bench", "design-bench --max-frequency 100", {}, {"--max-frequency", "min_sample_rate / 10"}},
      {"design-bench", "design-bench --max-samples 1e12", {}, {"max_samples", "GB"}},
      {"design-bench", "design-bench --load-cell-noise 0", {}, {"--load-cell-noise", "> 0 N"}},
      {"design-bench", "design-bench --swarm 1", {}, {"--swarm", "[4, 1000]"}},
      // fit-actuator
      {"fit-actuator", "fit-actuator --data .", {}, {"is a directory"}},
      {"fit-actuator", "fit-actuator --data e.csv", {{"e.csv", "# nothing\n\n"}}, {"e.csv", "no data"}},
      {"fit-actuator", "fit-actuator --data f.csv", {{"f.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0," + big_field + "\n"}}, {"f.csv:2:4", "characters)"}},
      {"fit-actuator", "fit-actuator --data f.csv --fit alpha,beta", {{"f.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,1\n"}}, {"--fit alpha,beta", "'beta' is not one of"}},
      {"fit-actuator", "fit-actuator --data f.csv", {{"f.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,1\n1,0,0,9e9\n2,0,0,8e9\n"}}, {"f.csv:3:4", "beyond anything the actuator model produces"}},
      {"fit-actuator", "fit-actuator --data f.csv --loss huber:5 --huber-scale 7", {{"f.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,1\n"}}, {"--loss huber:5", "give one"}},
      {"fit-actuator", "fit-actuator --data f.csv --segments 0", {{"f.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,1\n"}}, {"--segments", "[1, 10000]"}},
      {"fit-actuator", "fit-actuator --data f.csv --design d.yaml", {{"f.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,1\n"}, {"d.yaml", "bench: {}\nexpected: {alpha: {std_error: -1}}\n"}}, {"d.yaml:2:31", "std_error"}},
      // round 2 (issue: hardening round 2); each failed before its fix
      {"simulate", "simulate --seed -1", {}, {"--seed '-1'", "non-negative integer seed"}},  // was 2^64 - 1
      {"simulate", "simulate --seed 18446744073709551616", {}, {"--seed", "non-negative integer seed"}},
      {"simulate", "simulate --metrics ''", {}, {"--metrics ''", "an empty path"}},  // was ": cannot replace the file"
      {"simulate", "simulate --config /proc/self/status", {}, {"/proc/self/status:1:1", "unknown key"}},  // was read as empty
      {"simulate", "simulate --config c.yaml", {{"c.yaml", "vehicle: {sprung_mass: 300}\n---\nroad: {class: C}\n"}},
       {"c.yaml:3:1", "a second YAML document"}},  // was ignored
      {"classify", "classify --model " + kModel + " --in s.csv", {{"s.csv", duplicate_column_csv()}},
       {"s.csv:1", "'wheel_acc_m_s2' appears twice"}},  // one reader took the first, another the last
      {"fit-actuator", "fit-actuator --data f.csv", {{"f.csv", cr_only_record()}}, {"f.csv:1", "carriage return alone"}},  // was a 200 kB message
      {"bench-data", "bench-data --stroke 1e308 --out b.csv", {}, {"not finite", "--stroke = 1e+308"}},  // wrote inf and nan
      {"simulate", "simulate --set simulation.duration=2 --metrics /dev/null", {}, {"/dev/null: is a character device"}},  // replaced /dev/null, exit 0
      {"check", "check s.yaml --profile quick",
       {{"s.yaml", "raisc: study\nname: s\nprofiles:\n  quick:\n    stages:\n      a: {set: {vehicle.sprng_mass: 3}}\nstages:\n  - {name: a}\n"}},
       {"s.yaml:6:", "did you mean 'vehicle.sprung_mass'"}},  // was located at s.yaml:1:1
      {"fit-actuator", "fit-actuator --data f.csv", {{"f.csv", zero_force_record()}}, {"at every one of its 4000 samples", "nothing was measured"}},  // ran for minutes
      {"simulate", "simulate --set simulation.duration=2 --metrics m.csv --trace m.csv", {}, {"m.csv", "two outputs"}},  // wrote one, then failed
      {"simulate", "simulate --set simulation.duration=2 --metrics m.csv --trace m.csv.json", {}, {"m.csv.json", "two outputs"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - name: a\n    set:\n      vehicle: {sprng_mass: 300}\n"}},
       {"s.yaml:6:16", "a section, not a key", "vehicle.sprung_mass"}},  // no suggestion
      // train-classifier
      {"train-classifier", "train-classifier --signal foo", {}, {"--signal", "wheel_acc"}},
      {"train-classifier", "train-classifier --features 0", {}, {"--features", ">= 1"}},
      {"train-classifier", "train-classifier --train-duration 0", {}, {"--train-duration", "> 0 s"}},
      {"train-classifier", "train-classifier --threads 100000", {}, {"--threads", "0 to 1024"}},
      {"train-classifier", "train-classifier --controller-db d.yaml", {{"d.yaml", "raisc: controller_database\ncontroller: hosm\nsets: {A: {gains: {kapa1: 1}}}\n"}}, {"d.yaml:3:20", "did you mean 'kappa1'"}},
      {"train-classifier", "train-classifier --controller-db d.yaml", {{"d.yaml", "raisc: controller_database\ncontroller: hosm\nsets: {A: {gains: {kappa1: .nan}}}\n"}}, {"d.yaml:3:28", "finite"}},
      // classify: damaged models
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["pnn"]["sigma"] = 0; })}}, {"m.yaml", "pnn.sigma"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["pnn"]["labels"][0] = 7; })}}, {"m.yaml", "pnn.labels[0] = 7"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["pnn"]["patterns"][3] = YAML::Load("[1, 2]"); })}}, {"m.yaml", "pnn.patterns[3]"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["selected"][1] = 40; })}}, {"m.yaml", "selected[1] = 40"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["classes"] = YAML::Load("[A, B]"); })}}, {"m.yaml", "pnn.labels"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["bands"][0] = "aaxada"; })}}, {"m.yaml", "bands"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["features"] = YAML::Load("[VAR(time)]"); })}}, {"m.yaml", "features"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["pnn"]["mean"] = YAML::Load("[1, 2]"); })}}, {"m.yaml", "pnn."}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["pnn"]["stddev"][0] = 0; })}}, {"m.yaml", "pnn.stddev[0]"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["levels"] = 40; })}}, {"m.yaml", "levels"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["filter_order"] = 1000; })}}, {"m.yaml", "filter_order"}},
      {"classify", "classify --model m.yaml --in s.csv", {{"s.csv", sig}, {"m.yaml", damaged_model([](YAML::Node& n) { n["pnn"]["sigma"] = YAML::Load("{a: 1}"); })}}, {"m.yaml:", "pnn.sigma: expected a number"}},
      {"classify", "classify --model m.yaml --in .", {{"m.yaml", slurp_model()}}, {"is a directory"}},
      // classify: traces, speeds, the model-based method (issue 14)
      {"classify", "classify --model m.yaml --in t.csv --column nope", {{"t.csv", trace_csv(1000, 3)}, {"m.yaml", slurp_model()}}, {"t.csv:1", "no column 'nope'", "columns: t_s, true_class"}},
      {"classify", "classify --method iso_psd --in t.csv", {{"t.csv", trace_csv(1000, 3)}}, {"t.csv", "needs the vehicle speed", "--speed"}},
      {"classify", "classify --method iso_psd --in t.csv --speed 0", {{"t.csv", trace_csv(1000, 3)}}, {"--speed", "(0, 300] km/h"}},
      {"classify", "classify --method iso_psd --in t.csv --speed -40", {{"t.csv", trace_csv(1000, 3)}}, {"--speed", "(0, 300] km/h"}},
      {"classify", "classify --method iso_psd --in t.csv", {{"t.csv", trace_csv(1000, 3, 40, -5)}}, {"t.csv:4:5", "speed_kmh", "> 0 km/h"}},
      {"classify", "classify --method iso_psd --in t.csv", {{"t.csv", trace_csv(1000, 3, 40, 55)}}, {"t.csv:4:5", "constant"}},
      {"classify", "classify --method iso_psd --in t.csv --speed 40", {{"t.csv", trace_csv(1000, 3, 0, 0, false)}}, {"t.csv:1", "no column 'body_acc_m_s2'", "iso_psd"}},
      {"classify", "classify --method iso_psd --in t.csv --speed 40", {{"t.csv", trace_csv(100, 20)}}, {"t.csv", "below the classifier"}},
      {"classify", "classify --method iso_psd --in t.csv --speed 40", {{"t.csv", [] { std::string t = trace_csv(1000, 3); return t.replace(t.find("\n0.002,"), 7, "\n0.0025,"); }()}}, {"t.csv:4:1", "uniformly sampled"}},
      {"classify", "classify --model m.yaml --method iso_psd --in t.csv", {{"t.csv", trace_csv(1000, 3)}, {"m.yaml", slurp_model()}}, {"exactly one of --model"}},
      {"classify", "classify --model m.yaml --in t.csv", {{"t.csv", trace_csv(1000, 3)}, {"m.yaml", "raisc: road_classifier\nmethod: iso_psd\nsignal: wheel_acc\nrate_hz: 200\ncutoff_hz: 50\nfilter_order: 4\nframe_s: 1\noverlap: 0.5\nwavelet: db4\nlevels: 6\niso_psd: {sprung_mass: 342.5, unsprung_mass: 40, tire_stiffness: 268000, n_min: 0.011, n_max: 2.83, periods: 3, f_max_fraction: 0.6, waviness: 2, min_bins: 4, tapers: 0}\nclasses: [A, B, C, D, E, F, G, H]\n"}}, {"m.yaml", "iso_psd.tapers"}},
      {"classify", "classify --model m.yaml --in t.csv", {{"t.csv", trace_csv(1000, 3)}, {"m.yaml", damaged_model([](YAML::Node& n) { n["speed_range_kmh"] = YAML::Load("[70, 25]"); })}}, {"m.yaml", "speed_range_kmh"}},
      {"train-classifier", "train-classifier --speeds 25,0", {}, {"--speeds", "(0, 300] km/h"}},
      {"train-classifier", "train-classifier --speeds 25,x", {}, {"--speeds", "a number"}},
      {"train-classifier", "train-classifier --controllers passive,hosm:", {}, {"--controllers", "TYPE:SET"}},
      {"train-classifier", "train-classifier --controllers nope", {}, {"controllers: 'nope'", "controller.type"}},
      {"train-classifier", "train-classifier --controllers skyhook:A", {}, {"controllers: 'skyhook:A'", "holds hosm gains"}},
      {"train-classifier", "train-classifier --classes A,Q", {}, {"--classes", "'Q'"}},
      {"train-classifier", "train-classifier --method iso_psd --speeds 40", {}, {"--method iso_psd", "not trained"}},
      {"classifier-robustness", "classifier-robustness --model m.yaml --classes A,Z", {{"m.yaml", slurp_model()}}, {"--classes", "'Z'"}},
      {"classifier-robustness", "classifier-robustness --model m.yaml --speeds 400", {{"m.yaml", slurp_model()}}, {"--speeds", "(0, 300] km/h"}},
      {"classifier-robustness", "classifier-robustness --model m.yaml --duration 1e9 --out g.csv", {{"m.yaml", slurp_model()}}, {"--duration x cells", "must be <="}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: r, kind: classifier-robustness}\n"}}, {"s.yaml:4:5", "needs classifier_from"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: t, kind: tune, set: {controller.type: hosm}, tune: {roads: [A, B, C]}}\n  - {name: c, kind: train-classifier, gains_from: t}\n  - {name: r, kind: classifier-robustness, classifier_from: c, robustness: {speeds: [40, -1]}}\n"}}, {"s.yaml:6:", "robustness.speeds", "(0, 300] km/h"}},
      // pareto (docs/tuning.md "Pareto fronts")
      {"pareto", "pareto --controller hosm --objectives rms_body_acc", {}, {"--objectives", "at least 2 objectives"}},
      {"pareto", "pareto --controller hosm --evaluator fast", {}, {"--evaluator fast", "not one of lanes, scalar"}},
      {"pareto", "pareto --controller hosm --objectives rms_body_acc,comfort", {}, {"--objectives", "'comfort' is not one of"}},
      {"pareto", "pareto --controller hosm --population 10", {}, {"--population", "multiple of 4"}},
      {"pareto", "pareto --controller hosm --generations 1000000", {}, {"--generations", "must be <="}},
      {"pareto", "pareto --controller hosm --reference-scale 0.5", {}, {"--reference-scale", "(1, 100]"}},
      {"pareto", "pareto --controller passive", {}, {"--controller passive", "has no tuned gains"}},
      {"pareto", "pareto --road B", {}, {"--controller is required", "--model h2"}},
      {"pareto", "pareto --model h2 --objectives rms_body_acc,max_abs_stroke", {}, {"--model h2", "objectives: 'max_abs_stroke' has no closed form"}},
      {"pareto", "pareto --controller hosm --aggregate quantile:2", {}, {"--aggregate", "quantile"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: p, kind: pareto, set: {controller.type: hosm}, pareto: {objectives: [rms_body_acc, rms_body_acc]}}\n"}}, {"s.yaml:4:", "pareto.objectives", "twice"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: p, kind: pareto, pareto: {roads: [C]}}\n"}}, {"s.yaml:4:5", "needs a controller with tuned gains", "model: h2"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: p, kind: tune, set: {controller.type: hosm}, pareto: {roads: [C]}}\n"}}, {"s.yaml:4:", "only a stage of kind pareto takes it"}},
      // check / run: study files
      {"check", "check s.yaml", {{"s.yaml", "raisc: study\nname: ../../../x\nstages:\n  - {name: a}\n"}}, {"s.yaml:2:7", "study name"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {swarm: many}}\n"}}, {"s.yaml:4:71", "tune.swarm: expected an integer"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {swarm: 0}}\n"}}, {"s.yaml:4:71", "must be >= 2"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {iterations: -1}}\n"}}, {"s.yaml:4:76", "iterations"}},
            {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, set: {controller.type: hosm, controller.kappa1: 5000}}\n"}}, {"s.yaml:4:20", "controller.kappa1 = 5000", "must be in [0, 1000]"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, set: {controller.type: hosm}, sweep: {grid: {controller.kappa1: [400, 5000]}}}\n"}}, {"sweep, case 1", "controller.kappa1 = 5000"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {swarm: many}}\n"}}, {"s.yaml:4:71", "tune.swarm", "expected an integer"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {roads: [Z]}}\n"}}, {"s.yaml:4:71", "ISO 8608"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {seed: -1}}\n"}}, {"s.yaml:4:70", "tune.seed"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: fit-actuator, fit: {record: -1}}\n"}}, {"s.yaml:4:49", "fit.record"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: t, kind: tune, set: {controller.type: hosm}, tune: {roads: [A, B, C]}}\n  - {name: c, kind: train-classifier, gains_from: t, classifier: {frame: 0}}\n"}}, {"s.yaml:5:74", "classifier.frame"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: t, kind: tune, set: {controller.type: hosm}, tune: {roads: [B]}}\n  - {name: c, kind: train-classifier, gains_from: t}\n"}}, {"s.yaml:5:51", "gain set for at least two of its classes"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: paper-tables}\n"}}, {"s.yaml:4:5", "paper-tables stage reads"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, sweep: {replicates: 2000000000}}\n"}}, {"s.yaml:4:22", "cases", "CPU hours"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, sweep: {grid: {vehicle.damping: [1,2,3,4,5,6,7,8,9,10], vehicle.sprung_mass: [1,2,3,4,5,6,7,8,9,10], vehicle.spring_stiffness: [1,2,3,4,5,6,7,8,9,10]}, replicates: 1000000}}\n"}}, {"cases", "must be <= 1e+06"}},
      {"check", "check s.yaml", {{"s.yaml", "raisc: study\nname: s\nname: t\nstages:\n  - {name: a}\n"}}, {"s.yaml:3:1", "appears twice"}},
      {"check", "check s.yaml --profile q", {{"s.yaml", "raisc: study\nname: s\nbase: &a {x: *a}\nprofiles: {q: {base: *a}}\nstages:\n  - {name: a}\n"}}, {"s.yaml:3:", "nested deeper"}},
      {"check", "check s.yaml", {{"s.yaml", "raisc: study\nstages:\n  - " + std::string(200, '[') + std::string(200, ']') + "\n"}}, {"s.yaml:", "nested"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, sweep: {random: {count: 3, params: {vehicle.dampin: {relative: 0.1}}}}}\n"}}, {"s.yaml:", "did you mean 'vehicle.damping'"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - [a, b]\n"}}, {"s.yaml:4:5", "expected a mapping"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: {a: 1}}\n"}}, {"s.yaml:4:12", "name: expected a text value"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, kind: [x]}\n"}}, {"s.yaml:4:21", "kind: expected a text value"}},
      {"check", "check s.yaml", {{"s.yaml", kHead + "  - {name: a, needs: [{x: 1}]}\n"}}, {"s.yaml:4:", "needs: expected a text value"}},
      {"check", "check .", {}, {"is a directory"}},
      {"run", "run s.yaml --out o", {{"s.yaml", kHead + "  - {name: a, kind: tune, set: {controller.type: hosm}, tune: {swarm: 0}}\n"}}, {"s.yaml:4:71", "must be >= 2"}},
      {"run", "run s.yaml --out o --threads 100000", {{"s.yaml", kHead + "  - {name: a}\n"}}, {"--threads"}},
      {"run", "run s.yaml --out o --only b", {{"s.yaml", kHead + "  - {name: a}\n"}}, {"--only b", "no stage of that name", "stages: a"}},
      {"run", "run s.yaml --out o --timings .", {{"s.yaml", kHead + "  - {name: a}\n"}}, {"--timings .", "is a directory"}},
      // the command line itself (issue 19)
      {"cli", "simulat --road B", {}, {"'simulat' is not a raisc subcommand", "did you mean 'simulate'"}},
      {"cli", "tune --road B", {}, {"--controller is required"}},
      {"cli", "bench-data --road C --out b.csv", {}, {"--road"}},
      {"cli", "fit-actuator --data f.csv --controller hosm", {}, {"--controller"}},
      {"cli", "train-classifier --gains studies/gains/paper_table2.yaml", {}, {"--gains"}},
      {"cli", "passive-study --controller hosm --out p", {}, {"--controller"}},
      {"cli", "simulate --duration 0.5", {}, {"simulation.settle_time = 1", "--set simulation.settle_time=0.125"}},
  };
  return v;
}

}  // namespace

TEST_CASE("bad-input catalogue: exit 2, the location and the rule, nothing written, no crash", "[hardening][cli]") {
  const auto cases = catalogue();
  std::map<std::string, int> per_command;
  int n = 0;
  for (const auto& c : cases) {
    const fs::path d = raisc::test::scratch("bad") / std::to_string(n++);
    fs::remove_all(d);
    fs::create_directories(d);
    for (const auto& [name, text] : c.files) put((d / name).string(), text);
    const auto r = raisc_cli(c.args, d.string());
    INFO("raisc " << c.args << "\n" << r.out.substr(0, 2000));
    CHECK(r.code == 2);
    for (const auto& e : c.expect) CHECK_THAT(r.out, Catch::Contains(e));
    CHECK(r.out.size() < 4000);  // no 10 MB field echoed back
    std::vector<std::string> extra;
    for (const auto& entry : fs::recursive_directory_iterator(d))
      if (!c.files.count(entry.path().filename().string())) extra.push_back(entry.path().string());
    CHECK(extra.empty());
    ++per_command[c.command];
  }
  std::string counts;
  for (const auto& [k, v] : per_command) counts += k + " " + std::to_string(v) + ", ";
  WARN("bad-input catalogue: " << cases.size() << " cases (" << counts << ")");
}

TEST_CASE("a random sweep keeps the key registry alive while it reads a field (use-after-free)", "[hardening][study]") {
  // The shipped Monte Carlo example: the field pointer came from a
  // temporary registry; AddressSanitizer saw the read after free.
  const StudySpec s = load_study(std::string(RAISC_SOURCE_DIR) + "/studies/examples/road_monte_carlo.yaml");
  for (const auto& st : s.stages) CHECK_FALSE(expand_cases(s, st).empty());
}

TEST_CASE("check refuses what run would refuse, before any stage writes", "[hardening][study]") {
  const fs::path d = raisc::test::scratch("check_run");
  put((d / "s.yaml").string(), kHead + "  - {name: first, sweep: {replicates: 2}}\n"
                                       "  - {name: second, kind: tune, set: {controller.type: hosm}, tune: {iterations: -1}}\n");
  const auto r = raisc_cli("run s.yaml --out o", d.string());
  CHECK(r.code == 2);
  CHECK_FALSE(fs::exists(d / "o" / "first.csv"));  // the good first stage did not run either
}

TEST_CASE("a model that passes loading cannot read out of bounds, and sigma 0 is refused", "[hardening][classify]") {
  const ClassifierModel m = load_classifier(kModel);
  CHECK(m.validate_trained().empty());
  ClassifierModel bad = m;
  bad.pnn.sigma = 0;
  CHECK_THAT(bad.validate_trained(), Catch::Contains("pnn.sigma"));
  bad = m;
  bad.pnn.labels.pop_back();
  CHECK_THAT(bad.validate_trained(), Catch::Contains("labels"));
  CHECK_THROWS_AS(m.pnn.probabilities({1.0}), std::invalid_argument);
}

TEST_CASE("fit-actuator on a record sampled every half second fits it through sub-steps", "[hardening][fit]") {
  // 50 samples 0.5 s apart, far beyond the force equation's time scales: the
  // model's sub-steps (1e-4 s) integrate between them; before sub-steps such
  // a record left the finite numbers.
  const fs::path d = raisc::test::scratch("coarse_fit");
  REQUIRE(raisc_cli("bench-data --sample-rate 2 --record 24.5 --chirp-low 0.01 --chirp-high 0.1 --piston-frequency 0.1 "
                    "--out b.csv",
                    d.string())
              .code == 0);
  const auto r = raisc_cli("fit-actuator --data b.csv --out a.yaml --report r.csv", d.string());
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("status ok") && Catch::Contains("245002 RK4 sub-steps"));  // 49 x 5000, + 2 at the located valve zeros
  CHECK(fs::exists(d / "a.yaml"));
}

TEST_CASE("several outputs of one command are all written or none", "[hardening][cli]") {
  const fs::path d = raisc::test::scratch("all_or_nothing");
  put((d / "file").string(), "x");
  // The table's directory is a file: the database must not be written either.
  const auto r = raisc_cli("tune --controller skyhook --road A --swarm 2 --iterations 1 --held-out 0 --duration 3 "
                           "--out db.yaml --table file/table.csv",
                           d.string());
  INFO(r.out);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("file/table.csv"));
  CHECK_THAT(r.out, Catch::Contains("Not a directory"));  // the reason, not just the path
  CHECK_FALSE(fs::exists(d / "db.yaml"));
  const auto b = raisc_cli("bench-data --out b.csv --truth file/t.yaml", d.string());
  CHECK(b.code == 1);
  CHECK_FALSE(fs::exists(d / "b.csv"));
  // The table's path is a directory (the staged files all written, the
  // last rename would fail): none of the files is replaced.
  fs::create_directories(d / "dir.csv");
  const auto t = raisc_cli("tune --controller skyhook --road A --swarm 2 --iterations 1 --held-out 0 --duration 3 "
                           "--out db.yaml --table dir.csv",
                           d.string());
  INFO(t.out);
  CHECK(t.code == 1);
  CHECK_THAT(t.out, Catch::Contains("dir.csv: cannot replace the file: it is a directory"));
  CHECK_FALSE(fs::exists(d / "db.yaml"));
}

TEST_CASE("YAML inputs: duplicate keys, self-referring aliases and deep nesting are refused with a location",
          "[hardening][yaml]") {
  ScenarioConfig cfg;
  ConfigSources src;
  const fs::path d = raisc::test::scratch("yaml_tree");
  put((d / "dup.yaml").string(), "road:\n  class: B\n  class: C\n");
  CHECK_THROWS_WITH(load_yaml_file((d / "dup.yaml").string(), cfg, src),
                    Catch::Contains("dup.yaml:3:3") && Catch::Contains("appears twice"));
  put((d / "db.yaml").string(), "raisc: controller_database\ncontroller: hosm\nsets: {A: {gains: {kappa1: 1}}, A: {gains: {kappa1: 2}}}\n");
  CHECK_THROWS_WITH(read_controller_database((d / "db.yaml").string()), Catch::Contains("appears twice"));
}

TEST_CASE("a stage's set: keeps every value when controller.type is moved first (yaml-cpp Node assignment)",
          "[hardening][study]") {
  // std::stable_partition assigned Nodes in place, which in yaml-cpp rebinds
  // them: the run then saw sensors.suite = kalman although check passed.
  const fs::path d = raisc::test::scratch("set_order");
  put((d / "s.yaml").string(), kHead + "  - {name: a, set: {sensors.suite: realistic, controller.type: skyhook, "
                                       "sensors.estimator: kalman, vehicle.sprung_mass: 350}}\n");
  const StudySpec s = load_study((d / "s.yaml").string());
  const ScenarioConfig c = case_config(s, s.stages[0], expand_cases(s, s.stages[0]).front());
  CHECK(c.controller.type == "skyhook");
  CHECK(c.sensors.suite == "realistic");
  CHECK(c.sensors.estimator == "kalman");
  CHECK(c.vehicle.sprung_mass == 350.0);
}

TEST_CASE("round 2: a write error on stdout is exit 1, not data lost with exit 0", "[hardening][cli]") {
  // Failed before the fix: exit 0 with the metrics lost.
  const std::string cmd = std::string(RAISC_BINARY) + " simulate --set simulation.duration=2 --metrics - > /dev/full 2>/dev/null";
  const int st = std::system(cmd.c_str());
  CHECK(WIFEXITED(st));
  CHECK(WEXITSTATUS(st) == 1);
}

TEST_CASE("round 2: simulate --metrics FILE's sidecar has the resolved configuration and the seeds", "[hardening][cli]") {
  // Failed before the fix: the README promises both in every table's sidecar.
  const fs::path d = raisc::test::scratch("sidecar2");
  fs::remove_all(d);
  fs::create_directories(d);
  const auto r = raisc_cli("simulate --set simulation.duration=2 --seed 7 --metrics m.csv", d.string());
  REQUIRE(r.code == 0);
  const std::string j = raisc::test::slurp((d / "m.csv.json").string());
  CHECK_THAT(j, Catch::Contains("\"seed\": 7"));
  CHECK_THAT(j, Catch::Contains("\"road_seed\""));
  CHECK_THAT(j, Catch::Contains("\"resolved_configuration\""));
  CHECK_THAT(j, Catch::Contains("\"sprung_mass\""));
}


namespace {
/// A one-stage study of two short passive runs, in dir/s.yaml.
std::string tiny_study(const fs::path& dir) {
  const std::string path = (dir / "s.yaml").string();
  put(path,
      "raisc: study\nname: tiny\nseed: 1\nbase:\n  simulation: {duration: 1, settle_time: 0.2}\n"
      "stages:\n  - {name: p, set: {controller.type: passive}, sweep: {replicates: 2}}\n");
  return path;
}
}  // namespace

TEST_CASE("round 2: a temporary is never opened through a link planted at its name", "[hardening][cli]") {
  // Failed before the fix: the temporary was m.csv.tmp.PID, opened with
  // O_TRUNC through whatever was there, so a link at the next PIDs' names
  // wrote the metrics into its target.
  const fs::path d = raisc::test::scratch("tmp_links");
  fs::remove_all(d);
  fs::create_directories(d);
  raisc::test::put((d / "victim.txt").string(), "keep me\n");
  // Links at the PIDs the next processes are likely to get.
  const int pid = static_cast<int>(::getpid());
  for (int k = 1; k < 400; ++k) fs::create_symlink(d / "victim.txt", d / ("m.csv.tmp." + std::to_string(pid + k)));
  const auto r = raisc_cli("simulate --set simulation.duration=2 --metrics m.csv", d.string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(raisc::test::slurp((d / "victim.txt").string()) == "keep me\n");
  CHECK(fs::is_regular_file(d / "m.csv"));
  CHECK(!fs::is_symlink(d / "m.csv"));
  // The output has a regular file's permissions, not mkstemp's 0600.
  CHECK((fs::status(d / "m.csv").permissions() & fs::perms::others_read) != fs::perms::none);
}

TEST_CASE("round 2: OUT/.lock and a stage journal are never written through a link or a FIFO", "[hardening][study]") {
  const fs::path d = raisc::test::scratch("own_files");
  fs::remove_all(d);
  fs::create_directories(d / "out" / ".journal");
  const std::string study = tiny_study(d);
  raisc::test::put((d / "victim.txt").string(), "keep me\n");
  // Failed before the fix: the lock was opened through the link and the pid written into its target.
  fs::create_symlink(d / "victim.txt", d / "out" / ".lock");
  auto r = raisc_cli("run " + study + " --out out", d.string());
  INFO(r.out);
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains(".lock: is a symbolic link"));
  CHECK(raisc::test::slurp((d / "victim.txt").string()) == "keep me\n");
  fs::remove(d / "out" / ".lock");
  // Failed before the fix: run blocked for ever in open() on the FIFO (the
  // test's timeout turns a hang into exit 124).
  REQUIRE(::mkfifo((d / "out" / ".journal" / "p.csv").c_str(), 0644) == 0);
  r = raisc_cli("run " + study + " --out out --resume", d.string());
  INFO(r.out);
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("not a regular file"));
  fs::remove(d / "out" / ".journal" / "p.csv");
  CHECK(raisc_cli("run " + study + " --out out", d.string()).code == 0);
}

TEST_CASE("round 2: a killed run's temporaries are removed by the next run of that directory", "[hardening][study]") {
  // Failed before the fix: NAME.tmp.PID files of a kill during a commit stayed for ever.
  const fs::path d = raisc::test::scratch("leftovers");
  fs::remove_all(d);
  fs::create_directories(d / "out");
  const std::string study = tiny_study(d);
  for (const char* n : {"p.csv.tmp.12345", "p.csv.json.tmp.Ab3dE9", "notes.tmp.txt"}) raisc::test::put((d / "out" / n).string(), "x");
  const auto r = raisc_cli("run " + study + " --out out --resume", d.string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(!fs::exists(d / "out" / "p.csv.tmp.12345"));
  CHECK(!fs::exists(d / "out" / "p.csv.json.tmp.Ab3dE9"));
  CHECK(fs::exists(d / "out" / "notes.tmp.txt"));  // not a raisc temporary's name
  CHECK(fs::is_regular_file(d / "out" / "p.csv"));
}

TEST_CASE("round 2: a gain set that leaves out a tuned gain is refused, naming it", "[hardening][cli]") {
  // Failed before the fix: the set ran with controller.beta2's default, exit 0.
  const fs::path d = raisc::test::scratch("partial_set");
  fs::remove_all(d);
  fs::create_directories(d);
  put((d / "db.yaml").string(),
      "raisc: controller_database\ncontroller: hosm\nsets:\n  C:\n    gains: {kappa1: 417, kappa2: 990, beta1: 14}\n");
  const auto r = raisc_cli("simulate --controller hosm --gains db.yaml:C --set simulation.duration=2 --metrics m.csv", d.string());
  INFO(r.out);
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("db.yaml:5:") && Catch::Contains("sets.C.gains: beta2 missing") &&
                        Catch::Contains("kappa1, kappa2, beta1, beta2"));
  CHECK_FALSE(fs::exists(d / "m.csv"));
}

TEST_CASE("round 2: a body-acceleration model does not read a wheel-acceleration file by position", "[hardening][classify]") {
  // Failed before the fix: t_s,wheel_acc_m_s2 was read as time and the
  // body's acceleration, and frames were classified, exit 0.
  const fs::path d = raisc::test::scratch("body_positional");
  fs::remove_all(d);
  fs::create_directories(d);
  std::string model = raisc::test::slurp(std::string(RAISC_SOURCE_DIR) + "/results/paper/classifier_lambda_1.yaml");
  const auto at = model.find("signal: wheel_acc");
  REQUIRE(at != std::string::npos);
  model.replace(at, 17, "signal: body_acc");
  put((d / "body.yaml").string(), model);
  std::string csv = "t_s,wheel_acc_m_s2\n";
  for (int i = 0; i < 4000; ++i) csv += std::to_string(i / 200.0) + "," + std::to_string(std::sin(0.3 * i)) + "\n";
  put((d / "wheel.csv").string(), csv);
  const auto r = raisc_cli("classify --model body.yaml --in wheel.csv --speed 40 --out c.csv", d.string());
  INFO(r.out);
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("no column 'body_acc_m_s2'") && Catch::Contains("columns: t_s, wheel_acc_m_s2"));
  CHECK_FALSE(fs::exists(d / "c.csv"));
  // Two columns named otherwise are still time and acceleration.
  csv.replace(0, csv.find('\n'), "time,accel");
  put((d / "plain.csv").string(), csv);
  const auto ok = raisc_cli("classify --model body.yaml --in plain.csv --speed 40 --out c.csv", d.string());
  INFO(ok.out);
  CHECK(ok.code == 0);
}

TEST_CASE("round 2: an output directory that cannot be written is exit 1, a failed write", "[hardening][study]") {
  // Failed before the fix: the output lock's open failure was a refused
  // input, exit 2 (docs: 2 is bad input, 1 a failed write). /sys exists
  // and cannot be written, even by root.
  const bool writable = !fs::is_directory("/sys") || [] {
    const int fd = ::open("/sys/.raisc_probe", O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0) return false;
    ::close(fd);
    ::unlink("/sys/.raisc_probe");
    return true;
  }();
  if (writable) {
    WARN("skipped: no existing unwritable directory (/sys) on this machine");
    return;
  }
  const fs::path d = raisc::test::scratch("unwritable_out");
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string study = tiny_study(d);
  const auto r = raisc_cli("run " + study + " --out /sys", d.string());
  INFO(r.out);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("/sys/.lock") && Catch::Contains("not writable"));
}

TEST_CASE("round 2: two outputs on one file are refused before the work", "[hardening][cli]") {
  // Failed before the fix: refused at the commit, after the run (a 3000 s
  // simulation, a whole tuning) had been done.
  const fs::path d = raisc::test::scratch("outputs_apart");
  fs::remove_all(d);
  fs::create_directories(d);
  struct Case {
    std::string args, says;
  };
  for (const Case& k : std::vector<Case>{
           {"simulate --set simulation.duration=3000 --metrics m.csv --trace m.csv", "--trace and --metrics name one file"},
           {"simulate --set simulation.duration=3000 --metrics m.csv --trace m.csv.json", "is the sidecar of --metrics"},
           {"tune --controller skyhook --road B --swarm 50 --iterations 100 --out db.yaml --metrics db.yaml",
            "--out and --metrics name one file"},
           {"tune --controller skyhook --road B --swarm 50 --iterations 100 --metrics m.csv --log m.csv.json", "is the sidecar of --metrics"},
           {"pareto --model h2 --road C --objectives rms_body_acc,sigma3_tire_load_ratio --population 200 --generations 500 --out f.csv --summary f.csv",
            "--out and --summary name one file"}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = raisc_cli(k.args, d.string());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO(k.args << " -> " << r.out);
    CHECK(r.code == 2);
    CHECK_THAT(r.out, Catch::Contains(k.says));
    CHECK(s < 2.0);
    CHECK(fs::is_empty(d));
  }
}
