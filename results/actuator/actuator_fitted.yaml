# fitted by raisc fit-actuator from results/actuator/bench.csv (8001 samples, force_N)
# status ok, termination CONVERGENCE, cost 7.39424, residual RMS 7.89856 N
# alpha = 4.51979e+13 +- 4.10346e+10
# C_tp = 2.21127e-14 +- 5.07946e-17
# Cd_w = 0.00875027 +- 9.22737e-06
# provenance: raisc 0.1.0 (4696eb4043b0), 2026-12-13T18:32:00Z
actuator:
  alpha: 45197945626483.047
  leakage: 2.21127007375692e-14
  supply_pressure: 10340000
  piston_area: 0.00033500000000000001
  discharge_coefficient: 0.60999999999999999
  valve_width: 0.014344707871993986
  fluid_density: 858
  max_valve_opening: 0.001
