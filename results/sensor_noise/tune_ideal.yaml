raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_ideal
provenance:
  stage_hash: 401ae5a9ab33516d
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
      objective: 0.2763343241832736
      g_stroke: -0.7520228915461994
      g_force: -0.5093225098049661
      g_tire_load: -0.3299345407991291
      feasible: true
      status: ok
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 200
      tuning_seeds:
        - 17314619786136756059
