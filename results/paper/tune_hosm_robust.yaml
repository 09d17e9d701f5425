raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm_robust
provenance:
  stage_hash: bd64677be94edf4c
  tune_seed: 6988840579919031025
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.8480854598531
      kappa2: 493.6333894959749
      beta1: 0.0133418313418817
      beta2: 2.559925527643407
    metrics:
      objective: 0.1285368839324285
      g_stroke: -0.7806422298822744
      g_force: -0.6825332699296986
      g_tire_load: -0.5251517590688778
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.12704527766680082
      held_out_passive_rms_body_acc: 0.24176653343106175
      held_out_decrease_pct: 47.451255612668575
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.0015103846777005973
      held_out_rms_body_acc_worst: 0.13409456405197492
      held_out_roads: 20
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.13910834066826516
      aggregate: worst
      tuning_roads: 10
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 8900044325205589091
        - 7979554544577268834
        - 11987649976746339614
        - 1799929086231385479
        - 15918125838161818947
        - 11592711197803603383
        - 1160028411563200594
        - 15069591176745353213
        - 11654053179711562152
        - 1517262090467670017
      held_out_seeds:
        - 2109178717820776240
        - 9149227501317033691
        - 9431094376514378957
        - 2341501361125165437
        - 2893221525740833021
        - 2586983088126731971
        - 11131982680545993822
        - 10837000964089804983
        - 18153157713353215946
        - 17836750643326007306
        - 8714991434654073141
        - 11021435842452658793
        - 4604104625081219841
        - 18234148243084616159
        - 14138591202625422053
        - 13231630056504909934
        - 1069045569635702645
        - 2625349388905114384
        - 17022861759516517851
        - 17502340522472469478
  B:
    gains:
      kappa1: 999.8742428657064
      kappa2: 459.84806866776535
      beta1: 0.013462106538749827
      beta2: 3.6843736479034725
    metrics:
      objective: 0.27856305006556364
      g_stroke: -0.5984753310580762
      g_force: -0.3446976509122591
      g_tire_load: -0.12740558854710504
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2754219982390571
      held_out_passive_rms_body_acc: 0.48353397178219054
      held_out_decrease_pct: 43.03978328060022
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.0031935043358772993
      held_out_rms_body_acc_worst: 0.28912539253178154
      held_out_roads: 20
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.13910834066826516
      aggregate: worst
      tuning_roads: 10
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 8900044325205589091
        - 7979554544577268834
        - 11987649976746339614
        - 1799929086231385479
        - 15918125838161818947
        - 11592711197803603383
        - 1160028411563200594
        - 15069591176745353213
        - 11654053179711562152
        - 1517262090467670017
      held_out_seeds:
        - 2109178717820776240
        - 9149227501317033691
        - 9431094376514378957
        - 2341501361125165437
        - 2893221525740833021
        - 2586983088126731971
        - 11131982680545993822
        - 10837000964089804983
        - 18153157713353215946
        - 17836750643326007306
        - 8714991434654073141
        - 11021435842452658793
        - 4604104625081219841
        - 18234148243084616159
        - 14138591202625422053
        - 13231630056504909934
        - 1069045569635702645
        - 2625349388905114384
        - 17022861759516517851
        - 17502340522472469478
  C:
    gains:
      kappa1: 999.5657620005965
      kappa2: 250.94198320543975
      beta1: 8.886996773113808
      beta2: 0.8072290954457091
    metrics:
      objective: 0.7210772691953411
      g_stroke: -0.4302546532633468
      g_force: -0.37346550469989714
      g_tire_load: -5.124854226712383e-05
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.7103380908084175
      held_out_passive_rms_body_acc: 0.9670751830004691
      held_out_decrease_pct: 26.547790358500713
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.008421704670504593
      held_out_rms_body_acc_worst: 0.7504598140385249
      held_out_roads: 20
      held_out_violations: 1
      held_out_violation_fraction: 0.05
      held_out_violation_upper95: 0.2161061642068473
      aggregate: worst
      tuning_roads: 10
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 8900044325205589091
        - 7979554544577268834
        - 11987649976746339614
        - 1799929086231385479
        - 15918125838161818947
        - 11592711197803603383
        - 1160028411563200594
        - 15069591176745353213
        - 11654053179711562152
        - 1517262090467670017
      held_out_seeds:
        - 2109178717820776240
        - 9149227501317033691
        - 9431094376514378957
        - 2341501361125165437
        - 2893221525740833021
        - 2586983088126731971
        - 11131982680545993822
        - 10837000964089804983
        - 18153157713353215946
        - 17836750643326007306
        - 8714991434654073141
        - 11021435842452658793
        - 4604104625081219841
        - 18234148243084616159
        - 14138591202625422053
        - 13231630056504909934
        - 1069045569635702645
        - 2625349388905114384
        - 17022861759516517851
        - 17502340522472469478
