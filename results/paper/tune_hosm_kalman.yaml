raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm_kalman
provenance:
  stage_hash: b5da4e94c80c4ff1
  tune_seed: 15069181346411525248
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.8230321504657
      kappa2: 122.67200402650104
      beta1: 0.616218891257753
      beta2: 1.9683689966985523
    metrics:
      objective: 0.1277886293873942
      g_stroke: -0.7982954692653446
      g_force: -0.7398428203118947
      g_tire_load: -0.6364852363075364
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.1350087980333302
      held_out_passive_rms_body_acc: 0.24485298005634978
      held_out_decrease_pct: 44.86128042948072
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.013825904991532535
      held_out_rms_body_acc_worst: 0.1413629493110786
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
        - 11718771345687598747
      held_out_seeds:
        - 17852147541511986565
        - 13947761275682978445
        - 15927841599521335689
  B:
    gains:
      kappa1: 998.8328057507996
      kappa2: 138.10710973034352
      beta1: 0.8029134183789702
      beta2: 2.1614777997114625
    metrics:
      objective: 0.2698970501202467
      g_stroke: -0.6376543853428334
      g_force: -0.5400357195653196
      g_tire_load: -0.29478074388822584
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.28446494407426637
      held_out_passive_rms_body_acc: 0.48970721293295133
      held_out_decrease_pct: 41.91122030436294
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.02417878306424687
      held_out_rms_body_acc_worst: 0.29562135776284426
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
        - 11718771345687598747
      held_out_seeds:
        - 17852147541511986565
        - 13947761275682978445
        - 15927841599521335689
  C:
    gains:
      kappa1: 994.5020129079188
      kappa2: 560.0431411327337
      beta1: 5.597912436836638
      beta2: 0.8808377718688831
    metrics:
      objective: 0.6287175788002116
      g_stroke: -0.5367066670940818
      g_force: -0.42529369857442223
      g_tire_load: -0.001779612623518223
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.6652697246914164
      held_out_passive_rms_body_acc: 0.9794244486960343
      held_out_decrease_pct: 32.075442309294054
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.04386702598769845
      held_out_rms_body_acc_worst: 0.6828239506234316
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
