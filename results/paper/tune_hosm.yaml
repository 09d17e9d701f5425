raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm
provenance:
  stage_hash: 97ccb6d01c9909a5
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
      g_stroke: -0.77604458990746839
      g_force: -0.6402641068249233
      g_tire_load: -0.63849408472996827
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.12683598938278859
      held_out_passive_rms_body_acc: 0.24170679780460222
      held_out_decrease_pct: 47.524856340480817
      held_out_constraints_ok: true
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
      objective: 0.28378678934332408
      g_stroke: -0.55823576518950357
      g_force: -0.3121236684500045
      g_tire_load: -0.31693721810718589
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2760133225687571
      held_out_passive_rms_body_acc: 0.48341438927961128
      held_out_decrease_pct: 42.903370547145947
      held_out_constraints_ok: true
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
      objective: 0.66966566804015115
      g_stroke: -0.61127649728889311
      g_force: -0.48981135372297879
      g_tire_load: -0.00042237053328220142
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.64547115983206738
      held_out_passive_rms_body_acc: 0.96683512800726701
      held_out_decrease_pct: 33.238755902214614
      held_out_constraints_ok: false
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 3673576450695933381
      held_out_seeds:
        - 4511226027894836780
        - 16465040026532724060
        - 8522850007761251166
