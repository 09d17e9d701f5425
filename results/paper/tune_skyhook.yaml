raisc: controller_database
controller: skyhook
description: tuned by study paper, stage tune_skyhook
provenance:
  stage_hash: 3eccd16ba9572b0a
  tune_seed: 4053410476078150120
  optimizer: pso
sets:
  A:
    gains:
      c_sky: 5151.064117
      c_ground: 891.8945291
  B:
    gains:
      c_sky: 5106.169757
      c_ground: 890.5398019
  C:
    gains:
      c_sky: 3360.445218
      c_ground: 95.13247501
