// ISO 2631-1 Wk against the standard's table, analog and as the digital
// filter the simulator runs.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/signal/wk_weighting.hpp"

using namespace raisc;

TEST_CASE("Wk analog gains match the ISO 2631-1 table", "[wk]") {
  // (f Hz, weighting factor) from ISO 2631-1 Table 3 (Wk).
  const std::pair<double, double> table[] = {{0.5, 0.418}, {1.0, 0.482}, {2.0, 0.531}, {4.0, 0.967},
                                             {6.3, 1.054}, {10.0, 0.988}, {16.0, 0.768}, {31.5, 0.405},
                                             {63.0, 0.186}};
  for (auto [f, w] : table) {
    INFO("f = " << f << " Hz");
    CHECK(wk_gain(f) == Approx(w).epsilon(0.03));
  }
}

TEST_CASE("digital Wk filter reproduces the analog gain on sines", "[wk]") {
  const double fs = 10000.0;
  for (double f : {1.0, 6.3, 31.5}) {
    WkFilter w(fs);
    double s2 = 0, y2 = 0;
    const long n = static_cast<long>(fs * 40.0);
    for (long k = 0; k < n; ++k) {
      const double x = std::sin(2 * M_PI * f * k / fs);
      const double y = w.step(x);
      if (k > n / 2) {
        s2 += x * x;
        y2 += y * y;
      }
    }
    INFO("f = " << f);
    CHECK(std::sqrt(y2 / s2) == Approx(wk_gain(f)).epsilon(0.01));
  }
}
