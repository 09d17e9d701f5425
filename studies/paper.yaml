# The whole paper from nothing: tuning of every design (Table 2 and the
# baselines), the road classifier (Fig 6, Fig 9), RAISC online, Table 4,
# Table 5, Fig 10 and Figs 7-8, gathered by the last stage into
# results/paper/ beside the paper's numbers.
#   raisc run studies/paper.yaml --out results/paper               (full, the default)
#   raisc run studies/paper.yaml --out results/quick/paper --profile quick
raisc: study
name: paper
seed: 2024
base:
  road:
    type: iso
    class: B
    speed_kmh: 40
    sequence: [{class: A, duration: 10}, {class: B, duration: 10}, {class: C, duration: 10}]
  simulation: {duration: 10, dt: 1.0e-4, control_period: 2.0e-4, settle_time: 1}

profiles:
  quick:
    base:
      road: {sequence: [{class: A, duration: 3}, {class: B, duration: 3}, {class: C, duration: 3}]}
      simulation: {duration: 3, settle_time: 0.5}
    stages:
      tune_hosm: {tune: {swarm: 6, iterations: 4, held_out: 0}}
      tune_ihosm: {tune: {swarm: 6, iterations: 4, held_out: 0}}
      tune_ann: {tune: {swarm: 6, iterations: 4, held_out: 0}}
      tune_skyhook: {tune: {swarm: 6, iterations: 4, held_out: 0}}
      tune_lqr: {tune: {swarm: 6, iterations: 4, held_out: 0}}
      classifier_lambda_1: {classifier: {train_duration: 20, test_duration: 6, validation_segment: 3}}
      classifier_lambda_0_5: {classifier: {frame: 0.5, train_duration: 20, test_duration: 6, validation_segment: 3}}
      classifier_lambda_2: {classifier: {frame: 2, train_duration: 20, test_duration: 6, validation_segment: 3}}
      classifier_lambda_5: {classifier: {frame: 5, train_duration: 30, test_duration: 12, validation_segment: 6}}
      classifier_cs2: {classifier: {feature_case: all, train_duration: 20, test_duration: 6, validation_segment: 3}}
      classifier_cs3: {classifier: {feature_case: time, train_duration: 20, test_duration: 6, validation_segment: 3}}
      classifier_iso_psd: {classifier: {method: iso_psd, test_duration: 6, validation_segment: 3}}
      t4_passive: &q4 {sweep: {zip: {simulation.duration: [3, 3, 3, 9]}, replicates: 2}}
      t4_ann: *q4
      t4_ihosm: *q4
      t4_raisc: *q4
      t4_raisc_iso_psd: *q4
      t4_skyhook: *q4
      t4_lqr: *q4
      t5_passive: &q5 {sweep: {replicates: 1}}
      t5_raisc: *q5
      tune_hosm_kalman: {tune: {swarm: 6, iterations: 4, held_out: 0}}
      t5n_passive: *q5
      t5n_raisc_kalman: *q5
      t5n_raisc_kalman_tuned: *q5
      tune_hosm_robust: {tune: {swarm: 6, iterations: 4, realisations: 2, held_out: 2}}
      t4r_passive: &q4r {sweep: {replicates: 2}}
      t4r_raisc: *q4r
      t4r_raisc_paper_gains: *q4r
      t5n_raisc_kalman_robust: *q5
      tables: {tables: {t4_replicates: 2, t5_replicates: 1, t4r_replicates: 2}}

