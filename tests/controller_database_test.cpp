// Gain files (the controller database): the shipped Table 2 file, set
// choice, and bad files rejected with file:line:column, key and range.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/scenario/controller_database.hpp"
#include "tests/support/scratch_dir.hpp"

using namespace raisc;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const auto dir = raisc::test::scratch("db_test");
  const std::string p = (dir / name).string();
  std::ofstream(p) << text;
  return p;
}
const std::string kTable2 = std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml";
}  // namespace

TEST_CASE("the shipped Table 2 gains load and apply per road class", "[database]") {
  const ControllerDatabase db = read_controller_database(kTable2);
  CHECK(db.controller == "hosm");
  CHECK(db.set_names() == "A, B, C");
  ScenarioConfig cfg;
  cfg.road.road_class = "C";
  ConfigSources src;
  apply_gain_set(db, choose_gain_set(db, "", cfg.road), cfg, src);
  CHECK(cfg.controller.type == "hosm");
  CHECK(cfg.controller.hosm.kappa2 == 990.0);
  CHECK(cfg.controller.hosm.beta2 == 2.6);
  CHECK(choose_gain_set(db, "A", cfg.road).gains[0].second == 332.0);
  CHECK_THROWS_WITH(choose_gain_set(db, "Z", cfg.road), Catch::Contains("no gain set 'Z'") && Catch::Contains("A, B, C"));
  cfg.road.road_class = "E";
  CHECK_THROWS_WITH(choose_gain_set(db, "", cfg.road), Catch::Contains("FILE:SET"));
}

TEST_CASE("a database round-trips through write and read", "[database]") {
  ControllerDatabase db;
  db.controller = "skyhook";
  db.sets.push_back({"B", {{"c_sky", 1234.5}, {"c_ground", 10.0}}, {}, {}, {}});
  const std::string p = write("rt.yaml", "");
  write_controller_database(p, db);
  const auto back = read_controller_database(p);
  REQUIRE(back.sets.size() == 1);
  CHECK(back.sets[0].gains[0].first == "c_sky");
  CHECK(back.sets[0].gains[0].second == 1234.5);
}

TEST_CASE("bad gain files are rejected with the location, key and range", "[database]") {
  const auto range = write("range.yaml", "raisc: controller_database\ncontroller: hosm\nsets:\n  B:\n    gains: {kappa1: 1200, kappa2: 1, beta1: 1, beta2: 1}\n");
  const auto db = read_controller_database(range);
  ScenarioConfig cfg;
  ConfigSources src;
  apply_gain_set(db, db.sets[0], cfg, src);
  CHECK_THROWS_WITH(check_valid(cfg, src), Catch::Contains("range.yaml:5:21") && Catch::Contains("controller.kappa1 = 1200") &&
                                               Catch::Contains("[0, 1000]"));
  const auto key = write("key.yaml", "raisc: controller_database\ncontroller: hosm\nsets:\n  B:\n    gains: {kapa1: 12}\n");
  // A gain the design does not have is refused when the database is read.
  CHECK_THROWS_WITH(read_controller_database(key),
                    Catch::Contains("key.yaml:5:13") && Catch::Contains("did you mean 'kappa1'"));
  CHECK_THROWS_WITH(read_controller_database(write("marker.yaml", "controller: hosm\nsets: {B: {gains: {kappa1: 1}}}\n")),
                    Catch::Contains("raisc: controller_database"));
  CHECK_THROWS_WITH(read_controller_database(write("top.yaml", "raisc: controller_database\ncontroller: hosm\ngainz: 1\nsets: {B: {gains: {kappa1: 1}}}\n")),
                    Catch::Contains("top.yaml:3:1") && Catch::Contains("unknown key 'gainz'"));
  CHECK_THROWS_WITH(read_controller_database(write("num.yaml", "raisc: controller_database\ncontroller: hosm\nsets:\n  B:\n    gains: {kappa1: big}\n")),
                    Catch::Contains("num.yaml:5:21") && Catch::Contains("expected a number"));
  CHECK_THROWS_WITH(read_controller_database(write("type.yaml", "raisc: controller_database\ncontroller: pid\nsets: {B: {gains: {k: 1}}}\n")),
                    Catch::Contains("type.yaml:2:13") && Catch::Contains("not a controller type"));
  CHECK_THROWS_WITH(read_controller_database("/nonexistent/db.yaml"), Catch::Contains("cannot open"));
}
