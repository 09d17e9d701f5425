raisc: controller_database
controller: hosm
description: tuned by study sensor_timing, stage tune_kalman
provenance:
  stage_hash: d709108e2e5e256f
  tune_seed: 2544675107523830899
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 994.4101260671835
      kappa2: 533.6038456631941
      beta1: 1.048801052063385
      beta2: 2.2620843436561566
    metrics:
      objective: 0.27588302727613867
      g_stroke: -0.6369988726719702
      g_force: -0.47532407779369057
      g_tire_load: -0.4144762757272249
      feasible: true
      status: ok
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 200
      tuning_seeds:
        - 17491617959511545304
