raisc: controller_database
controller: hosm
description: tuned by study sensor_noise, stage tune_ideal
provenance:
  stage_hash: bf6f098ab1df146f
  tune_seed: 15827324744475299884
  optimizer: pso
sets:
  B:
    gains:
      kappa1: 992.5217765
      kappa2: 819.6790697
      beta1: 0.7302382207
      beta2: 2.263407891
