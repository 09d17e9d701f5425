raisc: controller_database
controller: hosm
description: tuned by study components, stage tune_hosm
provenance:
  stage_hash: e311eca636834f33
  tune_seed: 13177145772247189594
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.9275289806008
      kappa2: 52.64605280638685
      beta1: 0.0033851727462549663
      beta2: 2.757259424115471
    metrics:
      objective: 0.13437456547396984
      g_stroke: -0.8599793798494306
      g_force: -0.7430705048947293
      g_tire_load: -0.669673102320921
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.12827878478276405
      held_out_passive_rms_body_acc: 0.242680373830673
      held_out_decrease_pct: 47.14084919274566
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.006104985649099719
      held_out_rms_body_acc_worst: 0.1334633657473362
      held_out_roads: 5
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.450719728346941
      aggregate: worst
      tuning_roads: 3
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 15004706102348261006
        - 1811926863420237909
        - 2245775351753485174
      held_out_seeds:
        - 17444687237044466640
        - 16404784656660215053
        - 3011525006845324695
        - 16689319941418908170
        - 915729132624724960
  B:
    gains:
      kappa1: 999.1393416184737
      kappa2: 614.2352034558867
      beta1: 0.1281148057449162
      beta2: 3.393166437609332
    metrics:
      objective: 0.28866887013068304
      g_stroke: -0.6521236130385271
      g_force: -0.4445142658265948
      g_tire_load: -0.3603948606297246
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2769750023254615
      held_out_passive_rms_body_acc: 0.48536151453797316
      held_out_decrease_pct: 42.934288354295994
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.012608613179807786
      held_out_rms_body_acc_worst: 0.2890204504571132
      held_out_roads: 5
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.450719728346941
      aggregate: worst
      tuning_roads: 3
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 15004706102348261006
        - 1811926863420237909
        - 2245775351753485174
      held_out_seeds:
        - 17444687237044466640
        - 16404784656660215053
        - 3011525006845324695
        - 16689319941418908170
        - 915729132624724960
  C:
    gains:
      kappa1: 850.2356741670366
      kappa2: 577.4861875422937
      beta1: 1.9702539904508394
      beta2: 14.053155975767316
    metrics:
      objective: 0.736108836846333
      g_stroke: -0.6193302066447357
      g_force: -0.5387597892301187
      g_tire_load: -1.6908854641450866e-05
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.709022486337146
      held_out_passive_rms_body_acc: 0.9707291640991821
      held_out_decrease_pct: 26.95980376822147
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.015457670598814631
      held_out_rms_body_acc_worst: 0.7165399764986404
      held_out_roads: 5
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.450719728346941
      aggregate: worst
      tuning_roads: 3
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 15004706102348261006
        - 1811926863420237909
        - 2245775351753485174
      held_out_seeds:
        - 17444687237044466640
        - 16404784656660215053
        - 3011525006845324695
        - 16689319941418908170
        - 915729132624724960
