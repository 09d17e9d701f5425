// The inner force loop makes dF_a/dt = k_f (F_d - F_a) on the actuator model.
#include <catch2/catch.hpp>

#include "core/control/force_loop.hpp"
#include "core/model/quarter_car.hpp"

using namespace raisc;

TEST_CASE("force loop linearises the valve", "[force_loop]") {
  const ActuatorParams a;
  const QuarterCar car(VehicleParams{}, a);
  const ForceLoop loop(a, 300.0, 1500.0);
  for (double fa : {-800.0, 0.0, 650.0})
    for (double dv : {-0.3, 0.0, 0.2})
      for (double fd : {-1200.0, 100.0, 1400.0}) {
        PlantState s;
        s.fa = fa;
        s.vb = dv;
        Measurement m;
        m.force = fa;
        m.stroke_rate = dv;
        const double u = loop.command(m, fd);
        INFO("fa " << fa << " dv " << dv << " fd " << fd);
        CHECK(car.derivative<true>(s, 0.0, u).fa == Approx(300.0 * (fd - fa)).epsilon(1e-9).margin(1e-6));
      }
  // The desired force is limited.
  Measurement m;
  CHECK(loop.command(m, 1e6) == Approx(loop.command(m, 1500.0)));
}
