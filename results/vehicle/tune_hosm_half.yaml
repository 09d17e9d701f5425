raisc: controller_database
controller: hosm
description: tuned by study vehicle, stage tune_hosm_half
provenance:
  stage_hash: b719655509bb7169
  tune_seed: 9571419876629547383
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.4718583509948
      kappa2: 700.3100897779743
      beta1: 0.020146783459985468
      beta2: 2.7867007974708136
    metrics:
      objective: 0.09187293971898375
      g_stroke: -0.8257705916225934
      g_force: -0.7281683026283617
      g_tire_load: -0.6192027185419036
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.10478586443877298
      held_out_passive_rms_body_acc: 0.1643506842774345
      held_out_decrease_pct: 36.24251404886899
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.0067377380994667726
      held_out_rms_body_acc_worst: 0.10646306819256562
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 8
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 300
      tuning_seeds:
        - 16768601029264140195
        - 5856125998335330120
        - 14996265651630244546
        - 4691826350015920919
        - 1092626216333236243
        - 2022161362437950971
        - 8065022455296049480
        - 15766221374741952502
      held_out_seeds:
        - 16756015417142720925
        - 16444396376142967071
        - 5935773604831434630
  B:
    gains:
      kappa1: 999.8183655607049
      kappa2: 315.75570961692847
      beta1: 0.04066687586324902
      beta2: 4.05344592040694
    metrics:
      objective: 0.19705257171780632
      g_stroke: -0.6975450226258308
      g_force: -0.5088678185986143
      g_tire_load: -0.3003084154599207
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.22309227736717804
      held_out_passive_rms_body_acc: 0.32870180411757083
      held_out_decrease_pct: 32.129281137933184
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.010731050227917966
      held_out_rms_body_acc_worst: 0.22608669979737195
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 8
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 300
      tuning_seeds:
        - 16768601029264140195
        - 5856125998335330120
        - 14996265651630244546
        - 4691826350015920919
        - 1092626216333236243
        - 2022161362437950971
        - 8065022455296049480
        - 15766221374741952502
      held_out_seeds:
        - 16756015417142720925
        - 16444396376142967071
        - 5935773604831434630
  C:
    gains:
      kappa1: 687.8301073896017
      kappa2: 855.320598642771
      beta1: 5.010086559192901
      beta2: 5.137588420267739
    metrics:
      objective: 0.47616790236997975
      g_stroke: -0.49416504498063374
      g_force: -0.41164089882208543
      g_tire_load: -0.0010701319721568847
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.5229322854830672
      held_out_passive_rms_body_acc: 0.6574070927352395
      held_out_decrease_pct: 20.455332584361063
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.020272989210806173
      held_out_rms_body_acc_worst: 0.5302268238694057
      held_out_roads: 3
      held_out_violations: 1
      held_out_violation_fraction: 0.3333333333333333
      held_out_violation_upper95: 0.8646496378284162
      aggregate: worst
      tuning_roads: 8
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 300
      tuning_seeds:
        - 16768601029264140195
        - 5856125998335330120
        - 14996265651630244546
        - 4691826350015920919
        - 1092626216333236243
        - 2022161362437950971
        - 8065022455296049480
        - 15766221374741952502
      held_out_seeds:
        - 16756015417142720925
        - 16444396376142967071
        - 5935773604831434630
