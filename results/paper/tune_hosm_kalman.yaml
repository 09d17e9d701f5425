raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm_kalman
provenance:
  stage_hash: 89eb345860532ace
  tune_seed: 15069181346411525248
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.0083673859034
      kappa2: 298.4966370810847
      beta1: 0.6399372212907996
      beta2: 2.1511132915800335
    metrics:
      objective: 0.12778732076479143
      g_stroke: -0.8325792993850363
      g_force: -0.7690779452032382
      g_tire_load: -0.6419628898611411
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.13507779949917556
      held_out_passive_rms_body_acc: 0.24485298005634978
      held_out_decrease_pct: 44.833099655111766
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.013727820413781344
      held_out_rms_body_acc_worst: 0.14140178075358178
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
      kappa1: 996.7954239026
      kappa2: 286.8205227982558
      beta1: 0.9007440307748567
      beta2: 1.9940651592389158
    metrics:
      objective: 0.27011621403487107
      g_stroke: -0.6585162911789337
      g_force: -0.5295642063269042
      g_tire_load: -0.29512057242199763
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2848697346360517
      held_out_passive_rms_body_acc: 0.48970721293295133
      held_out_decrease_pct: 41.82856059441892
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.02719288300992314
      held_out_rms_body_acc_worst: 0.2972497346924635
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
      kappa1: 997.8324542973705
      kappa2: 718.431266905533
      beta1: 5.578117382785805
      beta2: 1.0025981952898122
    metrics:
      objective: 0.6287846466291199
      g_stroke: -0.5459948199572733
      g_force: -0.4399828466201241
      g_tire_load: -0.0011316116966794132
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.6654354679850399
      held_out_passive_rms_body_acc: 0.9794244486960343
      held_out_decrease_pct: 32.0585197897629
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.043784505659899844
      held_out_rms_body_acc_worst: 0.682592579873983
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
