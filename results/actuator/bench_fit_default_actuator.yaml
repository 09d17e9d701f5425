# fitted by raisc from a synthetic bench test of study actuator_fit, stage bench_fit_default (8001 samples, force_N)
# status ok, termination CONVERGENCE, cost 0.2670660516, residual RMS 111.9988931 N, explained 99.5966 %
# 1 shooting segment(s), 44472 RK4 sub-steps, 40 valve zero crossings located, 4 sign changes of dp, 20 outlier(s) (Huber weight < 0.1)
# alpha = 4.51418337e+13 +- 6197270640
# C_tp = 2.215948561e-14 +- 2.783415844e-17
# Cd_w = 0.008759675364 +- 2.502110388e-06
actuator:
  alpha: 45141833704475.12
  leakage: 2.2159485607335906e-14
  supply_pressure: 10340000
  piston_area: 0.000335
  discharge_coefficient: 0.61
  valve_width: 0.014360123546761033
  fluid_density: 858
  max_valve_opening: 0.001
