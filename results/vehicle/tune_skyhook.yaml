raisc: controller_database
controller: skyhook
description: tuned by study vehicle, stage tune_skyhook
provenance:
  stage_hash: 0e8dab5e7a43159c
  tune_seed: 8862728276617637298
  optimizer: pso
sets:
  A:
    gains:
      c_sky: 2783.133450479829
      c_ground: 878.3269539208399
    metrics:
      objective: 0.06654080168582875
      g_stroke: -0.8764094893262148
      g_force: -0.6495671262537126
      g_tire_load: -0.5042402234909871
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.07171039678184216
      held_out_passive_rms_body_acc: 0.11604562786540938
      held_out_decrease_pct: 38.204999101721924
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.01700560346834749
      held_out_rms_body_acc_worst: 0.07741255282010584
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 8
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 300
      tuning_seeds:
        - 11534829836413808005
        - 7424219626141174772
        - 3075270196881222756
        - 12335496980955622394
        - 8799796013763437010
        - 6150886401201754623
        - 3141611832158865713
        - 18165515937400046165
      held_out_seeds:
        - 12822700969270815256
        - 4094824600902073143
        - 9374073247754944578
  B:
    gains:
      c_sky: 2303.632951062499
      c_ground: 879.1977463849481
    metrics:
      objective: 0.13381672145484802
      g_stroke: -0.758454426052022
      g_force: -0.31621799681687346
      g_tire_load: -0.01994753860175358
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.1444447519231942
      held_out_passive_rms_body_acc: 0.23209148596173645
      held_out_decrease_pct: 37.763873015571136
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.033693396950104704
      held_out_rms_body_acc_worst: 0.15599286967314385
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 8
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 300
      tuning_seeds:
        - 11534829836413808005
        - 7424219626141174772
        - 3075270196881222756
        - 12335496980955622394
        - 8799796013763437010
        - 6150886401201754623
        - 3141611832158865713
        - 18165515937400046165
      held_out_seeds:
        - 12822700969270815256
        - 4094824600902073143
        - 9374073247754944578
  C:
    gains:
      c_sky: 871.5491480733635
      c_ground: 144.71668212417617
    metrics:
      objective: 0.3785494052090882
      g_stroke: -0.6364329859232831
      g_force: -0.798218464880614
      g_tire_load: -9.623931875535341e-06
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.4171990165233277
      held_out_passive_rms_body_acc: 0.4641848138012224
      held_out_decrease_pct: 10.122217677292522
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.05792814591455938
      held_out_rms_body_acc_worst: 0.43340922607494936
      held_out_roads: 3
      held_out_violations: 1
      held_out_violation_fraction: 0.3333333333333333
      held_out_violation_upper95: 0.8646496378284162
      aggregate: worst
      tuning_roads: 8
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 300
      tuning_seeds:
        - 11534829836413808005
        - 7424219626141174772
        - 3075270196881222756
        - 12335496980955622394
        - 8799796013763437010
        - 6150886401201754623
        - 3141611832158865713
        - 18165515937400046165
      held_out_seeds:
        - 12822700969270815256
        - 4094824600902073143
        - 9374073247754944578
