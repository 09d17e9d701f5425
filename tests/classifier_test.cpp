// Classifier units: frame statistics, PNN against class-wise kernel sums,
// mRMR on a set built for it, the F-score of eq (41) on a hand case, the
// online classifier against the batch one, and a short training run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/classify/classification_score.hpp"
#include "optimize/classifier/classifier_training.hpp"
#include "core/classify/frame_features.hpp"
#include "core/classify/mrmr.hpp"
#include "core/classify/pnn.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/random/rng.hpp"
#include "tests/support/short_training.hpp"
#include "core/road/iso8608.hpp"
#include "optimize/classifier/classifier_robustness.hpp"

using namespace raisc;

TEST_CASE("VAR, SRA and RMS of a frame", "[classify]") {
  const BasicStats s = basic_stats({1.0, -4.0, 9.0, 0.0});
  CHECK(s.rms == Approx(std::sqrt((1 + 16 + 81) / 4.0)));
  CHECK(s.var == Approx((1 + 16 + 81) / 4.0 - 1.5 * 1.5));
  CHECK(s.sra == Approx(std::pow((1 + 2 + 3 + 0) / 4.0, 2)));
}

TEST_CASE("PNN equals the arg-max of class-wise Gaussian kernel means", "[classify][pnn]") {
  const std::vector<std::vector<double>> x = {{0, 0}, {1, 0}, {0, 1}, {4, 4}, {5, 4}, {10, 0}};
  const std::vector<int> y = {0, 0, 0, 1, 1, 2};
  const double sigma = 0.7;
  const Pnn p = Pnn::train(x, y, 3, sigma);
  Rng rng(2);
  for (int t = 0; t < 50; ++t) {
    const std::vector<double> q = {rng.uniform(-2, 11), rng.uniform(-2, 6)};
    // Hand computation in the normalised space.
    std::vector<double> s(3, 0.0), n(3, 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      double d2 = 0;
      for (int j = 0; j < 2; ++j) {
        const double a = (q[j] - p.mean[j]) / p.stddev[j], b = (x[i][j] - p.mean[j]) / p.stddev[j];
        d2 += (a - b) * (a - b);
      }
      s[y[i]] += std::exp(-d2 / (2 * sigma * sigma));
      n[y[i]] += 1;
    }
    for (int c = 0; c < 3; ++c) s[c] /= n[c];
    const int expected = static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
    const auto pr = p.probabilities(q);
    const double tot = s[0] + s[1] + s[2];
    if (tot > 1e-200) {
      CHECK(p.classify(q) == expected);
      for (int c = 0; c < 3; ++c) CHECK(pr[c] == Approx(s[c] / tot).margin(1e-9));
    }
  }
}

TEST_CASE("mRMR picks the informative, non-redundant features", "[classify][mrmr]") {
  Rng rng(3);
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  for (int i = 0; i < 600; ++i) {
    const int c = i % 3;
    const double a = c + 0.3 * rng.normal();              // informative
    const double b = a + 0.01 * rng.normal();              // a copy of a: redundant
    const double d = (c == 2 ? 1.0 : 0.0) + 0.3 * rng.normal();  // informative about class 2 only
    const double noise = rng.normal();
    x.push_back({noise, b, a, d});
    y.push_back(c);
  }
  const auto sel = mrmr_select(x, y, 2, 5);
  REQUIRE(sel.size() == 2);
  CHECK((sel[0] == 1 || sel[0] == 2));  // the most relevant
  CHECK(sel[1] == 3);                   // not the redundant copy, not noise
  CHECK(mutual_information({0, 0, 1, 1}, {0, 0, 1, 1}) == Approx(std::log(2.0)));
  CHECK(mutual_information({0, 1, 0, 1}, {0, 0, 1, 1}) == Approx(0.0).margin(1e-12));
}

