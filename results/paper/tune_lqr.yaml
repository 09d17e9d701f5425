raisc: controller_database
controller: lqr
description: tuned by study paper, stage tune_lqr
provenance:
  stage_hash: ca5c5f98121b9d22
  tune_seed: 3424094344541981489
  optimizer: pso
sets:
  A:
    gains:
      w_stroke: 1.05218487e-06
      w_tire: 0.7482325877
      w_force: 0.001000189692
  B:
    gains:
      w_stroke: 3.098210695e-06
      w_tire: 0.7528562905
      w_force: 0.001011810686
  C:
    gains:
      w_stroke: 0.006947681719
      w_tire: 13.208699
      w_force: 0.008850408757
