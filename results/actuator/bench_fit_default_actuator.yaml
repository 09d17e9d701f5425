# fitted by raisc from a synthetic bench test of study actuator_fit, stage bench_fit_default (8001 samples, force_N)
# status ok, termination CONVERGENCE, cost 0.3642554003, residual RMS 95.08915704 N, explained 99.5681 %
# 1 shooting segment(s), 44472 RK4 sub-steps, 40 valve zero crossings located, 2 sign changes of dp, 20 outlier(s) (Huber weight < 0.1)
# alpha = 3.611360703e+13 +- 5535272450
# C_tp = 2.769323221e-14 +- 3.287491179e-17
# Cd_w = 0.007008572782 +- 2.508430677e-06
actuator:
  alpha: 36113607026869.9
  leakage: 2.769323220629481e-14
  supply_pressure: 10340000
  piston_area: 0.000335
  discharge_coefficient: 0.61
  valve_width: 0.011489463577818675
  fluid_density: 858
  max_valve_opening: 0.001
