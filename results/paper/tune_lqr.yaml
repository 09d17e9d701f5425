raisc: controller_database
controller: lqr
description: tuned by study paper, stage tune_lqr
provenance:
  stage_hash: 397f32a1f3624417
  tune_seed: 3424094344541981489
  optimizer: pso
sets:
  A:
    gains:
      w_stroke: 1.0521848700949704e-06
      w_tire: 0.7482325876799572
      w_force: 0.0010001896924476158
    metrics:
      objective: 0.15083039833274156
      g_stroke: -0.8944733380503387
      g_force: -0.7852863517042988
      g_tire_load: -0.6835552797735218
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.1552794392769604
      held_out_passive_rms_body_acc: 0.24327093425246563
      held_out_decrease_pct: 36.17016362677672
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.018885432520493985
      held_out_rms_body_acc_worst: 0.16264715377645012
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 14225424208360015179
      held_out_seeds:
        - 2703976970745982735
        - 14512137029802698516
        - 1899841037814425413
  B:
    gains:
      w_stroke: 3.0982106950747936e-06
      w_tire: 0.7528562904778565
      w_force: 0.0010118106857574794
    metrics:
      objective: 0.3021941017024267
      g_stroke: -0.7893134630648853
      g_force: -0.5723649477728746
      g_tire_load: -0.3677089523649656
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.3110724651808872
      held_out_passive_rms_body_acc: 0.4865426830050124
      held_out_decrease_pct: 36.06471209070007
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.037749641992162235
      held_out_rms_body_acc_worst: 0.32580572257421464
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 14225424208360015179
      held_out_seeds:
        - 2703976970745982735
        - 14512137029802698516
        - 1899841037814425413
  C:
    gains:
      w_stroke: 0.006947681719247544
      w_tire: 13.208699003238783
      w_force: 0.008850408757422422
    metrics:
      objective: 0.8238993577399789
      g_stroke: -0.6457787834855468
      g_force: -0.7121262421261378
      g_tire_load: -0.00036669410612166775
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.8178728665059505
      held_out_passive_rms_body_acc: 0.9730918821220539
      held_out_decrease_pct: 15.951116073192606
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.0324879163616058
      held_out_rms_body_acc_worst: 0.832385450654499
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 14225424208360015179
      held_out_seeds:
        - 2703976970745982735
        - 14512137029802698516
        - 1899841037814425413
