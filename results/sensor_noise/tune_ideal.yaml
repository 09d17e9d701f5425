raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_ideal
provenance:
  stage_hash: edeca383d8c7d692
  tune_seed: 15827324744475299884
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 992.5217764548643
      kappa2: 819.6790696508565
      beta1: 0.730238220715196
      beta2: 2.263407890808824
    metrics:
      objective: 0.27633432418327358
      g_stroke: -0.75202289154619939
      g_force: -0.50932250980496607
      g_tire_load: -0.32993454079912909
      feasible: true
      status: ok
    provenance:
      stop_reason: max_iterations
      evaluations: 200
      tuning_seeds:
        - 17314619786136756059
