# fitted by raisc from a synthetic bench test of study actuator_fit, stage bench_fit (39054 samples, force_N)
# status ok, termination CONVERGENCE, cost 0.2959619743, residual RMS 59.38132616 N, explained 99.9562 %
# 1 shooting segment(s), 78114 RK4 sub-steps, 18 valve zero crossings located, 10 sign changes of dp, 20 outlier(s) (Huber weight < 0.1)
# alpha = 3.611947311e+13 +- 880585440
# C_tp = 2.768887764e-14 +- 3.586503117e-18
# Cd_w = 0.007007643258 +- 7.778764507e-07
actuator:
  alpha: 36119473114357.42
  leakage: 2.768887763650604e-14
  supply_pressure: 10340000
  piston_area: 0.000335
  discharge_coefficient: 0.61
  valve_width: 0.011487939766701155
  fluid_density: 858
  max_valve_opening: 0.001
