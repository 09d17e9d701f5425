# true actuator of results/actuator/bench.csv
actuator:
  alpha: 45150000000000
  leakage: 2.2149999999999999e-14
  supply_pressure: 10340000
  piston_area: 0.00033500000000000001
  discharge_coefficient: 0.60999999999999999
  valve_width: 0.01436
  fluid_density: 858
  max_valve_opening: 0.001
