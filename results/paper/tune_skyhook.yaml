raisc: controller_database
controller: skyhook
description: tuned by study paper, stage tune_skyhook
provenance:
  stage_hash: 77d4c47c10e23d9f
  tune_seed: 4053410476078150120
  optimizer: pso
sets:
  A:
    gains:
      c_sky: 5151.064116923337
      c_ground: 891.8945291074763
    metrics:
      objective: 0.11722140097352132
      g_stroke: -0.8679303907847226
      g_force: -0.6617475946245572
      g_tire_load: -0.5672379561574246
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.11817781389755368
      held_out_passive_rms_body_acc: 0.24168624150487472
      held_out_decrease_pct: 51.10279626936477
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.0040073141933821095
      held_out_rms_body_acc_worst: 0.11938453664569924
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
        - 29373480234878759
      held_out_seeds:
        - 8751825445358634875
        - 8911666135585194688
        - 503318439160072446
  B:
    gains:
      c_sky: 5106.169756900811
      c_ground: 890.5398018771378
    metrics:
      objective: 0.23572670668334328
      g_stroke: -0.7372215319417518
      g_force: -0.3309240466586785
      g_tire_load: -0.14153964523986862
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.23783907849281075
      held_out_passive_rms_body_acc: 0.48337348869266844
      held_out_decrease_pct: 50.79600266533646
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.008212217313570806
      held_out_rms_body_acc_worst: 0.24033423959641786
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
        - 29373480234878759
      held_out_seeds:
        - 8751825445358634875
        - 8911666135585194688
        - 503318439160072446
  C:
    gains:
      c_sky: 3360.445218259246
      c_ground: 95.13247501390094
    metrics:
      objective: 0.7859842744639947
      g_stroke: -0.6992811693156828
      g_force: -0.7404263302793208
      g_tire_load: -1.416816368671192e-07
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.7954829267961155
      held_out_passive_rms_body_acc: 0.9667550229260001
      held_out_decrease_pct: 17.716183735100653
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.0541719803695569
      held_out_rms_body_acc_worst: 0.8126217814529089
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
        - 29373480234878759
      held_out_seeds:
        - 8751825445358634875
        - 8911666135585194688
        - 503318439160072446
