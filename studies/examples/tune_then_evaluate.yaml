# Chained stages: fit the actuator to bench data, tune skyhook on it, then
# evaluate the tuned database on new roads (the tune stage's output is the
# simulate stage's input; unchanged stages are not recomputed); and a road
# classifier trained with HOSM-NSTSM sets tuned for A, B, C (listed after it:
# stages run in dependency order, not file order).
raisc: study
name: tune_then_evaluate
seed: 3
base:
  simulation: {duration: 5}
profiles:
  quick:
    base: {simulation: {duration: 1.5, settle_time: 0.5}}
    stages:
      tune: {tune: {swarm: 4, iterations: 3, held_out: 1}}
      evaluate: {sweep: {replicates: 2}}
      hosm_sets: {tune: {swarm: 4, iterations: 2}}
      classifier: {classifier: {train_duration: 10, test_duration: 4}}
stages:
  - name: actuator
    kind: fit-actuator
    fit: {noise: 0.01, bench_seed: 1}
  - name: tune
    kind: tune
    actuator_from: actuator
    set: {controller.type: skyhook}
    tune: {roads: [A, B], swarm: 10, iterations: 10, held_out: 2}
  - name: evaluate
    gains_from: tune
    actuator_from: actuator
    sweep:
      grid: {road.class: [A, B]}
      replicates: 5
    summary: true
  - name: classifier
    kind: train-classifier
    gains_from: hosm_sets
    classifier: {frame: 1.0, overlap: 0.5, train_duration: 30, test_duration: 20}
  - name: hosm_sets
    kind: tune
    set: {controller.type: hosm}
    tune: {roads: [A, B, C], swarm: 8, iterations: 6, held_out: 1}