stages:
  # Off-line phase: every design tuned by the same PSO with the same budget
  # (20 particles x 100 iterations, one 10 s road realisation, as the paper).
  - {name: tune_hosm, kind: tune, set: {controller.type: hosm}, tune: {roads: [A, B, C], held_out: 3}}
  - {name: tune_ihosm, kind: tune, set: {controller.type: ihosm}, tune: {roads: [A, B, C], held_out: 3}}
  - {name: tune_ann, kind: tune, set: {controller.type: ann}, tune: {roads: [A, B, C], held_out: 3}}
  - {name: tune_skyhook, kind: tune, set: {controller.type: skyhook}, tune: {roads: [A, B, C], held_out: 3}}
  - {name: tune_lqr, kind: tune, set: {controller.type: lqr}, tune: {roads: [A, B, C], held_out: 3}}

  # The road classifier on the tuned HOSM-NSTSM sets (Fig 6, Table 3), and
  # its variants for Fig 9a (interval) and Fig 9b (feature cases).
  - {name: classifier_lambda_1, kind: train-classifier, gains_from: tune_hosm}
  - {name: classifier_lambda_0_5, kind: train-classifier, gains_from: tune_hosm, classifier: {frame: 0.5}}
  - {name: classifier_lambda_2, kind: train-classifier, gains_from: tune_hosm, classifier: {frame: 2}}
  - {name: classifier_lambda_5, kind: train-classifier, gains_from: tune_hosm, classifier: {frame: 5}}
  - {name: classifier_cs2, kind: train-classifier, gains_from: tune_hosm, classifier: {feature_case: all}}
  - {name: classifier_cs3, kind: train-classifier, gains_from: tune_hosm, classifier: {feature_case: time}}
  # The model-based classifier (no training) on the same testing set and
  # validation run (docs/classifier.md).
  - {name: classifier_iso_psd, kind: train-classifier, gains_from: tune_hosm, classifier: {method: iso_psd}}

  # Table 4 and Fig 10: every design on A, B, C (10 s) and the A-B-C
  # sequence (30 s, "All"), 5 road realisations shared by all designs.
  # Baselines use their set for the road class (set B on the sequence);
  # RAISC switches sets online with the classifier.
  - name: t4_passive
    set: {controller.type: passive}
    sweep: &t4
      zip:
        road.type: [iso, iso, iso, sequence]
        road.class: [A, B, C, B]
        simulation.duration: [10, 10, 10, 30]
      replicates: 5
    psd: true
  - {name: t4_ann, gains_from: tune_ann, seed_stage: t4_passive, sweep: *t4, psd: true}
  - {name: t4_ihosm, gains_from: tune_ihosm, seed_stage: t4_passive, sweep: *t4, psd: true}
  - {name: t4_skyhook, gains_from: tune_skyhook, seed_stage: t4_passive, sweep: *t4, psd: true}
  - {name: t4_lqr, gains_from: tune_lqr, seed_stage: t4_passive, sweep: *t4, psd: true}
  - {name: t4_raisc, gains_from: tune_hosm, classifier_from: classifier_lambda_1, seed_stage: t4_passive, sweep: *t4,
     psd: true, trace: true}
  - {name: t4_raisc_iso_psd, gains_from: tune_hosm, classifier_from: classifier_iso_psd, seed_stage: t4_passive, sweep: *t4,
     psd: true, trace: true}

  # Table 5: RAISC under a plant whose parameter is x % larger than the
  # nominal the controller and the classifier were built on, or with stroke
  # sensor noise (std in m), against passive on the same plant and roads.
  - name: t5_passive
    set: {controller.type: passive}
    design: nominal
    sweep: &t5
      grid: {road.class: [A, B, C]}
      zip:
        vehicle.sprung_mass:     [359.625, 368.1875, 342.5, 342.5, 342.5, 342.5, 342.5, 342.5, 342.5, 342.5]
        vehicle.spring_stiffness: [18000, 18000, 19800, 21600, 18000, 18000, 18000, 18000, 18000, 18000]
        vehicle.damping:         [1000, 1000, 1000, 1000, 1100, 1200, 1000, 1000, 1000, 1000]
        actuator.alpha:          [4.515e13, 4.515e13, 4.515e13, 4.515e13, 4.515e13, 4.515e13, 4.74075e13, 4.853625e13, 4.515e13, 4.515e13]
        actuator.leakage:        [2.215e-14, 2.215e-14, 2.215e-14, 2.215e-14, 2.215e-14, 2.215e-14, 2.32575e-14, 2.381125e-14, 2.215e-14, 2.215e-14]
        sensor.stroke_noise:     [0, 0, 0, 0, 0, 0, 0, 0, 2.5e-3, 5e-3]
      replicates: 3
  - {name: t5_raisc, gains_from: tune_hosm, classifier_from: classifier_lambda_1, design: nominal, seed_stage: t5_passive, sweep: *t5}

  # Table 5's noise rows with the sensors a car carries (docs/sensors.md):
  # the realistic suite (accelerometers, load pressure at datasheet figures)
  # with the paper's stroke noise, every controller input from the Kalman
  # estimator; RAISC with the gains tuned on true states (tune_hosm) and
  # with gains tuned with the estimator in the loop (tune_hosm_kalman).
  # The rows above (sensor.stroke_noise on the true states, no estimator)
  # stay, so the reader sees why an estimator is needed.
  - {name: tune_hosm_kalman, kind: tune, set: {controller.type: hosm, sensors.suite: realistic, sensors.estimator: kalman},
     tune: {roads: [A, B, C], held_out: 3}}
  - name: t5n_passive
    set: {controller.type: passive}
    sweep: &t5n
      grid: {road.class: [A, B, C]}
      zip: {sensors.stroke.noise: [2.5e-3, 5e-3]}
      replicates: 3
  - {name: t5n_raisc_kalman, gains_from: tune_hosm, classifier_from: classifier_lambda_1, seed_stage: t5n_passive,
     set: {sensors.suite: realistic, sensors.estimator: kalman}, sweep: *t5n}
  - {name: t5n_raisc_kalman_tuned, gains_from: tune_hosm_kalman, classifier_from: classifier_lambda_1, seed_stage: t5n_passive,
     set: {sensors.suite: realistic, sensors.estimator: kalman}, sweep: *t5n}

  # Table 4, robust variant (docs/tuning.md "Robust tuning"): HOSM-NSTSM
  # tuned per class over 10 road realisations, each constraint met on every
  # one (worst case), then RAISC with those sets and with the paper's
  # one-road sets (tune_hosm) on 20 fresh roads per class shared with the
  # passive car. The model-based classifier switches the sets (it needs no
  # training on the sets it switches; docs/classifier.md).
  - {name: tune_hosm_robust, kind: tune, set: {controller.type: hosm},
     tune: {roads: [A, B, C], realisations: 10, aggregate: worst, held_out: 20}}
  - name: t4r_passive
    set: {controller.type: passive}
    sweep: &t4r
      grid: {road.class: [A, B, C]}
      replicates: 20
  - {name: t4r_raisc, gains_from: tune_hosm_robust, classifier_from: classifier_iso_psd, seed_stage: t4r_passive, sweep: *t4r}
  - {name: t4r_raisc_paper_gains, gains_from: tune_hosm, classifier_from: classifier_iso_psd, seed_stage: t4r_passive,
     sweep: *t4r}
  # Table 5's stroke-noise rows once more with those robust sets, switched by
  # the same model-based classifier, through the realistic sensors and the
  # Kalman filter, on the t5n roads: what a car with the sensors it carries
  # gets from sets tuned to keep their constraints on roads they never saw.
  - {name: t5n_raisc_kalman_robust, gains_from: tune_hosm_robust, classifier_from: classifier_iso_psd, seed_stage: t5n_passive,
     set: {sensors.suite: realistic, sensors.estimator: kalman}, sweep: *t5n}

  - name: tables
    kind: paper-tables
    needs: [tune_hosm, classifier_lambda_1, classifier_lambda_0_5, classifier_lambda_2, classifier_lambda_5, classifier_cs2,
            classifier_cs3, t4_passive, t4_ann, t4_ihosm, t4_skyhook, t4_lqr, t4_raisc, t5_passive, t5_raisc,
            tune_hosm_kalman, t5n_passive, t5n_raisc_kalman, t5n_raisc_kalman_tuned, tune_hosm_robust, t4r_passive,
            t4r_raisc, t4r_raisc_paper_gains, t5n_raisc_kalman_robust]
    tables: {t4_replicates: 5, t5_replicates: 3, t4r_replicates: 20}
  # One self-contained HTML file of every table and figure above (docs/report.md).
  - {name: report, kind: report}
