raisc: controller_database
controller: hosm
description: tuned by raisc tune
provenance:
  raisc_version: 0.1.0
  git_commit: fe810cec52b6
  command: ./build/raisc tune --controller hosm --road A,B,C --realisations 1 --held-out 5 --out results/tuning/hosm_db.yaml --log results/tuning/hosm_log.csv --table results/tuning/table2.csv --metrics results/tuning/table2_metrics.csv
  time_utc: 2026-12-13T18:23:06Z
  host: vm
  threads: 0
  optimizer: pso
  tune_seed: 1
  swarm: 20
  iterations: 100
  objective: rms_body_acc
  realisations: 1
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
      kappa1: 999.5215236
      kappa2: 922.6743088
      beta1: 0.01240365436
      beta2: 2.617716144
    metrics:
      objective: 0.13464210430931484
      g_stroke: -0.85824138375264236
      g_force: -0.72949755992456389
      g_tire_load: -0.68124944377163477
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.12438440184512267
      held_out_passive_rms_body_acc: 0.24017597526549847
      held_out_decrease_pct: 48.211139058507399
      held_out_constraints_ok: true
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      wall_time_s: 15.338307358
      tuning_seeds:
        - 690296751924668864
      held_out_seeds:
        - 4958714411896560015
        - 13253957353215911948
        - 12485003879858445309
        - 12095565189178134803
        - 8937033426685544544
  B:
    gains:
      kappa1: 999.9755727
      kappa2: 789.1936522
      beta1: 0.06310577631
      beta2: 3.297633661
    metrics:
      objective: 0.28999079854783472
      g_stroke: -0.72714600947669972
      g_force: -0.51978384617259121
      g_tire_load: -0.39643003877064775
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.26944353201897481
      held_out_passive_rms_body_acc: 0.48035294329024891
      held_out_decrease_pct: 43.907175800072906
      held_out_constraints_ok: true
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      wall_time_s: 15.540476786999999
      tuning_seeds:
        - 690296751924668864
      held_out_seeds:
        - 4958714411896560015
        - 13253957353215911948
        - 12485003879858445309
        - 12095565189178134803
        - 8937033426685544544
  C:
    gains:
      kappa1: 999.8406377
      kappa2: 600.4671057
      beta1: 0.03640134353
      beta2: 7.792613116
    metrics:
      objective: 0.63296960339930664
      g_stroke: -0.53395746022547375
      g_force: -0.32513247816378166
      g_tire_load: -0.00054474117204816874
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.59270624401816019
      held_out_passive_rms_body_acc: 0.96071382870287292
      held_out_decrease_pct: 38.305640419643552
      held_out_constraints_ok: false
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      wall_time_s: 15.43124602
      tuning_seeds:
        - 690296751924668864
      held_out_seeds:
        - 4958714411896560015
        - 13253957353215911948
        - 12485003879858445309
        - 12095565189178134803
        - 8937033426685544544
