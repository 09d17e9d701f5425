# The paper's design method on a full car (docs/vehicle.md): a sedan whose
# four corners are the paper's quarter car (the body's masses and
# inertias documented there), the left and right tracks independent
# realisations. Every design runs at each corner on that corner's
# measurements (the whole-vehicle LQR car_lqr on the whole car's state, the
# reference), its gains tuned by the same PSO on the full car (objective
# the ISO 2631-1 vibration total value over 8 road realisations, every
# corner's constraints met on each of them: docs/tuning.md "Robust
# tuning"; one road let HOSM-NSTSM's sets fail on held-out roads); RAISC
# with the wheelbase-early switch (controller.axle_preview: the rear
# corners take the set the front named a wheelbase earlier) and without it.
# 20 road realisations per class and of the A-B-C sequence, none of them
# a tuning road, shared by every design (seed_stage).
#   raisc run studies/vehicle.yaml --out results/vehicle
#   raisc run studies/vehicle.yaml --out results/quick/vehicle --profile quick
raisc: study
name: vehicle
seed: 4242
base:
  vehicle: {layout: full}
  road:
    type: iso
    class: B
    speed_kmh: 40
    track_coherence: independent
    sequence: [{class: A, duration: 10}, {class: B, duration: 10}, {class: C, duration: 10}]
  simulation: {duration: 10, settle_time: 1}
profiles:
  quick:
    base:
      road: {sequence: [{class: A, duration: 3}, {class: B, duration: 3}, {class: C, duration: 3}]}
      simulation: {duration: 3, settle_time: 0.5}
    stages:
      tune_hosm: {tune: {swarm: 6, iterations: 3, realisations: 1, held_out: 0}}
      tune_skyhook: {tune: {swarm: 6, iterations: 3, realisations: 1, held_out: 0}}
      tune_lqr: {tune: {swarm: 6, iterations: 3, realisations: 1, held_out: 0}}
      tune_car_lqr: {tune: {swarm: 6, iterations: 3, realisations: 1, held_out: 0}}
      classifier: {classifier: {test_duration: 6, validation_segment: 3}}
      passive: {sweep: {replicates: 2}}
      skyhook: {sweep: {replicates: 2}}
      lqr: {sweep: {replicates: 2}}
      car_lqr: {sweep: {replicates: 2}}
      hosm: {sweep: {replicates: 2}}
      raisc: {sweep: {replicates: 2}}
      raisc_no_axle_preview: {sweep: {replicates: 2}}
      hosm_half: {sweep: {replicates: 2}}
      tune_hosm_half: {tune: {swarm: 6, iterations: 3, realisations: 1, held_out: 0}}
      passive_half: {sweep: {replicates: 2}}
      raisc_half: {sweep: {replicates: 2}}
      raisc_half_no_axle_preview: {sweep: {replicates: 2}}
stages:
  - {name: tune_hosm, kind: tune, set: {controller.type: hosm},
     tune: {roads: [A, B, C], swarm: 12, iterations: 25, realisations: 8, objective: vibration_total_value, held_out: 3}}
  - {name: tune_skyhook, kind: tune, set: {controller.type: skyhook},
     tune: {roads: [A, B, C], swarm: 12, iterations: 25, realisations: 8, objective: vibration_total_value, held_out: 3}}
  - {name: tune_lqr, kind: tune, set: {controller.type: lqr},
     tune: {roads: [A, B, C], swarm: 12, iterations: 25, realisations: 8, objective: vibration_total_value, held_out: 3}}
  # The whole-vehicle LQR: every corner's force from the whole car's state.
  - {name: tune_car_lqr, kind: tune, set: {controller.type: car_lqr},
     tune: {roads: [A, B, C], swarm: 12, iterations: 25, realisations: 8, objective: vibration_total_value, held_out: 3}}
  # The road classifier per axle: the model-based iso_psd on the front
  # corner's quarter car (RAISC's classifier reads a corner).
  - {name: classifier, kind: train-classifier, gains_from: tune_hosm, classifier: {method: iso_psd}}
  - name: passive
    set: {controller.type: passive}
    sweep: &roads
      zip:
        road.type: [iso, iso, iso, sequence]
        road.class: [A, B, C, B]
        simulation.duration: [10, 10, 10, 30]
      replicates: 20
    summary: true
  - {name: skyhook, gains_from: tune_skyhook, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - {name: lqr, gains_from: tune_lqr, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - {name: car_lqr, gains_from: tune_car_lqr, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - {name: hosm, gains_from: tune_hosm, seed_stage: passive, compare_to: passive, sweep: *roads, summary: true}
  - {name: raisc, gains_from: tune_hosm, classifier_from: classifier, seed_stage: passive, compare_to: passive,
     sweep: *roads, summary: true}
  - {name: raisc_no_axle_preview, gains_from: tune_hosm, classifier_from: classifier, seed_stage: passive,
     compare_to: passive, set: {controller.type: raisc, controller.axle_preview: false}, sweep: *roads,
     summary: true}
  # The same HOSM-NSTSM sets on the half car (no roll, no diagonal coupling
  # between the corners) on the same roads' left track: where the full car's
  # per-corner design loses its robustness (docs/vehicle.md).
  - {name: hosm_half, gains_from: tune_hosm, seed_stage: passive, set: {vehicle.layout: half}, sweep: *roads, summary: true}
  # RAISC on the half car, where the per-corner design holds: HOSM-NSTSM
  # tuned on the half car, the wheelbase-early switch against none.
  - {name: tune_hosm_half, kind: tune, set: {controller.type: hosm, vehicle.layout: half},
     tune: {roads: [A, B, C], swarm: 12, iterations: 25, realisations: 8, objective: vibration_total_value, held_out: 3}}
  - {name: passive_half, set: {controller.type: passive, vehicle.layout: half}, seed_stage: passive, sweep: *roads,
     summary: true}
  - {name: raisc_half, gains_from: tune_hosm_half, classifier_from: classifier, seed_stage: passive,
     compare_to: passive_half, set: {controller.type: raisc, vehicle.layout: half}, sweep: *roads, summary: true}
  - {name: raisc_half_no_axle_preview, gains_from: tune_hosm_half, classifier_from: classifier, seed_stage: passive,
     compare_to: passive_half, set: {controller.type: raisc, vehicle.layout: half, controller.axle_preview: false},
     sweep: *roads, summary: true}
  # One self-contained HTML file of every table and figure above (docs/report.md).
  - {name: report, kind: report}
