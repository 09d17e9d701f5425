raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_kalman
provenance:
  stage_hash: 892dc5927a052ee3
  tune_seed: 3302480278229645670
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 930.0498834307068
      kappa2: 102.86099477143277
      beta1: 5.4486573459289955
      beta2: 15.576824662657188
    metrics:
      objective: 0.4074360912678378
      g_stroke: -0.7644287618407525
      g_force: -0.7357005685603875
      g_tire_load: -0.4692281711206462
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