TEST_CASE("F-score of eq (41) on a hand-computed case", "[classify][score]") {
  // 10 instants: 1 without output (RIN), 7 right, 2 wrong.
  const std::vector<int> truth = {0, 0, 0, 1, 1, 1, 2, 2, 2, 2};
  const std::vector<int> pred = {-1, 0, 1, 1, 1, 1, 2, 2, 0, 2};
  const auto s = score_classification(truth, pred, 3);
  CHECK(s.rin == 1);
  CHECK(s.rcc == 7);
  CHECK(s.irc == 2);
  const double p = 7.0 / 9.0, r = 7.0 / 8.0;
  CHECK(s.f_score == Approx(2 * p * r / (p + r)));
  CHECK(s.confusion[0][1] == 1);
  CHECK(s.confusion[2][0] == 1);
  CHECK(s.class_precision[0] == Approx(0.5));   // predicted 0 twice, once right
  CHECK(s.class_recall[1] == Approx(1.0));
  CHECK(s.class_recall[2] == Approx(0.75));
  const auto roc = one_vs_rest_roc({0, 1}, {{0.9, 0.1}, {0.2, 0.8}}, 2);
  CHECK(roc.front().tpr == 1.0);  // threshold 0: everything positive
  CHECK(roc.front().fpr == 1.0);
}

TEST_CASE("training on short records, online equals batch classification", "[classify][training]") {
  const ClassifierTrainingConfig t = raisc::test::short_training();
  ClassifierTrainingReport rep;
  const ClassifierModel m = train_road_classifier(t, rep);
  CHECK(m.signal == "wheel_acc");  // the paper's finding: unsprung acceleration is insensitive
  CHECK(rep.gamma_wheel < rep.gamma_body);
  REQUIRE(m.bands.size() == 3);
  for (const auto& b : m.bands) CHECK(packet_band(b, m.rate).first >= 3.0);  // eq (38)
  CHECK(m.selected.size() == 4);
  CHECK(m.feature_names.size() == 12);
  CHECK(rep.tests.size() == 10);
  CHECK(rep.tests.back().score.f_score > 0.7);
  CHECK(rep.validation.score.rin == 1);  // no output in the first frame
  // Save, load, and classify the same signal online at the simulator rate.
  ScenarioConfig s = t.base;
  ConfigSources src;
  apply_gain_set(t.gains, *t.gains.find("B"), s, src);
  s.simulation.duration = 5;
  const CapturedSignal c = capture_signal(s, m);
  const auto batch = classify_frames(m, c.in);
  // Re-run the loop, feeding the online classifier the raw signal.
  OnlineClassifier online(m, 1.0 / s.simulation.dt, s.road.speed());
  std::vector<int> online_classes;
  run_scenario(s, nullptr, std::nullopt, [&](double, double ab, double aw, char) {
    if (online.push(aw, ab)) online_classes.push_back(online.current_class());
  });
  REQUIRE(online_classes.size() >= batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) CHECK(online_classes[i] == batch[i].cls);
}


namespace {

/// The classifier-rate record of one closed-loop run on an ISO road.
CapturedSignal record(const std::string& controller, char road, double kmh, double seconds, std::uint64_t seed,
                      const ClassifierModel& m) {
  ScenarioConfig s;
  s.controller.type = controller;
  s.road.type = "iso";
  s.road.road_class = std::string(1, road);
  s.road.speed_kmh = kmh;
  s.simulation.duration = seconds;
  s.simulation.seed = seed;
  return capture_signal(s, m);
}

ClassifierModel paper_car_iso_psd() {
  const VehicleParams car;
  return iso_psd_model(car.sprung_mass, car.unsprung_mass, car.tire_stiffness);
}

}  // namespace

