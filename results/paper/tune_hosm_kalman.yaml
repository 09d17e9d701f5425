raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm_kalman
provenance:
  stage_hash: c2e9a97b71f8ae83
  tune_seed: 15069181346411525248
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 998.7386963
      kappa2: 214.7863695
      beta1: 2.029156488
      beta2: 2.836475905
  B:
    gains:
      kappa1: 997.5563491
      kappa2: 954.9731653
      beta1: 1.632352564
      beta2: 3.899613155
  C:
    gains:
      kappa1: 999.6132612
      kappa2: 772.5286136
      beta1: 2.497115427
      beta2: 5.604624662
