// ISO 8608 roads: class values, the generated PSD against the standard,
// the phasor synthesis against direct sines, sequences and profiles.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/road/harmonic_road.hpp"
#include "core/road/iso8608.hpp"
#include "core/road/road_config.hpp"
#include "core/signal/welch_psd.hpp"
#include "tests/support/scratch_dir.hpp"

using namespace raisc;

TEST_CASE("ISO 8608 class geometric means", "[road]") {
  CHECK(iso8608_gq0('A') == Approx(16e-6));
  CHECK(iso8608_gq0('B') == Approx(64e-6));
  CHECK(iso8608_gq0('C') == Approx(256e-6));
  CHECK(iso8608_gq0('H') == Approx(262144e-6));
  CHECK_THROWS_AS(iso8608_gq0('I'), ConfigError);
  // W = 2 in time: G(f) = G_q(n0) n0^2 v / f^2.
  const double v = 40.0 / 3.6;
  CHECK(iso8608_temporal_psd(64e-6, 3.0, v, 2.0) == Approx(64e-6 * 0.01 * v / 9.0));
}

TEST_CASE("phasor synthesis equals direct summation of sines", "[road]") {
  Rng rng(5);
  HarmonicRoadSpec spec;
  const auto h = iso8608_harmonics(spec, rng);
  const double dt = 1.0 / 2000.0;
  const auto x = synthesize_harmonics(h, dt, 30000);
  double max_err = 0.0, max_x = 0.0;
  for (std::size_t i : {0ul, 1ul, 1023ul, 1024ul, 1025ul, 17777ul, 29999ul}) {
    double d = 0.0;
    for (const auto& k : h) d += k.amplitude * std::sin(2 * M_PI * k.frequency * dt * double(i) + k.phase);
    max_err = std::max(max_err, std::abs(d - x[i]));
    max_x = std::max(max_x, std::abs(d));
  }
  CHECK(max_err < 1e-12 * std::max(1.0, max_x) + 1e-14);
}

TEST_CASE("lane synthesis gives the bits of one block after the other", "[road][lanes]") {
  // The reference: the phasor recursion one 1024-sample block at a time,
  // each sample's harmonics summed in order (harmonic_road.hpp).
  auto one_block_at_a_time = [](const std::vector<Harmonic>& h, double dt, std::size_t n) {
    std::vector<double> out(n, 0.0), re(h.size()), im(h.size()), rr(h.size()), ri(h.size());
    for (std::size_t k = 0; k < h.size(); ++k) {
      const double w = 2.0 * std::numbers::pi * h[k].frequency * dt;
      rr[k] = std::cos(w);
      ri[k] = std::sin(w);
    }
    for (std::size_t start = 0; start < n; start += 1024) {
      for (std::size_t k = 0; k < h.size(); ++k) {
        const double arg = 2.0 * std::numbers::pi * h[k].frequency * dt * static_cast<double>(start) + h[k].phase;
        re[k] = h[k].amplitude * std::cos(arg);
        im[k] = h[k].amplitude * std::sin(arg);
      }
      for (std::size_t i = start; i < std::min(n, start + 1024); ++i) {
        double sum = 0.0;
        for (std::size_t k = 0; k < h.size(); ++k) {
          sum += im[k];
          const double a = re[k] * rr[k] - im[k] * ri[k];
          im[k] = re[k] * ri[k] + im[k] * rr[k];
          re[k] = a;
        }
        out[i] = sum;
      }
    }
    return out;
  };
  Rng rng(11);
  HarmonicRoadSpec spec;
  spec.harmonics = 37;
  const auto h = iso8608_harmonics(spec, rng);
  // Lengths that end inside a lane group, on a block edge, before the first
  // block ends, and more blocks than lanes.
  for (std::size_t n : {1ul, 1000ul, 1024ul, 1025ul, 3 * 1024ul + 5, 17 * 1024ul, 17 * 1024ul + 1023}) {
    const auto a = synthesize_harmonics(h, 1.0 / 2000.0, n), b = one_block_at_a_time(h, 1.0 / 2000.0, n);
    REQUIRE(a.size() == n);
    CHECK(std::memcmp(a.data(), b.data(), n * sizeof(double)) == 0);
  }
}

TEST_CASE("generated road PSD matches ISO 8608 over the band", "[road][psd]") {
  RoadConfig rc;
  rc.road_class = "C";
  rc.harmonics = 400;
  const double duration = 400.0;
  const RoadSignal r = make_road(rc, duration, 99);
  const std::size_t n = static_cast<std::size_t>(duration * rc.sample_rate);
  std::vector<double> x(r.x.begin(), r.x.begin() + static_cast<long>(n));
  const Psd p = welch_psd(x, rc.sample_rate, 1 << 16);
  const double gq0 = iso8608_gq0('C');
  // Band powers over about-octave bands inside 0.33-28.3 Hz, with edges on
  // the harmonics' bin boundaries f1 + j df: Welch estimate against the
  // integral of the ISO PSD, G_q(n0) n0^2 v (1/fa - 1/fb).
  const double bin = (rc.f_max - rc.f_min) / rc.harmonics;
  auto edge = [&](double f) { return rc.f_min + std::round((f - rc.f_min) / bin) * bin; };
  for (auto [fa0, fb0] : {std::pair{0.5, 1.0}, {1.0, 2.0}, {2.0, 4.0}, {4.0, 8.0}, {8.0, 16.0}, {16.0, 28.0}}) {
    const double fa = edge(fa0), fb = edge(fb0);
    double est = 0.0;
    const double df = p.frequency[1] - p.frequency[0];
    for (std::size_t k = 0; k < p.frequency.size(); ++k)
      if (p.frequency[k] >= fa && p.frequency[k] < fb) est += p.density[k] * df;
    const double iso = gq0 * 0.01 * rc.speed() * (1.0 / fa - 1.0 / fb);
    INFO("band " << fa << "-" << fb << " Hz: estimate " << est << " ISO " << iso);
    CHECK(est == Approx(iso).epsilon(0.08));
  }
  // Point-wise: the PSD averaged over 1 Hz around 5 Hz and 12 Hz.
  for (double fc : {5.0, 12.0}) {
    double s = 0.0;
    int cnt = 0;
    for (std::size_t k = 0; k < p.frequency.size(); ++k)
      if (std::abs(p.frequency[k] - fc) <= 0.5) {
        s += p.density[k];
        ++cnt;
      }
    CHECK(s / cnt == Approx(iso8608_temporal_psd(gq0, fc, rc.speed(), 2.0)).epsilon(0.15));
  }
}

