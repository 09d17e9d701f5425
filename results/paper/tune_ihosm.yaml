raisc: controller_database
controller: ihosm
description: tuned by study paper, stage tune_ihosm
provenance:
  stage_hash: ac11cd6d9e408fbf
  tune_seed: 13967970938237579679
  optimizer: pso
sets:
  A:
    gains:
      k1: 49.99999233571962
      c1: 1.96632923371166e-06
      k_x: 22791.762687744515
      L: 130429.2693215134
    metrics:
      objective: 0.17968451723415935
      g_stroke: -0.9092986111020137
      g_force: -0.8656020549317994
      g_tire_load: -0.7025820038897961
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.17855829713477775
      held_out_passive_rms_body_acc: 0.23785270690646518
      held_out_decrease_pct: 24.92904560258159
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.01148051852463613
      held_out_rms_body_acc_worst: 0.18355470617058048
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
        - 2655343224886651471
      held_out_seeds:
        - 6263716308905910802
        - 16521741420140131487
        - 10434798138052892901
  B:
    gains:
      k1: 49.99985041373002
      c1: 4.747038161410614e-05
      k_x: 23197.765780947717
      L: 260828.6890403232
    metrics:
      objective: 0.3594505363151587
      g_stroke: -0.8188522488640076
      g_force: -0.7326849632163173
      g_tire_load: -0.40666892356370177
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.35715721680689866
      held_out_passive_rms_body_acc: 0.47570652867141305
      held_out_decrease_pct: 24.92068212635369
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.022953373039595652
      held_out_rms_body_acc_worst: 0.36714726565488603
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
        - 2655343224886651471
      held_out_seeds:
        - 6263716308905910802
        - 16521741420140131487
        - 10434798138052892901
  C:
    gains:
      k1: 0.003970360482196286
      c1: 28.125665047301233
      k_x: 27173.385429755763
      L: 439461.2243114167
    metrics:
      objective: 0.7614528917224285
      g_stroke: -0.6718691285265915
      g_force: -0.6619372865197535
      g_tire_load: -1.9212758876063774e-06
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.7501080057683144
      held_out_passive_rms_body_acc: 0.9514219764112305
      held_out_decrease_pct: 21.159272713278455
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.04351649533991477
      held_out_rms_body_acc_worst: 0.768990140434276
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
        - 2655343224886651471
      held_out_seeds:
        - 6263716308905910802
        - 16521741420140131487
        - 10434798138052892901
