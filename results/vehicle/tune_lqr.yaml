raisc: controller_database
controller: lqr
description: tuned by study vehicle, stage tune_lqr
provenance:
  stage_hash: c1a2d62c3c5bd3c4
  tune_seed: 16338865131727172878
  optimizer: pso
sets:
  A:
    gains:
      w_stroke: 441.6420886185708
      w_tire: 0.07441780635190876
      w_force: 816.1863474786287
    metrics:
      objective: 0.1005616654984027
      g_stroke: -0.911820473774327
      g_force: -0.9592408234586299
      g_tire_load: -0.7787110806943872
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.1047164417004341
      held_out_passive_rms_body_acc: 0.11123296899419516
      held_out_decrease_pct: 5.858449480118733
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.011735208275548387
      held_out_rms_body_acc_worst: 0.10826127378947212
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
        - 13159797133187917720
        - 335211820540086045
        - 961476892319366735
        - 11081636746093055632
        - 9584253810527882067
        - 18002605391159451684
        - 4257738042431863837
        - 9383693513554405356
      held_out_seeds:
        - 7564834403699454878
        - 4509458105609624655
        - 1659734945367733696
  B:
    gains:
      w_stroke: 441.6420886185708
      w_tire: 0.07441780635190876
      w_force: 816.1863474786287
    metrics:
      objective: 0.2011399155339318
      g_stroke: -0.8236460521840421
      g_force: -0.9184740186661748
      g_tire_load: -0.5574526891652936
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.20945150836244286
      held_out_passive_rms_body_acc: 0.2224660446312007
      held_out_decrease_pct: 5.85012256155003
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.023475017586779046
      held_out_rms_body_acc_worst: 0.2165418431647164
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
        - 13159797133187917720
        - 335211820540086045
        - 961476892319366735
        - 11081636746093055632
        - 9584253810527882067
        - 18002605391159451684
        - 4257738042431863837
        - 9383693513554405356
      held_out_seeds:
        - 7564834403699454878
        - 4509458105609624655
        - 1659734945367733696
  C:
    gains:
      w_stroke: 442.68579083871725
      w_tire: 0.04380825274618161
      w_force: 816.7892772107762
    metrics:
      objective: 0.4023463370653257
      g_stroke: -0.6473386328897199
      g_force: -0.8368368530544289
      g_tire_load: -0.11502784951964784
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.4189737777554516
      held_out_passive_rms_body_acc: 0.44493294239484493
      held_out_decrease_pct: 5.8343993365985725
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.046962492867684245
      held_out_rms_body_acc_worst: 0.43315509078730163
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
        - 13159797133187917720
        - 335211820540086045
        - 961476892319366735
        - 11081636746093055632
        - 9584253810527882067
        - 18002605391159451684
        - 4257738042431863837
        - 9383693513554405356
      held_out_seeds:
        - 7564834403699454878
        - 4509458105609624655
        - 1659734945367733696
