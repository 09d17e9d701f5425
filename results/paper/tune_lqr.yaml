raisc: controller_database
controller: lqr
description: tuned by study paper, stage tune_lqr
provenance:
  stage_hash: f2c00dad23ecc8f1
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
      g_stroke: -0.89447333805033868
      g_force: -0.78528635170429884
      g_tire_load: -0.68355527977352182
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.15527943927696039
      held_out_passive_rms_body_acc: 0.24327093425246563
      held_out_decrease_pct: 36.17016362677672
      held_out_constraints_ok: true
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
      objective: 0.30219410170242672
      g_stroke: -0.78931346306488526
      g_force: -0.57236494777287461
      g_tire_load: -0.36770895236496559
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.31107246518088721
      held_out_passive_rms_body_acc: 0.48654268300501241
      held_out_decrease_pct: 36.06471209070007
      held_out_constraints_ok: true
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
      objective: 0.82389935773997891
      g_stroke: -0.64577878348554685
      g_force: -0.71212624212613784
      g_tire_load: -0.00036669410612166775
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.81787286650595048
      held_out_passive_rms_body_acc: 0.97309188212205389
      held_out_decrease_pct: 15.951116073192606
      held_out_constraints_ok: true
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 14225424208360015179
      held_out_seeds:
        - 2703976970745982735
        - 14512137029802698516
        - 1899841037814425413
