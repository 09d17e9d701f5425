raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_kalman
provenance:
  stage_hash: b4e131572b67ce8d
  tune_seed: 3302480278229645670
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 999.4088545985173
      kappa2: 582.9739349391709
      beta1: 0.018048457534844464
      beta2: 2.85153891452209
    metrics:
      objective: 0.2672541134096226
      g_stroke: -0.6683577258433644
      g_force: -0.5254727253840351
      g_tire_load: -0.23246849184092833
      feasible: true
      status: ok
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 200
      tuning_seeds:
        - 505892037333214071
