# What a sensor's transport delay and its own sample rate do (docs/sensors.md):
# the realistic sensor suite through the Kalman filter, which is told of both
# (it runs behind by the largest delay and predicts forward; it corrects with
# fresh readings only, a periodic gain per phase). HOSM-NSTSM with gains
# tuned through the filter (no delay, every sensor at the controller rate)
# and skyhook with its defaults, on the passive stages' roads (seed_stage),
# 5 roads per point; the decrease per road against the passive car on that
# road, mean and 95 % CI:
#   build/raisc run studies/examples/sensor_timing.yaml
#   /usr/bin/python3 scripts/plot_sensor_noise.py results/sensor_timing --timing
raisc: study
name: sensor_timing
seed: 17
base:
  road: {type: iso, class: B}
  simulation: {duration: 10}
  sensors: {suite: realistic, estimator: kalman}
stages:
  - {name: tune_kalman, kind: tune, set: {controller.type: hosm},
     tune: {roads: [B], swarm: 10, iterations: 20, held_out: 0}}
  # Every channel delayed by the same time [s] (whole controller periods of 0.2 ms).
  - name: passive_delay
    set: {controller.type: passive}
    sweep: &delay
      zip:
        sensors.body_acc.delay_s: [0, 2.0e-4, 6.0e-4, 1.0e-3, 1.4e-3, 2.0e-3, 4.0e-3]
        sensors.wheel_acc.delay_s: [0, 2.0e-4, 6.0e-4, 1.0e-3, 1.4e-3, 2.0e-3, 4.0e-3]
        sensors.stroke.delay_s: [0, 2.0e-4, 6.0e-4, 1.0e-3, 1.4e-3, 2.0e-3, 4.0e-3]
        sensors.load_pressure.delay_s: [0, 2.0e-4, 6.0e-4, 1.0e-3, 1.4e-3, 2.0e-3, 4.0e-3]
      replicates: 5
  - {name: hosm_delay, gains_from: tune_kalman, seed_stage: passive_delay, sweep: *delay}
  - {name: skyhook_delay, set: {controller.type: skyhook}, seed_stage: passive_delay, sweep: *delay}
  # Every channel at the same own rate [Hz] (0: the controller's 5 kHz).
  - name: passive_rate
    set: {controller.type: passive}
    sweep: &rate
      zip:
        sensors.body_acc.sample_rate_hz: [0, 2500, 1000, 500, 250, 100]
        sensors.wheel_acc.sample_rate_hz: [0, 2500, 1000, 500, 250, 100]
        sensors.stroke.sample_rate_hz: [0, 2500, 1000, 500, 250, 100]
        sensors.load_pressure.sample_rate_hz: [0, 2500, 1000, 500, 250, 100]
      replicates: 5
  - {name: hosm_rate, gains_from: tune_kalman, seed_stage: passive_rate, sweep: *rate}
  - {name: skyhook_rate, set: {controller.type: skyhook}, seed_stage: passive_rate, sweep: *rate}
