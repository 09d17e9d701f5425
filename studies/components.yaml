# The component studies: each capability on its own, outside the paper study.
#   passive      the passive car on A, B, C and the A-B-C sequence, 8 road
#                realisations each (Table 4's passive column), with a summary
#   tune_hosm    PSO-tuned HOSM-NSTSM gains per class (Table 2; paper budget:
#                20 particles x 100 iterations, 3 realisations, 5 held out)
#   classifier   the road classifier trained with those gains (Fig 6a, 6b,
#                testing and validation F-scores, the model)
#   raisc run studies/components.yaml --out results/components
#   raisc run studies/components.yaml --out results/quick/components --profile quick
raisc: study
name: components
seed: 7
base:
  road:
    type: iso
    class: B
    speed_kmh: 40
    sequence: [{class: A, duration: 10}, {class: B, duration: 10}, {class: C, duration: 10}]
  simulation: {duration: 10, settle_time: 1}
profiles:
  quick:
    base: {simulation: {duration: 3, settle_time: 0.5}}
    stages:
      passive: {sweep: {zip: {simulation.duration: [3, 3, 3, 9]}, replicates: 2}}
      tune_hosm: {tune: {swarm: 6, iterations: 4, realisations: 1, held_out: 1}}
      classifier: {classifier: {train_duration: 20, test_duration: 6, validation_segment: 3}}
stages:
  - name: passive
    set: {controller.type: passive}
    sweep:
      zip:
        road.type: [iso, iso, iso, sequence]
        road.class: [A, B, C, B]
        simulation.duration: [60, 60, 60, 30]
      replicates: 8
    summary: true
  - {name: tune_hosm, kind: tune, set: {controller.type: hosm}, tune: {roads: [A, B, C], realisations: 3, held_out: 5}}
  - {name: classifier, kind: train-classifier, gains_from: tune_hosm}
  # One self-contained HTML file of every table and figure above (docs/report.md).
  - {name: report, kind: report}
