# Every controller with its shipped gains on ISO classes A, B, C at 40 km/h
# (10 s, 1 s settling), 3 road realisations per class shared by every design
# (seed_stage), each case beside the passive car on the same road (eq 43,
# column rms_body_acc_decrease_pct). HOSM-NSTSM runs the paper's Table 2 set
# of the road's class; the *_floor1e-9 stage the same with rate_floor 1e-9.
#   raisc run studies/controllers.yaml --out results/controllers
#   raisc run studies/controllers.yaml --out results/quick/controllers --profile quick
raisc: study
name: controllers
seed: 31
base:
  road: {type: iso, class: B, speed_kmh: 40}
  simulation: {duration: 10, settle_time: 1}
profiles:
  quick:
    base: {simulation: {duration: 2, settle_time: 0.5}}
    stages:
      passive: {sweep: {replicates: 1}}
      hosm_paper_table2: {sweep: {replicates: 1}}
      hosm_paper_table2_floor1e-9: {sweep: {replicates: 1}}
      ihosm: {sweep: {replicates: 1}}
      ann: {sweep: {replicates: 1}}
      skyhook: {sweep: {replicates: 1}}
      lqr: {sweep: {replicates: 1}}
stages:
  - name: passive
    set: {controller.type: passive}
    sweep: &roads {grid: {road.class: [A, B, C]}, replicates: 3}
    summary: true
  - {name: hosm_paper_table2, gains_file: gains/paper_table2.yaml, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - name: hosm_paper_table2_floor1e-9
    gains_file: gains/paper_table2.yaml
    set: {controller.type: hosm, controller.rate_floor: 1.0e-9}
    seed_stage: passive
    compare_to: passive
    sweep: *roads
    summary: true
  - {name: ihosm, set: {controller.type: ihosm}, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - {name: ann, set: {controller.type: ann}, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - {name: skyhook, set: {controller.type: skyhook}, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - {name: lqr, set: {controller.type: lqr}, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  # One self-contained HTML file of every table and figure above (docs/report.md).
  - {name: report, kind: report}
