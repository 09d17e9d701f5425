raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm
provenance:
  stage_hash: dd223e5cb371fadb
  tune_seed: 14798907750049369695
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.2758707542774
      kappa2: 701.9019681526811
      beta1: 0.07990592361511516
      beta2: 2.25050887168171
    metrics:
      objective: 0.13185077814236204
      g_stroke: -0.7725467110314346
      g_force: -0.6346081046407984
      g_tire_load: -0.6364351729598401
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.12701142983263788
      held_out_passive_rms_body_acc: 0.24170679780460222
      held_out_decrease_pct: 47.45227234555688
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.006532604731096034
      held_out_rms_body_acc_worst: 0.13004692271309287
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
        - 3673576450695933381
      held_out_seeds:
        - 4511226027894836780
        - 16465040026532724060
        - 8522850007761251166
  B:
    gains:
      kappa1: 999.0473535525854
      kappa2: 345.3945394546907
      beta1: 0.013587344042514306
      beta2: 3.287077883620267
    metrics:
      objective: 0.2838279973166364
      g_stroke: -0.6453399631787188
      g_force: -0.396663332476221
      g_tire_load: -0.316483210758046
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2753693194400421
      held_out_passive_rms_body_acc: 0.4834143892796113
      held_out_decrease_pct: 43.03659023257457
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.011647120124273
      held_out_rms_body_acc_worst: 0.2805869486558343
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
        - 3673576450695933381
      held_out_seeds:
        - 4511226027894836780
        - 16465040026532724060
        - 8522850007761251166
  C:
    gains:
      kappa1: 996.3037578972696
      kappa2: 524.0352922974207
      beta1: 5.532089680119091
      beta2: 0.8485928550902849
    metrics:
      objective: 0.6696391670856693
      g_stroke: -0.6102587063843561
      g_force: -0.48573608614191666
      g_tire_load: -0.0008496915648490422
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.6473250423757853
      held_out_passive_rms_body_acc: 0.966835128007267
      held_out_decrease_pct: 33.047008365327024
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.020933920364066428
      held_out_rms_body_acc_worst: 0.6567912070942128
      held_out_roads: 3
      held_out_violations: 1
      held_out_violation_fraction: 0.3333333333333333
      held_out_violation_upper95: 0.8646496378284162
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 3673576450695933381
      held_out_seeds:
        - 4511226027894836780
        - 16465040026532724060
        - 8522850007761251166
