raisc: controller_database
controller: hosm
description: tuned by study vehicle, stage tune_hosm
provenance:
  stage_hash: 91b84779d2027128
  tune_seed: 10860861529239848267
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 580.028235572069
      kappa2: 700.5882744735507
      beta1: 4.472557950206042
      beta2: 14.568509424256908
    metrics:
      objective: 0.0926785908641696
      g_stroke: -0.17027402711621753
      g_force: -0.20302289218678715
      g_tire_load: -0.7385174116149804
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.09875098145339241
      held_out_passive_rms_body_acc: 0.11212422201206994
      held_out_decrease_pct: 11.927164638197386
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.011329038074150866
      held_out_rms_body_acc_worst: 0.10390919925942467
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
        - 7981212881355725199
        - 15106941012001751696
        - 11645915851196866445
        - 2473317357687364567
        - 8314499148606971133
        - 6847601710663179561
        - 8083713702561991601
        - 589666500331072060
      held_out_seeds:
        - 6958249152769571077
        - 14493695642087287989
        - 16789393124160326339
  B:
    gains:
      kappa1: 924.0268649451466
      kappa2: 572.8467799766235
      beta1: 6.2024189065269
      beta2: 4.3509404348012435
    metrics:
      objective: 0.16224044305685545
      g_stroke: -0.09272417263705834
      g_force: -0.08856816754807706
      g_tire_load: -0.41485325789865
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.47492684689347375
      held_out_passive_rms_body_acc: 0.22424854737282796
      held_out_decrease_pct: -111.78591899811804
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 1.3008073968606846
      held_out_rms_body_acc_worst: 1.0795718473843414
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
        - 7981212881355725199
        - 15106941012001751696
        - 11645915851196866445
        - 2473317357687364567
        - 8314499148606971133
        - 6847601710663179561
        - 8083713702561991601
        - 589666500331072060
      held_out_seeds:
        - 6958249152769571077
        - 14493695642087287989
        - 16789393124160326339
  C:
    gains:
      kappa1: 503.4697057547345
      kappa2: 543.4323709765994
      beta1: 8.05108196567327
      beta2: 8.896678718791417
    metrics:
      objective: 0.3809846904643685
      g_stroke: -0.00017505350817725862
      g_force: -0.027873758524117553
      g_tire_load: -0.10559152850591291
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.757614365287569
      held_out_passive_rms_body_acc: 0.44849792155688667
      held_out_decrease_pct: -68.92260339972935
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 1.4870519235280855
      held_out_rms_body_acc_worst: 1.4488285672823882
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
        - 7981212881355725199
        - 15106941012001751696
        - 11645915851196866445
        - 2473317357687364567
        - 8314499148606971133
        - 6847601710663179561
        - 8083713702561991601
        - 589666500331072060
      held_out_seeds:
        - 6958249152769571077
        - 14493695642087287989
        - 16789393124160326339
