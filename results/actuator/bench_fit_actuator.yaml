# fitted by raisc from a synthetic bench test of study actuator_fit, stage bench_fit (8001 samples, force_N)
# status ok, termination CONVERGENCE, cost 7.394235722, residual RMS 7.898562628 N
# alpha = 4.519794563e+13 +- 4.103457535e+10
# C_tp = 2.211270074e-14 +- 5.079463085e-17
# Cd_w = 0.008750271802 +- 9.227366435e-06
actuator:
  alpha: 45197945626484.49
  leakage: 2.2112700737567474e-14
  supply_pressure: 10340000
  piston_area: 0.000335
  discharge_coefficient: 0.61
  valve_width: 0.014344707871993831
  fluid_density: 858
  max_valve_opening: 0.001
