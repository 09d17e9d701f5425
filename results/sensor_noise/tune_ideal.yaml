raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_ideal
provenance:
  stage_hash: 92ec9bd564fc787d
  tune_seed: 15827324744475299884
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 996.2993004963181
      kappa2: 890.286712896024
      beta1: 0.6159870408713192
      beta2: 2.905673216186331
    metrics:
      objective: 0.27574037138704616
      g_stroke: -0.7529759091567454
      g_force: -0.5225213481719235
      g_tire_load: -0.3465622487589728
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
