raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm_kalman
provenance:
  stage_hash: a01daf2f5bce712a
  tune_seed: 15069181346411525248
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 998.738696301976
      kappa2: 214.78636946838893
      beta1: 2.0291564882235873
      beta2: 2.836475905098941
    metrics:
      objective: 0.15822890373500034
      g_stroke: -0.08852731192045427
      g_force: -0.07324758020716515
      g_tire_load: -0.7134468245471762
      feasible: true
      status: ok
      held_out_rms_body_acc: 6.195032227984929
      held_out_passive_rms_body_acc: 0.24485298005634978
      held_out_decrease_pct: -2430.1028505183895
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 13.390661697524086
      held_out_rms_body_acc_worst: 10.533162944364268
      held_out_roads: 3
      held_out_violations: 2
      held_out_violation_fraction: 0.6666666666666666
      held_out_violation_upper95: 0.9830475724915585
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 11718771345687598747
      held_out_seeds:
        - 17852147541511986565
        - 13947761275682978445
        - 15927841599521335689
  B:
    gains:
      kappa1: 997.5563491455545
      kappa2: 954.9731653057939
      beta1: 1.6323525638245775
      beta2: 3.8996131551505324
    metrics:
      objective: 0.35656561608924614
      g_stroke: -0.08455059167069168
      g_force: -0.030493966562032515
      g_tire_load: -0.5013384499380313
      feasible: true
      status: ok
      held_out_rms_body_acc: 5.106423799093469
      held_out_passive_rms_body_acc: 0.48970721293295133
      held_out_decrease_pct: -942.7503749659124
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 10.494773121975376
      held_out_rms_body_acc_worst: 8.520398740628217
      held_out_roads: 3
      held_out_violations: 2
      held_out_violation_fraction: 0.6666666666666666
      held_out_violation_upper95: 0.9830475724915585
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 11718771345687598747
      held_out_seeds:
        - 17852147541511986565
        - 13947761275682978445
        - 15927841599521335689
  C:
    gains:
      kappa1: 999.6132612268318
      kappa2: 772.5286136245334
      beta1: 2.497115426865271
      beta2: 5.604624661804352
    metrics:
      objective: 0.7920172013265085
      g_stroke: -0.40769096231695645
      g_force: -0.29645432256248916
      g_tire_load: -0.12538976198283858
      feasible: true
      status: ok
      held_out_rms_body_acc: 1.9367362999404527
      held_out_passive_rms_body_acc: 0.9794244486960343
      held_out_decrease_pct: -97.74228655604263
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 2.799612850025209
      held_out_rms_body_acc_worst: 3.167948129953769
      held_out_roads: 3
      held_out_violations: 3
      held_out_violation_fraction: 1
      held_out_violation_upper95: 1
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 11718771345687598747
      held_out_seeds:
        - 17852147541511986565
        - 13947761275682978445
        - 15927841599521335689
