# The road classifier off its design point (docs/classifier.md
# "Robustness"): frames right per cell of {passive, skyhook, lqr, hosm with
# each of the paper's Table 2 sets} x {25, 40, 55, 70 km/h} x classes A-E,
# on roads drawn from each robustness stage's own seed (never a training or
# testing road), for the PNN and the model-based iso_psd on the same
# records. Two PNNs: one trained as the paper trains it (hosm set B, 40
# km/h only; classes A-E), one trained across the cells' designs and
# speeds with speed-scaled features, its insensitive bands chosen over
# those designs, 6 features (4: 44 of 72 A-C cells met the goal, 6: 51, 8:
# 48, measured on the grid of `raisc classifier-robustness`; level-4
# packets: 31). Goal (issue 14): >= 95 % of frames
# right in every A-C cell, >= 90 % in D-E.
#   build/raisc run studies/examples/classifier_robustness.yaml --out results/classifier_robustness
#   /usr/bin/python3 scripts/plot_classifier_robustness.py results/classifier_robustness
raisc: study
name: classifier_robustness
seed: 14
base:
  road: {type: iso, class: B, speed_kmh: 40}
  simulation: {duration: 10}
stages:
  - name: pnn_paper
    kind: train-classifier
    set: {controller.type: hosm}
    gains_file: ../gains/paper_table2.yaml
    classifier: {classes: [A, B, C, D, E], train_duration: 60, test_duration: 20}
  - name: pnn_across
    kind: train-classifier
    set: {controller.type: hosm}
    gains_file: ../gains/paper_table2.yaml
    classifier:
      classes: [A, B, C, D, E]
      speeds: [25, 40, 55, 70]
      controllers: [passive, skyhook, lqr, "hosm:A", "hosm:B", "hosm:C"]
      speed_reference: 40
      features: 6
      train_duration: 20
      test_duration: 20
  - {name: robustness_pnn_paper, kind: classifier-robustness, classifier_from: pnn_paper, gains_file: ../gains/paper_table2.yaml}
  - {name: robustness, kind: classifier-robustness, classifier_from: pnn_across, gains_file: ../gains/paper_table2.yaml}
