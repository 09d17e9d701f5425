raisc: controller_database
controller: hosm
description: tuned by study paper, stage tune_hosm_robust
provenance:
  stage_hash: 7504f8426bebca3f
  tune_seed: 6988840579919031025
  optimizer: pso
sets:
  A:
    gains:
      kappa1: 999.9298611756008
      kappa2: 573.8110004055754
      beta1: 0.012486017305242632
      beta2: 2.560158927520902
    metrics:
      objective: 0.1285367726257174
      g_stroke: -0.8023236015681565
      g_force: -0.6847135345170121
      g_tire_load: -0.5268704383110714
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.12702391094992665
      held_out_passive_rms_body_acc: 0.24176653343106175
      held_out_decrease_pct: 47.460093360627695
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.001512879395468597
      held_out_rms_body_acc_worst: 0.1341340261063562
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
      kappa1: 999.8477751531358
      kappa2: 538.3919466001772
      beta1: 0.019018764655020164
      beta2: 3.7024231311872438
    metrics:
      objective: 0.27853634856338233
      g_stroke: -0.5665650304732563
      g_force: -0.3441789425440559
      g_tire_load: -0.12988244226745105
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.2754358265078813
      held_out_passive_rms_body_acc: 0.48353397178219054
      held_out_decrease_pct: 43.0369234466214
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.003201371905927784
      held_out_rms_body_acc_worst: 0.28924771699644536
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
      kappa1: 991.7269916579089
      kappa2: 186.21791294484282
      beta1: 8.868782264285024
      beta2: 0.6697813939171808
    metrics:
      objective: 0.7211501417882353
      g_stroke: -0.3991534595709547
      g_force: -0.34067200070233317
      g_tire_load: -0.0002972548266000352
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.7104437495105855
      held_out_passive_rms_body_acc: 0.9670751830004691
      held_out_decrease_pct: 26.536864765121283
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.00847862244359664
      held_out_rms_body_acc_worst: 0.7516213916905118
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
