raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_kalman
provenance:
  stage_hash: 795a9172e45ebe07
  tune_seed: 3302480278229645670
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 997.0833365547533
      kappa2: 569.0639691478328
      beta1: 0.44552323375130076
      beta2: 2.549562013093017
    metrics:
      objective: 0.26800874978153233
      g_stroke: -0.6747652238742902
      g_force: -0.5073311781472303
      g_tire_load: -0.23779307657758864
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