TEST_CASE("signals captured together in lanes are capture_signal's, a failed run says why", "[classify][lanes]") {
  const ClassifierModel m = paper_car_iso_psd();
  std::vector<ScenarioConfig> cfgs;
  for (int k = 0; k < 5; ++k) {
    ScenarioConfig s;
    s.controller.type = k % 2 ? "skyhook" : "hosm";
    s.road.type = "iso";
    s.road.road_class = std::string(1, "ABCDE"[k]);
    s.road.speed_kmh = 30.0 + 10.0 * k;
    s.simulation.duration = 3.0;
    s.simulation.seed = 70 + static_cast<std::uint64_t>(k);
    cfgs.push_back(s);
  }
  cfgs[3].simulation.dt = 3e-4;  // 3333.3 Hz: the classifier rate does not divide it
  cfgs[3].simulation.control_period = 6e-4;
  cfgs[4].vehicle.tire_stiffness *= 1e6;  // its RK4 diverges at dt = 1e-4 s
  cfgs.push_back(cfgs[0]);
  cfgs[5].simulation.control_period = 2.5e-4;  // not a multiple of dt: a bad configuration, reported, not thrown
  const std::vector<CapturedSignal> together = capture_signals(cfgs, m);
  CHECK(together[5].failure.find("must be an integer multiple of simulation.dt") != std::string::npos);
  REQUIRE(together.size() == cfgs.size());
  INFO(together[3].failure);
  CHECK(together[3].failure.find("must divide the simulation rate") != std::string::npos);
  CHECK(together[4].failure.find("classifier data run diverged") != std::string::npos);
  CHECK_THROWS_AS(capture_signal(cfgs[4], m), ConfigError);
  for (std::size_t i = 0; i < 3; ++i) {
    const CapturedSignal alone = capture_signal(cfgs[i], m);
    INFO("run " << i);
    CHECK(together[i].failure.empty());
    REQUIRE(together[i].in.wheel_acc.size() == alone.in.wheel_acc.size());
    CHECK(std::memcmp(together[i].in.wheel_acc.data(), alone.in.wheel_acc.data(), alone.in.wheel_acc.size() * 8) == 0);
    CHECK(std::memcmp(together[i].in.body_acc.data(), alone.in.body_acc.data(), alone.in.body_acc.size() * 8) == 0);
    CHECK(together[i].label == alone.label);
    CHECK(together[i].in.speed == alone.in.speed);
    CHECK(together[i].constraints_ok == alone.constraints_ok);
    CHECK(together[i].max_tire_load_ratio == alone.max_tire_load_ratio);
  }
  // The lane group bound: the lane width for short runs, 1 above 2^25 doubles of tables.
  CHECK(classifier_lane_group(100000) == static_cast<std::size_t>(lane_count()));
  CHECK(classifier_lane_group(std::int64_t{1} << 24) == 1);
  CHECK(classifier_lane_group(1 << 21) == std::min<std::size_t>(7, lane_count()));  // 2^25 / (2^22 + 3)
}

TEST_CASE("iso_psd: the road PSD of any design at any speed, without training", "[classify][iso_psd]") {
  const ClassifierModel m = paper_car_iso_psd();
  for (const char* ctrl : {"passive", "skyhook"})
    for (double kmh : {25.0, 70.0})
      for (char road : {'A', 'C', 'E'}) {
        const CapturedSignal c = record(ctrl, road, kmh, 20, 1000 + static_cast<std::uint64_t>(kmh) + road, m);
        std::vector<double> ratio;
        int right = 0, frames = 0;
        for (const auto& f : classify_frames(m, c.in)) {
          if (f.status == FrameStatus::none) continue;
          REQUIRE(f.status == FrameStatus::ok);
          ++frames;
          right += m.class_names[static_cast<std::size_t>(f.cls)][0] == road;
          ratio.push_back(f.features[0] / iso8608_gq0(road));
          double total = 0;
          for (double p : f.probabilities) total += p;
          CHECK(total == Approx(1.0).margin(1e-9));
        }
        std::sort(ratio.begin(), ratio.end());
        const double median = ratio[ratio.size() / 2];
        INFO(ctrl << " " << kmh << " km/h, class " << road << ": " << right << "/" << frames << " right, median G/G_class "
                  << median);
        CHECK(right >= 0.9 * frames);
        CHECK(median > 0.8);  // within a factor 1.25 of the class mean (the limits are a factor 2)
        CHECK(median < 1.25);
      }
}

