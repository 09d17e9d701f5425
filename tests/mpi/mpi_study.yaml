# The MPI tests' study (tests/mpi/check_mpi.sh): every stage kind, cases of
# uneven length (2 and 6 s), a tune stage whose database the simulate and
# train-classifier stages read, and (profile long) enough cases that a rank
# can be killed midway.
raisc: study
name: mpi_check
seed: 17
base:
  simulation: {duration: 2, settle_time: 0.5}
profiles:
  # check_mpi.sh resume: 96 longer cases, so that a rank is killed midway.
  long:
    stages: {evaluate: {sweep: {grid: {simulation.duration: [10, 40]}, replicates: 24}}}
stages:
  - name: sets
    kind: tune
    set: {controller.type: hosm}
    tune: {roads: [A, B, C], swarm: 6, iterations: 3, held_out: 2, realisations: 2}
  - name: evaluate
    gains_from: sets
    sweep:
      grid: {road.class: [A, B], simulation.duration: [2, 6]}
      replicates: 12
    summary: true
  - name: actuator
    kind: fit-actuator
    fit: {noise: 0.01, bench_seed: 2}
  - name: classifier
    kind: train-classifier
    gains_from: sets
    classifier: {frame: 1.0, overlap: 0.5, train_duration: 10, test_duration: 4, validation_segment: 4}
