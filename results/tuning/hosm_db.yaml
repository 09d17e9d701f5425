raisc: controller_database
controller: hosm
description: tuned by raisc tune
provenance:
  raisc_version: 0.1.0
  git_commit: bcab7e6b4568
  command: build/raisc tune --controller hosm --road A,B,C --swarm 20 --iterations 100 --duration 10 --realisations 3 --held-out 5 --out results/tuning/hosm_db.yaml --log results/tuning/hosm_log.csv --table results/tuning/table2.csv --metrics results/tuning/table2_metrics.csv
  time_utc: 2026-12-13T18:51:36Z
  host: vm
  threads: 0
  optimizer: pso
  tune_seed: 1
  swarm: 20
  iterations: 100
  objective: rms_body_acc
  realisations: 3
  held_out: 5
  scenario:
    speed_kmh: 40
    duration_s: 10
    dt_s: 0.0001
    control_period_s: 0.00020000000000000001
    settle_time_s: 1
sets:
  A:
    gains:
      kappa1: 999.8716381
      kappa2: 888.2097841
      beta1: 0.03543853888
      beta2: 2.648793789
    metrics:
      objective: 0.1307229199789606
      g_stroke: -0.85251493112939991
      g_force: -0.72513641497785253
      g_tire_load: -0.6642364661632405
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.12437307650039715
      held_out_passive_rms_body_acc: 0.24017597526549847
      held_out_decrease_pct: 48.215854494642507
      held_out_constraints_ok: true
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      wall_time_s: 59.140350890999997
      tuning_seeds:
        - 690296751924668864
        - 17774523560779579303
        - 5044995207218424819
      held_out_seeds:
        - 4958714411896560015
        - 13253957353215911948
        - 12485003879858445309
        - 12095565189178134803
        - 8937033426685544544
  B:
    gains:
      kappa1: 999.3735047
      kappa2: 561.1089707
      beta1: 0.04001853078
      beta2: 3.438947774
    metrics:
      objective: 0.28244730098478327
      g_stroke: -0.70394111825540084
      g_force: -0.51476553587837026
      g_tire_load: -0.37677657079056925
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.26929791923606688
      held_out_passive_rms_body_acc: 0.48035294329024891
      held_out_decrease_pct: 43.937489506888262
      held_out_constraints_ok: true
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      wall_time_s: 46.571338009999998
      tuning_seeds:
        - 690296751924668864
        - 17774523560779579303
        - 5044995207218424819
      held_out_seeds:
        - 4958714411896560015
        - 13253957353215911948
        - 12485003879858445309
        - 12095565189178134803
        - 8937033426685544544
  C:
    gains:
      kappa1: 999.1243446
      kappa2: 689.2252857
      beta1: 3.245953249
      beta2: 2.206586384
    metrics:
      objective: 0.62261119780020191
      g_stroke: -0.50264463363455736
      g_force: -0.31652853893906563
      g_tire_load: -0.0012298300869719725
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.5989446431941905
      held_out_passive_rms_body_acc: 0.96071382870287292
      held_out_decrease_pct: 37.656290010640561
      held_out_constraints_ok: false
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      wall_time_s: 47.533793719999998
      tuning_seeds:
        - 690296751924668864
        - 17774523560779579303
        - 5044995207218424819
      held_out_seeds:
        - 4958714411896560015
        - 13253957353215911948
        - 12485003879858445309
        - 12095565189178134803
        - 8937033426685544544
