// Strict YAML configuration: locations, dotted paths, suggestions, types,
// values, overrides and the resolved dump.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/scenario/yaml_config.hpp"
#include "tests/support/scratch_dir.hpp"

using namespace raisc;

namespace {
std::string write_yaml(const std::string& name, const std::string& text) {
  const auto dir = raisc::test::scratch("yaml_test");
  const std::string p = (dir / name).string();
  std::ofstream(p) << text;
  return p;
}
ScenarioConfig load(const std::string& path) {
  ScenarioConfig cfg;
  ConfigSources src;
  load_yaml_file(path, cfg, src);
  check_valid(cfg, src);
  return cfg;
}
}  // namespace

TEST_CASE("a valid file sets every section", "[yaml]") {
  const auto p = write_yaml("ok.yaml",
                            "vehicle:\n  sprung_mass: 350\n  damping: 1200\n"
                            "road:\n  class: C\n  speed_kmh: 60\n"
                            "simulation: {duration: 5, seed: 7}\n"
                            "sensor:\n  stroke_noise: 2.5e-3\n");
  const ScenarioConfig c = load(p);
  CHECK(c.vehicle.sprung_mass == 350.0);
  CHECK(c.vehicle.damping == 1200.0);
  CHECK(c.road.road_class == "C");
  CHECK(c.road.speed_kmh == 60.0);
  CHECK(c.simulation.duration == 5.0);
  CHECK(c.simulation.seed == 7u);
  CHECK(c.sensor.stroke_noise == 2.5e-3);
}

TEST_CASE("an unknown key names file, line, column, path and the nearest key", "[yaml]") {
  const auto p = write_yaml("typo.yaml", "vehicle:\n  sprung_mas: 350\n");
  CHECK_THROWS_WITH(load(p), Catch::Contains("typo.yaml:2:3") &&
                                 Catch::Contains("unknown key 'vehicle.sprung_mas'") &&
                                 Catch::Contains("did you mean 'vehicle.sprung_mass'"));
  const auto q = write_yaml("section.yaml", "vehicel:\n  sprung_mass: 350\n");
  CHECK_THROWS_WITH(load(q), Catch::Contains("section.yaml:1:1") && Catch::Contains("unknown key 'vehicel'"));
}

TEST_CASE("a wrong type is rejected with the location", "[yaml]") {
  const auto p = write_yaml("type.yaml", "simulation:\n  duration: ten\n");
  CHECK_THROWS_WITH(load(p), Catch::Contains("type.yaml:2:13") && Catch::Contains("simulation.duration") &&
                                 Catch::Contains("expected a number"));
  const auto q = write_yaml("int.yaml", "road:\n  harmonics: 2.5\n");
  CHECK_THROWS_WITH(load(q), Catch::Contains("int.yaml:2:14") && Catch::Contains("expected an integer"));
  const auto s = write_yaml("map.yaml", "vehicle: 3\n");
  CHECK_THROWS_WITH(load(s), Catch::Contains("map.yaml:1:10") && Catch::Contains("is a section"));
  const auto seed = write_yaml("seed.yaml", "simulation:\n  seed: -4\n");
  CHECK_THROWS_WITH(load(seed), Catch::Contains("seed.yaml:2:9") && Catch::Contains("non-negative integer seed"));
}

TEST_CASE("a bad value is rejected with the location and the rule", "[yaml]") {
  const auto p = write_yaml("value.yaml", "vehicle:\n  damping: 10\n  sprung_mass: -3\n");
  CHECK_THROWS_WITH(load(p), Catch::Contains("value.yaml:3:16") && Catch::Contains("vehicle.sprung_mass = -3") &&
                                 Catch::Contains("must be a finite number > 0"));
  const auto q = write_yaml("class.yaml", "road:\n  class: Z\n");
  CHECK_THROWS_WITH(load(q), Catch::Contains("class.yaml:2:10") && Catch::Contains("road.class = Z"));
  const auto r = write_yaml("period.yaml", "simulation:\n  dt: 1e-4\n  control_period: 1.5e-4\n");
  CHECK_THROWS_WITH(load(r), Catch::Contains("period.yaml:3:19") && Catch::Contains("integer multiple"));
  const auto t = write_yaml("choice.yaml", "road:\n  type: bumpy\n");
  CHECK_THROWS_WITH(load(t), Catch::Contains("choice.yaml:2:9") && Catch::Contains("not one of iso, sequence, profile, flat"));
}

