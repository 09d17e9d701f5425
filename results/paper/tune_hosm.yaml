raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm
provenance:
  stage_hash: f2633053af5def10
  tune_seed: 14798907750049369695
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.9280847817064
      kappa2: 433.52823959780386
      beta1: 0.10128611888362347
      beta2: 2.3370463376691273
    metrics:
      objective: 0.13177985423275035
      g_stroke: -0.7760445899074684
      g_force: -0.6402641068249233
      g_tire_load: -0.6384940847299683
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.1268359893827886
      held_out_passive_rms_body_acc: 0.24170679780460222
      held_out_decrease_pct: 47.52485634048082
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.005879432810136862
      held_out_rms_body_acc_worst: 0.12956891739855403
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
      kappa1: 998.7222015134239
      kappa2: 754.8379211709697
      beta1: 0.012210857796939936
      beta2: 3.3077193416192685
    metrics:
      objective: 0.2837867893433241
      g_stroke: -0.5582357651895036
      g_force: -0.3121236684500045
      g_tire_load: -0.3169372181071859
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2760133225687571
      held_out_passive_rms_body_acc: 0.4834143892796113
      held_out_decrease_pct: 42.90337054714595
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.011332689386509056
      held_out_rms_body_acc_worst: 0.2810276834911199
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
      kappa1: 999.1419522209944
      kappa2: 126.53701118770338
      beta1: 5.5399554033213105
      beta2: 0.9101456551416987
    metrics:
      objective: 0.6696656680401512
      g_stroke: -0.6112764972888931
      g_force: -0.4898113537229788
      g_tire_load: -0.0004223705332822014
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.6454711598320674
      held_out_passive_rms_body_acc: 0.966835128007267
      held_out_decrease_pct: 33.23875590221461
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.021024601198425596
      held_out_rms_body_acc_worst: 0.6550560807485621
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
