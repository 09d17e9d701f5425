raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_kalman
provenance:
  stage_hash: 87809bbfe4485405
  tune_seed: 3302480278229645670
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 930.0498834
      kappa2: 102.8609948
      beta1: 5.448657346
      beta2: 15.57682466
