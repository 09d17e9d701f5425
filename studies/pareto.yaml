# Pareto fronts of every design (docs/tuning.md "Pareto fronts"): RMS body
# acceleration against 3 x RMS S_c and against 3 x RMS stroke on classes A,
# B, C, each design's gains by NSGA-II (pagmo2) on the same road per class
# (one seed for every stage), beside the passive car's point and the H2
# reference front (LQR with an ideal force actuator, closed form). The
# force and stroke limits (and the S_c limit on the stroke fronts) hold as
# max over the run; a front's own quantity is its objective. One more front
# for HOSM-NSTSM, RMS against the largest S_c of the run, answers the robust
# Table 4's question: what decrease the law reaches at the passive car's S_c.
#   raisc run studies/pareto.yaml --out results/pareto     (scripts/pareto_study.sh)
raisc: study
name: pareto
seed: 2024
base:
  road: {type: iso, class: C, speed_kmh: 40}
  simulation: {duration: 10, dt: 1.0e-4, control_period: 2.0e-4, settle_time: 1}

profiles:
  quick:
    base:
      simulation: {duration: 2, settle_time: 0.5}
    stages:
      front_sc_hosm: {pareto: {population: 8, generations: 1}}
      front_sc_skyhook: {pareto: {population: 8, generations: 1}}
      front_sc_lqr: {pareto: {population: 8, generations: 1}}
      front_sc_ihosm: {pareto: {population: 8, generations: 1}}
      front_sc_ann: {pareto: {population: 8, generations: 1}}
      front_sc_h2: {pareto: {population: 8, generations: 1}}
      front_stroke_hosm: {pareto: {population: 8, generations: 1}}
      front_stroke_skyhook: {pareto: {population: 8, generations: 1}}
      front_stroke_lqr: {pareto: {population: 8, generations: 1}}
      front_stroke_ihosm: {pareto: {population: 8, generations: 1}}
      front_stroke_ann: {pareto: {population: 8, generations: 1}}
      front_stroke_h2: {pareto: {population: 8, generations: 1}}
      front_max_sc_hosm: {pareto: {population: 8, generations: 1}}

stages:
  - {name: front_sc_hosm, kind: pareto, set: {controller.type: hosm},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 40, generations: 25, seed: 7}}
  - {name: front_sc_skyhook, kind: pareto, set: {controller.type: skyhook},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 40, generations: 25, seed: 7}}
  - {name: front_sc_lqr, kind: pareto, set: {controller.type: lqr},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 40, generations: 25, seed: 7}}
  - {name: front_sc_ihosm, kind: pareto, set: {controller.type: ihosm},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 40, generations: 25, seed: 7}}
  - {name: front_sc_ann, kind: pareto, set: {controller.type: ann},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 40, generations: 25, seed: 7}}
  - {name: front_sc_h2, kind: pareto,
     pareto: {model: h2, roads: [A, B, C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 100, generations: 100, seed: 7}}
  - {name: front_stroke_hosm, kind: pareto, set: {controller.type: hosm},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_stroke], population: 40, generations: 25, seed: 7}}
  - {name: front_stroke_skyhook, kind: pareto, set: {controller.type: skyhook},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_stroke], population: 40, generations: 25, seed: 7}}
  - {name: front_stroke_lqr, kind: pareto, set: {controller.type: lqr},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_stroke], population: 40, generations: 25, seed: 7}}
  - {name: front_stroke_ihosm, kind: pareto, set: {controller.type: ihosm},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_stroke], population: 40, generations: 25, seed: 7}}
  - {name: front_stroke_ann, kind: pareto, set: {controller.type: ann},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, sigma3_stroke], population: 40, generations: 25, seed: 7}}
  - {name: front_stroke_h2, kind: pareto,
     pareto: {model: h2, roads: [A, B, C], objectives: [rms_body_acc, sigma3_stroke], population: 100, generations: 100, seed: 7}}
  - {name: front_max_sc_hosm, kind: pareto, set: {controller.type: hosm},
     pareto: {roads: [A, B, C], objectives: [rms_body_acc, max_tire_load_ratio], population: 40, generations: 25, seed: 7}}
  # One self-contained HTML file of every table and figure above (docs/report.md).
  - {name: report, kind: report}