TEST_CASE("road variance equals the sum of harmonic powers", "[road]") {
  RoadConfig rc;
  rc.road_class = "B";
  const RoadSignal r = make_road(rc, 2000.0, 3);
  Rng rng(3);
  HarmonicRoadSpec spec;
  spec.gq0 = iso8608_gq0('B');
  double power = 0.0;
  for (const auto& h : iso8608_harmonics(spec, rng)) power += 0.5 * h.amplitude * h.amplitude;
  double m = 0.0, v = 0.0;
  for (double x : r.x) m += x;
  m /= double(r.x.size());
  for (double x : r.x) v += (x - m) * (x - m);
  v /= double(r.x.size());
  CHECK(v == Approx(power).epsilon(0.01));
}

TEST_CASE("a road sequence labels its segments and keeps the variance through joins", "[road]") {
  RoadConfig rc;
  rc.type = "sequence";
  rc.sequence = {{"A", 10.0}, {"B", 10.0}, {"C", 10.0}};
  const RoadSignal r = make_road(rc, 30.0, 1);
  CHECK(r.label_at(5.0) == 'A');
  CHECK(r.label_at(15.0) == 'B');
  CHECK(r.label_at(25.0) == 'C');
  // Continuous at the joins (no step in x_f).
  for (double tj : {10.0, 20.0}) {
    const std::size_t i = static_cast<std::size_t>(tj * rc.sample_rate);
    CHECK(std::abs(r.x[i] - r.x[i - 1]) < 1e-3);
  }
  // Class C segment is 4x the RMS of class A.
  auto rms = [&](double a, double b) {
    double s = 0;
    int c = 0;
    for (double t = a; t < b; t += r.dt) {
      s += r.at(t) * r.at(t);
      ++c;
    }
    return std::sqrt(s / c);
  };
  CHECK(rms(20.5, 30.0) / rms(0.5, 10.0) == Approx(4.0).epsilon(0.35));
}

TEST_CASE("measured road profile from CSV", "[road][csv]") {
  namespace fs = std::filesystem;
  const fs::path dir = raisc::test::scratch("road_test");
  const std::string good = (dir / "good.csv").string();
  {
    std::ofstream o(good);
    o << "distance_m,elevation_m\n";
    for (int i = 0; i <= 2000; ++i) o << i * 0.1 << "," << 0.01 * std::sin(i * 0.1) << "\n";
  }
  RoadConfig rc;
  rc.type = "profile";
  rc.profile = good;
  rc.speed_kmh = 36.0;  // 10 m/s
  const RoadSignal r = make_road(rc, 10.0, 0);
  CHECK(r.at(1.0) == Approx(0.01 * std::sin(10.0)).margin(2e-5));
  // Too short for the run.
  CHECK_THROWS_WITH(make_road(rc, 30.0, 0), Catch::Contains("profile covers") && Catch::Contains("needs"));

  auto write = [&](const char* name, const char* text) {
    const std::string p = (dir / name).string();
    std::ofstream(p) << text;
    return p;
  };
  const auto bad_order = write("order.csv", "distance,elevation\n0,0\n1,0.1\n1,0.2\n");
  CHECK_THROWS_WITH(read_road_profile_csv(bad_order), Catch::Contains("order.csv:4") && Catch::Contains("strictly increasing"));
  const auto bad_nan = write("nan.csv", "distance,elevation\n0,0\n1,nan\n");
  CHECK_THROWS_WITH(read_road_profile_csv(bad_nan), Catch::Contains("nan.csv:3:2") && Catch::Contains("finite number"));
  const auto bad_cols = write("cols.csv", "distance,elevation\n0,0\n1\n");
  CHECK_THROWS_WITH(read_road_profile_csv(bad_cols), Catch::Contains("cols.csv:3") && Catch::Contains("fields"));
  const auto three = write("three.csv", "0,0,0.5\n1,1,1.5\n");  // a two-track profile: distance, left, right
  CHECK(read_road_profile_csv(three).right == std::vector<double>{0.5, 1.5});
  CHECK(read_road_profile_csv(three).elevation == std::vector<double>{0.0, 1.0});
  const auto four = write("four.csv", "0,0,0,0\n1,1,1,1\n");
  CHECK_THROWS_WITH(read_road_profile_csv(four), Catch::Contains("expected 2") && Catch::Contains("or 3"));
  CHECK_THROWS_WITH(read_road_profile_csv((dir / "missing.csv").string()), Catch::Contains("cannot open"));
}
