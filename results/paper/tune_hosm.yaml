raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm
provenance:
  stage_hash: f1c28917185632fe
  tune_seed: 14798907750049369695
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.9280848
      kappa2: 433.5282396
      beta1: 0.1012861189
      beta2: 2.337046338
  B:
    gains:
      kappa1: 998.7222015
      kappa2: 754.8379212
      beta1: 0.0122108578
      beta2: 3.307719342
  C:
    gains:
      kappa1: 999.1419522
      kappa2: 126.5370112
      beta1: 5.539955403
      beta2: 0.9101456551
