raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_kalman
provenance:
  stage_hash: dd6a3956d7087630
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
      objective: 0.40743609126783781
      g_stroke: -0.76442876184075248
      g_force: -0.73570056856038746
      g_tire_load: -0.46922817112064619
      feasible: true
      status: ok
    provenance:
      stop_reason: max_iterations
      evaluations: 200
      tuning_seeds:
        - 505892037333214071