TEST_CASE("invalid YAML syntax gives the parser's location", "[yaml]") {
  const auto p = write_yaml("syntax.yaml", "vehicle:\n  sprung_mass: [1, 2\n");
  CHECK_THROWS_WITH(load(p), Catch::Contains("syntax.yaml:") && Catch::Contains("invalid YAML"));
  CHECK_THROWS_WITH(load("/nonexistent/raisc.yaml"), Catch::Contains("cannot open"));
}

TEST_CASE("road sequences parse strictly", "[yaml]") {
  const auto p = write_yaml("seq.yaml",
                            "road:\n  type: sequence\n  sequence:\n    - {class: A, duration: 10}\n"
                            "    - {class: B, duration: 5}\n");
  const ScenarioConfig c = load(p);
  REQUIRE(c.road.sequence.size() == 2);
  CHECK(c.road.sequence[1].road_class == "B");
  CHECK(c.road.sequence_duration() == 15.0);
  const auto q = write_yaml("seqbad.yaml", "road:\n  type: sequence\n  sequence:\n    - {klass: A, duration: 10}\n");
  CHECK_THROWS_WITH(load(q), Catch::Contains("seqbad.yaml:4:5") && Catch::Contains("item 1 (line 4)") &&
                                 Catch::Contains("unknown key 'klass'"));
  const auto r = write_yaml("seqval.yaml", "road:\n  type: sequence\n  sequence:\n    - {class: A, duration: -1}\n");
  CHECK_THROWS_WITH(load(r), Catch::Contains("road.sequence[0].duration = -1"));
}

TEST_CASE("overrides by --set use the same paths and rules", "[yaml]") {
  ScenarioConfig cfg;
  ConfigSources src;
  apply_assignment("vehicle.sprung_mass=350", cfg, src);
  CHECK(cfg.vehicle.sprung_mass == 350.0);
  CHECK_THROWS_WITH(apply_assignment("vehicle.sprungmass=350", cfg, src),
                    Catch::Contains("--set vehicle.sprungmass=350") && Catch::Contains("did you mean 'vehicle.sprung_mass'"));
  CHECK_THROWS_WITH(apply_assignment("vehicle.sprung_mass", cfg, src), Catch::Contains("expected dotted.path=value"));
  apply_assignment("vehicle.damping=-5", cfg, src);
  CHECK_THROWS_WITH(check_valid(cfg, src), Catch::Contains("--set vehicle.damping=-5") && Catch::Contains("vehicle.damping"));
}

TEST_CASE("controller keys depend on controller.type", "[yaml]") {
  const auto p = write_yaml("ctrl.yaml", "controller:\n  valve_command: 1e-6\n");
  CHECK_THROWS_WITH(load(p), Catch::Contains("ctrl.yaml:2:3") && Catch::Contains("not a key of controller type 'passive'") &&
                                 Catch::Contains("constant"));
  const auto q = write_yaml("ctrl2.yaml", "controller:\n  valve_command: 1e-6\n  type: constant\n");
  CHECK(load(q).controller.constant.valve_command == 1e-6);
}

TEST_CASE("the resolved configuration round-trips", "[yaml]") {
  ScenarioConfig a;
  a.vehicle.sprung_mass = 300.0;
  a.road.type = "sequence";
  a.road.sequence = {{"A", 3.0}, {"C", 4.0}};
  const YAML::Node y = resolved_yaml(a);
  ScenarioConfig b;
  ConfigSources src;
  apply_yaml(y, "dump", b, src);
  CHECK(b.vehicle.sprung_mass == 300.0);
  REQUIRE(b.road.sequence.size() == 2);
  CHECK(b.road.sequence[1].duration == 4.0);
}
