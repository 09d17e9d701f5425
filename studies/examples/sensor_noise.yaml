# RMS body acceleration decrease against stroke-sensor noise (docs/sensors.md):
# the realistic sensor suite (accelerometers and load pressure at datasheet
# figures), the stroke sensor's noise swept from 0 to 1e-2 m (log-spaced),
# HOSM-NSTSM through each estimator (direct, kalman, levant) with gains
# tuned on true states, HOSM-NSTSM through the Kalman filter with gains
# tuned with it in the loop, and skyhook through the Kalman filter (skyhook
# needs the body velocity, which only the filter provides). Every design
# runs on the passive stage's roads (seed_stage), 5 roads per point; the
# decrease per road against the passive car on that road, mean and 95 % CI:
#   build/raisc run studies/examples/sensor_noise.yaml
#   /usr/bin/python3 scripts/plot_sensor_noise.py results/sensor_noise
raisc: study
name: sensor_noise
seed: 13
base:
  road: {type: iso, class: B}
  simulation: {duration: 10}
  sensors: {suite: realistic}
stages:
  - {name: tune_ideal, kind: tune, set: {controller.type: hosm, sensors.suite: ideal},
     tune: {roads: [B], swarm: 10, iterations: 20, held_out: 0}}
  - {name: tune_kalman, kind: tune, set: {controller.type: hosm, sensors.estimator: kalman},
     tune: {roads: [B], swarm: 10, iterations: 20, held_out: 0}}
  - name: passive
    set: {controller.type: passive}
    sweep: &noise
      grid: {sensors.stroke.noise: [0, 1.0e-5, 3.2e-5, 1.0e-4, 3.2e-4, 1.0e-3, 3.2e-3, 1.0e-2]}
      replicates: 5
  - {name: hosm_direct, gains_from: tune_ideal, set: {sensors.estimator: direct}, seed_stage: passive, sweep: *noise}
  - {name: hosm_kalman, gains_from: tune_ideal, set: {sensors.estimator: kalman}, seed_stage: passive, sweep: *noise}
  - {name: hosm_levant, gains_from: tune_ideal, set: {sensors.estimator: levant}, seed_stage: passive, sweep: *noise}
  - {name: hosm_kalman_tuned, gains_from: tune_kalman, set: {sensors.estimator: kalman}, seed_stage: passive, sweep: *noise}
  - {name: skyhook_kalman, set: {controller.type: skyhook, sensors.estimator: kalman}, seed_stage: passive, sweep: *noise}
