raisc: controller_database
controller: car_lqr
description: tuned by study vehicle, stage tune_car_lqr
provenance:
  stage_hash: 25bd5443cb70941c
  tune_seed: 967248861727597641
  optimizer: pso
sets:
  A:
    gains:
      w_stroke: 451.7874965607863
      w_tire: 0.011287472180180558
      w_force: 848.0787198042931
    metrics:
      objective: 0.10446229386146061
      g_stroke: -0.8971285942140264
      g_force: -0.9659390992487995
      g_tire_load: -0.7640321919663965
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.11679818749598551
      held_out_passive_rms_body_acc: 0.12115227928886617
      held_out_decrease_pct: 3.5939000227136364
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.010763732711592856
      held_out_rms_body_acc_worst: 0.12145209980622204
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
        - 10355593174905513025
        - 10779074505981594142
        - 10497004495514473133
        - 403653470380002669
        - 11480193973079881940
        - 15376115917759826164
        - 8616588489456956507
        - 9400949479482844688
      held_out_seeds:
        - 3257387017573254466
        - 15661842463028088870
        - 14663458678431243366
  B:
    gains:
      w_stroke: 451.7874965607863
      w_tire: 0.011287472180180558
      w_force: 848.0787198042931
    metrics:
      objective: 0.2089407646339846
      g_stroke: -0.7942695087814304
      g_force: -0.9318130855402912
      g_tire_load: -0.5281403175585395
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2336143854337549
      held_out_passive_rms_body_acc: 0.24230472992648155
      held_out_decrease_pct: 3.5865352258552363
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.021526986705035354
      held_out_rms_body_acc_worst: 0.24292204973623044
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
        - 10355593174905513025
        - 10779074505981594142
        - 10497004495514473133
        - 403653470380002669
        - 11480193973079881940
        - 15376115917759826164
        - 8616588489456956507
        - 9400949479482844688
      held_out_seeds:
        - 3257387017573254466
        - 15661842463028088870
        - 14663458678431243366
  C:
    gains:
      w_stroke: 451.7874965607863
      w_tire: 0.011287472180180558
      w_force: 848.0787198042931
    metrics:
      objective: 0.4179463626124515
      g_stroke: -0.5885903522269351
      g_force: -0.8633716786823431
      g_tire_load: -0.05658376700741152
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.4673010143544929
      held_out_passive_rms_body_acc: 0.48461083065535077
      held_out_decrease_pct: 3.57190042109653
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.04305210044753688
      held_out_rms_body_acc_worst: 0.4859156600307105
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
        - 10355593174905513025
        - 10779074505981594142
        - 10497004495514473133
        - 403653470380002669
        - 11480193973079881940
        - 15376115917759826164
        - 8616588489456956507
        - 9400949479482844688
      held_out_seeds:
        - 3257387017573254466
        - 15661842463028088870
        - 14663458678431243366
