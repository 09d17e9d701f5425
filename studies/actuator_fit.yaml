# Actuator identification: a synthetic bench test of an actuator 20 % off the
# paper's (truth_factor 0.8: alpha and Cd_w x 0.8, C_tp / 0.8), alpha, C_tp
# and Cd_w fitted from the paper's values a factor of 3 off, on a record
# made by a reference solution (adaptive Dormand-Prince, continuous inputs,
# exact root), not by the fit's integrator, with a 10 N load cell and 20
# glitches (a Huber loss of 20 N, about 2 noise standard deviations).
#   bench_fit          the test raisc design-bench proposes for the bench's
#                      limits and the paper's (nominal) actuator
#                      (STAGE_design.yaml): expected errors beside the
#                      achieved ones
#   bench_fit_default  the default bench-data test with the same noise and
#                      glitches, for comparison
# Each writes STAGE.csv (initial, fitted, standard error, expected standard
# error, true, relative error per parameter), STAGE_actuator.yaml (usable by
# --config and a stage's actuator_from), STAGE_outliers.csv, STAGE_bench.csv.
#   raisc run studies/actuator_fit.yaml --out results/actuator
raisc: study
name: actuator_fit
seed: 1
stages:
  - {name: bench_fit, kind: fit-actuator,
     fit: {design: true, force_noise: 10, load_cell_noise: 10, glitches: 20, glitch_size: 0.3, huber_scale: 20,
           bench_seed: 1, initial_factor: 3, truth_factor: 0.8}}
  - {name: bench_fit_default, kind: fit-actuator,
     fit: {force_noise: 10, glitches: 20, glitch_size: 0.3, huber_scale: 20, bench_seed: 1, initial_factor: 3, truth_factor: 0.8}}
  # One self-contained HTML file of every table and figure above (docs/report.md).
  - {name: report, kind: report}
