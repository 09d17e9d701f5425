# Actuator identification: a synthetic bench test of the paper's actuator
# (1 % force noise, 4 s at 2 kHz), alpha, C_tp and Cd_w fitted from a start
# a factor of 3 off. Writes STAGE.csv (initial, fitted, standard error,
# true, relative error per parameter) and STAGE_actuator.yaml (usable by
# --config and a stage's actuator_from).
#   raisc run studies/actuator_fit.yaml --out results/actuator
raisc: study
name: actuator_fit
seed: 1
stages:
  - {name: bench_fit, kind: fit-actuator, fit: {noise: 0.01, bench_seed: 1, record: 4, initial_factor: 3}}
