# Road preview (docs/preview.md): what the look-ahead buys on class C at
# 40 km/h, and how far each design stays from the limit of linear control
# with that look-ahead.
#  - the preview LQ (controller lqr, its default weights) through the
#    hydraulic actuator at horizons 0 to 0.5 s, with the sensor's defaults
#    (3 mm noise, 0.3 m smoothing), on the passive stage's 5 roads;
#  - the same at 0.2 s against the previewed height's noise (0 to 1 cm);
#  - the reference fronts (exact preview LQ, ideal force, closed form) at
#    every horizon: RMS body acceleration against 3-sigma S_c;
#  - NSGA-II fronts of the preview LQ's weights at 0 and 0.2 s.
#   raisc run studies/preview.yaml --out results/preview
#   /usr/bin/python3 scripts/plot_preview.py results/preview
raisc: study
name: preview
seed: 43
base:
  road: {type: iso, class: C, speed_kmh: 40}
  simulation: {duration: 20, settle_time: 1}

profiles:
  quick:
    base:
      simulation: {duration: 3, settle_time: 0.5}
    stages:
      front_sc_h2: {pareto: {population: 8, generations: 1}}
      front_sc_h2p005: {pareto: {population: 8, generations: 1}}
      front_sc_h2p01: {pareto: {population: 8, generations: 1}}
      front_sc_h2p02: {pareto: {population: 8, generations: 1}}
      front_sc_h2p03: {pareto: {population: 8, generations: 1}}
      front_sc_h2p05: {pareto: {population: 8, generations: 1}}
      front_sc_lqr: {pareto: {population: 8, generations: 1}}
      front_sc_lqrp02: {pareto: {population: 8, generations: 1}}

stages:
  - {name: passive, set: {controller.type: passive}, sweep: {replicates: 5}}
  # Decrease against the horizon (the sensor's defaults).
  - {name: lqr_h0, set: {controller.type: lqr}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_h005, set: {controller.type: lqr, preview.horizon_s: 0.05}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_h01, set: {controller.type: lqr, preview.horizon_s: 0.1}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_h02, set: {controller.type: lqr, preview.horizon_s: 0.2}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_h03, set: {controller.type: lqr, preview.horizon_s: 0.3}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_h05, set: {controller.type: lqr, preview.horizon_s: 0.5}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  # Decrease against the previewed height's noise at 0.2 s.
  - {name: lqr_n0, set: {controller.type: lqr, preview.horizon_s: 0.2, preview.noise_m: 0}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_n001, set: {controller.type: lqr, preview.horizon_s: 0.2, preview.noise_m: 0.001}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_n005, set: {controller.type: lqr, preview.horizon_s: 0.2, preview.noise_m: 0.005}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  - {name: lqr_n01, set: {controller.type: lqr, preview.horizon_s: 0.2, preview.noise_m: 0.01}, seed_stage: passive, compare_to: passive, sweep: {replicates: 5}}
  # The limit at each horizon: the exact preview LQ with an ideal force.
  - {name: front_sc_h2, kind: pareto, pareto: {model: h2, roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 60, generations: 60, seed: 7}}
  - {name: front_sc_h2p005, kind: pareto, pareto: {model: h2, preview: 0.05, roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 60, generations: 60, seed: 7}}
  - {name: front_sc_h2p01, kind: pareto, pareto: {model: h2, preview: 0.1, roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 60, generations: 60, seed: 7}}
  - {name: front_sc_h2p02, kind: pareto, pareto: {model: h2, preview: 0.2, roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 60, generations: 60, seed: 7}}
  - {name: front_sc_h2p03, kind: pareto, pareto: {model: h2, preview: 0.3, roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 60, generations: 60, seed: 7}}
  - {name: front_sc_h2p05, kind: pareto, pareto: {model: h2, preview: 0.5, roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 60, generations: 60, seed: 7}}
  # The preview LQ's own fronts through the hydraulic actuator.
  - {name: front_sc_lqr, kind: pareto, set: {controller.type: lqr},
     pareto: {roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 24, generations: 10, seed: 7}}
  - {name: front_sc_lqrp02, kind: pareto, set: {controller.type: lqr},
     pareto: {preview: 0.2, roads: [C], objectives: [rms_body_acc, sigma3_tire_load_ratio], population: 24, generations: 10, seed: 7}}
  # One self-contained HTML file of every table and figure above (docs/report.md).
  - {name: report, kind: report}
