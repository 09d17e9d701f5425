# raisc design-bench: the D-optimal bench test for alpha, C_tp, Cd_w within the limits below;
# raisc bench-data --design FILE generates it, raisc fit-actuator --design FILE reports the expected errors
bench:
  record: 4.72
  sample_rate: 8274
  command_amplitude: 6.85e-07
  chirp_low: 0.315
  chirp_high: 3.52
  stroke: 0.00121
  piston_frequency: 0.466
  noise: 0
  force_noise: 10
  glitches: 0
  glitch_size: 0.2
  bench_seed: 1
expected:
  alpha: {nominal: 4.515e+13, std_error: 957116674.902, relative: 2.11985974508e-05}
  C_tp: {nominal: 2.215e-14, std_error: 2.53766550582e-18, relative: 0.000114567291459}
  Cd_w: {nominal: 0.0087596, std_error: 6.00135738052e-07, relative: 6.85117742879e-05}
  log_det_information: 60.4269174546
  peak_force_N: 4946.00726669
  peak_load_pressure_Pa: 14764200.7961
  evaluations: 720
limits:
  max_valve_opening: 1e-04
  max_stroke: 0.01
  max_piston_velocity: 0.1
  max_force: 5000
  max_load_pressure: 15500000
  min_frequency: 0.1
  max_frequency: 20
  min_duration: 1
  max_duration: 10
  min_sample_rate: 500
  max_sample_rate: 10000
  max_samples: 40000
  load_cell_noise: 10
