# fitted by raisc from a synthetic bench test of study actuator_fit, stage bench_fit (39054 samples, force_N)
# status ok, termination CONVERGENCE, cost 0.2224607757, residual RMS 67.77361696 N, explained 99.9584 %
# 1 shooting segment(s), 78114 RK4 sub-steps, 18 valve zero crossings located, 10 sign changes of dp, 20 outlier(s) (Huber weight < 0.1)
# alpha = 4.514966278e+13 +- 1077536180
# C_tp = 2.215131377e-14 +- 2.857685144e-18
# Cd_w = 0.008759560053 +- 6.758599901e-07
actuator:
  alpha: 45149662777861.43
  leakage: 2.2151313773183452e-14
  supply_pressure: 10340000
  piston_area: 0.000335
  discharge_coefficient: 0.61
  valve_width: 0.014359934513659606
  fluid_density: 858
  max_valve_opening: 0.001
