// RAISC online: the classifier inside the loop picks the gain set; the
// default set before the first frame; bad databases rejected.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>

#include "optimize/classifier/classifier_training.hpp"
#include "core/config/config_error.hpp"
#include "core/control/raisc_controller.hpp"
#include "core/scenario/controller_data.hpp"
#include "core/scenario/run_scenario.hpp"
#include "tests/support/short_training.hpp"
#include "tests/support/scratch_dir.hpp"

using namespace raisc;
namespace fs = std::filesystem;

namespace {

/// RAISC with a database and a classifier model on a sequence of ISO roads.
ScenarioConfig raisc_on_sequence(const std::string& db, const std::string& model, std::vector<RoadSegment> sequence) {
  ScenarioConfig cfg;
  cfg.controller.type = "raisc";
  cfg.controller.raisc.database = db;
  cfg.controller.raisc.classifier = model;
  cfg.road.type = "sequence";
  cfg.road.sequence = std::move(sequence);
  cfg.simulation.duration = 0;
  for (const auto& seg : cfg.road.sequence) cfg.simulation.duration += seg.duration;
  cfg.simulation.trace_decimation = 100;
  return cfg;
}

/// Trace samples after the first frame (before it: the default set B) whose
/// gain set in use is `expected(row)`, and the samples counted (those
/// `skip` does not leave out).
std::pair<int, int> agreement(const Trace& tr, const std::function<int(const TraceRow&)>& expected,
                              const std::function<bool(const TraceRow&)>& skip = {}) {
  int agree = 0, counted = 0;
  for (const auto& row : tr.rows) {
    if (row.t < 1.0 - 1e-9) {
      CHECK(row.controller_mode == 1);
      continue;
    }
    if (skip && skip(row)) continue;
    ++counted;
    agree += row.controller_mode == expected(row);
  }
  return {agree, counted};
}

}  // namespace

TEST_CASE("the online classifier switches the HOSM-NSTSM gain set with the road", "[raisc]") {
  const fs::path dir = raisc::test::scratch("online");
  const std::string db = std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml";
  const ClassifierTrainingConfig t = raisc::test::short_training(30, 4, 4);
  ClassifierTrainingReport rep;
  const std::string model = (dir / "cls.yaml").string();
  save_classifier(model, train_road_classifier(t, rep));

  const ScenarioConfig cfg = raisc_on_sequence(db, model, {{"A", 10}, {"C", 10}, {"B", 10}});
  Trace tr;
  const auto r = run_scenario(cfg, &tr);
  REQUIRE(r.result.status == SimStatus::ok);
  const auto [agree, counted] = agreement(tr, [](const TraceRow& row) { return row.road_class - 'A'; });
  INFO("gain set equals the true class in " << agree << " of " << counted << " samples");
  CHECK(agree > 0.8 * counted);
  // RAISC beats passive on the same roads.
  ScenarioConfig passive = cfg;
  passive.controller.type = "passive";
  CHECK(r.result.metrics.rms_body_acc < run_scenario(passive).result.metrics.rms_body_acc);
}

TEST_CASE("RAISC online with the iso_psd classifier: classes without a set take the nearest set", "[raisc][iso_psd]") {
  const fs::path dir = raisc::test::scratch("online_iso");
  const VehicleParams car;
  const std::string model = (dir / "iso.yaml").string();
  save_classifier(model, iso_psd_model(car.sprung_mass, car.unsprung_mass, car.tire_stiffness));
  // E has no set: the law of C.
  const ScenarioConfig cfg = raisc_on_sequence(std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml", model,
                                               {{"A", 8}, {"C", 8}, {"E", 8}});
  Trace tr;
  const auto r = run_scenario(cfg, &tr);
  REQUIRE(r.result.status == SimStatus::ok);
  const auto [agree, counted] = agreement(
      tr, [](const TraceRow& row) { return std::min(row.road_class - 'A', 2); },
      [](const TraceRow& row) { return std::fmod(row.t, 8.0) < 1.5; });  // the frame still holds the previous class
  INFO("gain set equals the nearest set of the true class in " << agree << " of " << counted << " samples");
  CHECK(agree >= 0.95 * counted);
}

TEST_CASE("RAISC rejects a database or a configuration it cannot use", "[raisc]") {
  RaiscParams p;
  CHECK_THAT(p.validate(), Catch::Contains("controller.database"));
  const fs::path dir = raisc::test::scratch("online_bad");
  const std::string sky = (dir / "sky.yaml").string();
  std::ofstream(sky) << "raisc: controller_database\ncontroller: skyhook\nsets: {A: {gains: {c_sky: 1}}}\n";
  p.database = sky;
  p.classifier = (dir / "missing.yaml").string();
  ControllerConfig c;
  c.type = "raisc";
  c.raisc = p;
  CHECK_THROWS_WITH(make_scenario_controller(c, DesignModel{}), Catch::Contains("cannot open"));
}
