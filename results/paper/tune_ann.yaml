raisc: controller_database
controller: ann
description: tuned by study paper, stage tune_ann
provenance:
  stage_hash: cfafe9bc15dfa633
  tune_seed: 5917054126987476635
  optimizer: pso
sets:
  A:
    gains:
      w_h0_0: -2.0591423222053002
      w_h0_1: 1.1035902667969066
      w_h0_2: 2.5301022544528773
      w_h0_3: 3.6060712973758022
      w_h1_0: 0.7964900072887006
      w_h1_1: 1.3412132972839113
      w_h1_2: 4.95753591267626
      w_h1_3: 4.3101109256796
      w_h2_0: -1.448179494415147
      w_h2_1: 2.521894022909263
      w_h2_2: -1.8695056586701673
      w_h2_3: 2.3481392966498564
      w_h3_0: 3.9656073913705026
      w_h3_1: -0.4498736351222221
      w_h3_2: 0.10302795621437327
      w_h3_3: 1.857252680770684
      b_h0: 3.9461850951539312
      b_h1: 1.9183438628159408
      b_h2: 3.9127717073040342
      b_h3: -4.946394221413665
      w_o0: -2.591257504291719
      w_o1: -0.9403073988749243
      w_o2: 0.21770299789742295
      w_o3: 1.4833249102981094
      b_o: 2.5522938539882802
    metrics:
      objective: 0.10526998740489465
      g_stroke: -0.1491711177653069
      g_force: -0.055757095307875426
      g_tire_load: -0.5676331485833261
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.09703298381613056
      held_out_passive_rms_body_acc: 0.2408097089721847
      held_out_decrease_pct: 59.705535034163184
      held_out_constraints_ok: true
      held_out_rms_body_acc_ci95: 0.007393022584372863
      held_out_rms_body_acc_worst: 0.1001356407220574
      held_out_roads: 3
      held_out_violations: 0
      held_out_violation_fraction: 0
      held_out_violation_upper95: 0.6315968501359612
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 432078100360507036
      held_out_seeds:
        - 5273381770535028486
        - 11336723255260204337
        - 12316730463005211785
  B:
    gains:
      w_h0_0: -2.9819568832201613
      w_h0_1: 1.601949773040399
      w_h0_2: -4.21746969614852
      w_h0_3: 0.583882901952328
      w_h1_0: -0.9190700171502725
      w_h1_1: -1.1499714652552822
      w_h1_2: 3.106007468440937
      w_h1_3: -0.8765564775930833
      w_h2_0: 3.7617601065550366
      w_h2_1: 1.2143517244096769
      w_h2_2: -0.931677155882298
      w_h2_3: -1.116968473480992
      w_h3_0: -4.102742176784478
      w_h3_1: 2.649853337989201
      w_h3_2: -4.520126137359304
      w_h3_3: 2.2888418214249064
      b_h0: -0.5898037338787715
      b_h1: 3.243678904732822
      b_h2: -2.860388937218663
      b_h3: 0.13496329181226127
      w_o0: 0.04976510623657611
      w_o1: -0.531099236970428
      w_o2: -0.9863091119621109
      w_o3: -2.1630456464885057
      b_o: 0.11504229314649651
    metrics:
      objective: 0.3255167846831704
      g_stroke: -0.006963114283107696
      g_force: -0.01653739783430319
      g_tire_load: -0.4089105600977274
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.3102518045095674
      held_out_passive_rms_body_acc: 0.4816202239344696
      held_out_decrease_pct: 35.58164938028412
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.013782740969329257
      held_out_rms_body_acc_worst: 0.313464249213516
      held_out_roads: 3
      held_out_violations: 2
      held_out_violation_fraction: 0.6666666666666666
      held_out_violation_upper95: 0.9830475724915585
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 432078100360507036
      held_out_seeds:
        - 5273381770535028486
        - 11336723255260204337
        - 12316730463005211785
  C:
    gains:
      w_h0_0: -0.7814958532831682
      w_h0_1: 1.100782002731854
      w_h0_2: 0.24246459098090778
      w_h0_3: 3.536515299760905
      w_h1_0: 2.5250491939003834
      w_h1_1: 4.269196593593601
      w_h1_2: 1.3233914840442607
      w_h1_3: -2.0049341051131746
      w_h2_0: 1.2794354520893267
      w_h2_1: 3.732349603788489
      w_h2_2: -0.10325238832427788
      w_h2_3: 4.051741506651547
      w_h3_0: 0.7228228562475535
      w_h3_1: 4.368522992782187
      w_h3_2: -4.680569081099354
      w_h3_3: 1.7029371974240401
      b_h0: 2.48706349036943
      b_h1: 1.570366474993478
      b_h2: 0.9013826628720956
      b_h3: 0.029750054023568055
      w_o0: -3.8233115011418226
      w_o1: -3.046766040492544
      w_o2: -0.16614142738607118
      w_o3: 3.3584774205710994
      b_o: 3.5591079298245063
    metrics:
      objective: 0.7615810540917511
      g_stroke: -0.42944803493307193
      g_force: -0.11840518986015736
      g_tire_load: -0.006221984957041293
      feasible: true
      status: ok
      held_out_rms_body_acc: 0.781028104246221
      held_out_passive_rms_body_acc: 0.9632468958310311
      held_out_decrease_pct: 18.91714288137961
      held_out_constraints_ok: false
      held_out_rms_body_acc_ci95: 0.04785829471864517
      held_out_rms_body_acc_worst: 0.8023755781352028
      held_out_roads: 3
      held_out_violations: 3
      held_out_violation_fraction: 1
      held_out_violation_upper95: 1
      aggregate: worst
      tuning_roads: 1
      tuning_violations: 0
    provenance:
      stop_reason: max_iterations
      evaluations: 2000
      tuning_seeds:
        - 432078100360507036
      held_out_seeds:
        - 5273381770535028486
        - 11336723255260204337
        - 12316730463005211785
