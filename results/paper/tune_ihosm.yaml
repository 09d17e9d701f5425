raisc: controller_database
controller: ihosm
description: tuned by study paper, stage tune_ihosm
provenance:
  stage_hash: 762b9bb5c515c16a
  tune_seed: 13967970938237579679
  optimizer: pso
sets:
  A:
    gains:
      k1: 49.99999234
      c1: 1.966329234e-06
      k_x: 22791.76269
      L: 130429.2693
  B:
    gains:
      k1: 49.99985041
      c1: 4.747038161e-05
      k_x: 23197.76578
      L: 260828.689
  C:
    gains:
      k1: 0.003970360482
      c1: 28.12566505
      k_x: 27173.38543
      L: 439461.2243