TEST_CASE("frames outside what a model knows are 'unknown' with the reason", "[classify][status]") {
  const ClassifierModel iso = paper_car_iso_psd();
  const CapturedSignal slow = record("passive", 'B', 1.0, 4, 3, iso);  // 1 km/h: no bin in the spatial band
  for (const auto& f : classify_frames(iso, slow.in))
    if (f.status != FrameStatus::none) {
      CHECK(f.status == FrameStatus::unknown);
      CHECK_THAT(f.reason, Catch::Contains("DFT bins in the spatial band"));
    }
  ClassifierInput no_speed = slow.in;
  no_speed.speed = NAN;
  CHECK_THAT(classify_frames(iso, no_speed).back().reason, Catch::Contains("no speed"));
  ClassifierInput no_body = record("passive", 'B', 40, 3, 3, iso).in;
  ClassifierInput broken = no_body;
  no_body.body_acc.clear();
  CHECK_THAT(classify_frames(iso, no_body).back().reason, Catch::Contains("no body acceleration"));
  broken.wheel_acc[broken.size() - 10] = NAN;  // a diverged run's last samples
  CHECK_THAT(classify_frames(iso, broken).back().reason, Catch::Contains("not finite"));

  const ClassifierTrainingConfig t = raisc::test::short_training(20, 4, 2);
  ClassifierTrainingReport rep;
  const ClassifierModel m = train_road_classifier(t, rep);
  CHECK(m.speed_min == 40);
  CHECK(m.speed_max == 40);
  REQUIRE(m.feature_hi.size() == m.selected.size());
  // The model round-trips with its ranges.
  const ClassifierModel back = classifier_from_yaml(YAML::Load(classifier_text(m)), "m.yaml");
  CHECK(back.feature_hi == m.feature_hi);
  CHECK(back.speed_max == m.speed_max);
  // Another speed: every frame unknown, none a confident wrong class.
  int unknown = 0, frames = 0;
  for (const auto& f : classify_frames(m, record("passive", 'B', 70, 6, 5, m).in))
    if (f.status != FrameStatus::none) {
      ++frames;
      unknown += f.status == FrameStatus::unknown && f.reason.find("speed 70 km/h outside the trained 40-40 km/h") == 0;
    }
  CHECK(unknown == frames);
  // A rougher road than any trained: its frames are unknown ("amplitude").
  unknown = frames = 0;
  for (const auto& f : classify_frames(m, record("passive", 'F', 40, 6, 7, m).in))
    if (f.status != FrameStatus::none) {
      ++frames;
      unknown += f.status == FrameStatus::unknown && f.reason.find("amplitude beyond the training range") == 0;
    }
  INFO(unknown << " of " << frames << " class-F frames unknown");
  CHECK(unknown >= 0.9 * frames);
  ClassifierInput nan_input = record("passive", 'B', 40, 3, 9, m).in;
  nan_input.wheel_acc[nan_input.size() - 5] = NAN;
  CHECK_THAT(classify_frames(m, nan_input).back().reason, Catch::Contains("not finite"));
  // The iso_psd model round-trips too.
  const ClassifierModel iso_back = classifier_from_yaml(YAML::Load(classifier_text(iso)), "iso.yaml");
  CHECK(iso_back.method == "iso_psd");
  CHECK(iso_back.iso.tapers == iso.iso.tapers);
}

TEST_CASE("robustness grid: same cells for any thread count, counts add up", "[classify][robustness]") {
  const ClassifierModel iso = paper_car_iso_psd();
  RobustnessGrid g;
  g.controllers = {"passive", "hosm:B"};
  g.speeds = {30, 60};
  g.classes = {"B", "D"};
  g.duration = 6;
  ScenarioConfig base;
  const ControllerDatabase db = read_controller_database(std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml");
  g.threads = 1;
  const auto one = evaluate_robustness(base, db, {&iso}, g);
  g.threads = 2;
  const auto two = evaluate_robustness(base, db, {&iso}, g);
  REQUIRE(one.size() == 8);
  REQUIRE(two.size() == 8);
  for (std::size_t i = 0; i < one.size(); ++i) {
    CHECK(one[i].status == "ok");
    CHECK(one[i].right == two[i].right);
    CHECK(one[i].road_seed == two[i].road_seed);
    CHECK(one[i].frames == one[i].right + one[i].wrong + one[i].unknown);
    CHECK(one[i].frames == 11);  // output instants 1, 1.5, ..., 6 s
  }
  CHECK(one[0].road_seed != one[1].road_seed);
  g.controllers = {"hosm:Q"};
  CHECK_THROWS_WITH(evaluate_robustness(base, db, {&iso}, g), Catch::Contains("hosm:Q"));
}
