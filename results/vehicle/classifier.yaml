raisc: road_classifier
method: iso_psd
signal: wheel_acc
rate_hz: 200
cutoff_hz: 50
filter_order: 4
frame_s: 1
overlap: 0.5
wavelet: db4
levels: 6
iso_psd:
  sprung_mass: 342.5
  unsprung_mass: 40
  tire_stiffness: 268000
  n_min: 0.010999999999999999
  n_max: 2.8300000000000001
  periods: 3
  f_max_fraction: 0.59999999999999998
  waviness: 2
  min_bins: 4
  tapers: 3
classes:
  - A
  - B
  - C
  - D
  - E
  - F
  - G
  - H
provenance:
  stage_hash: 5adbcce23dfa4359
  classifier_seed: 10833646515823198703
  road_seeds:
    test-A-A: 9440691156540317396
    test-A-B: 8027508407049618397
    test-A-C: 16604538299839661486
    test-B-A: 15488694454150605638
    test-B-B: 6802230013376168493
    test-B-C: 15445242650702424277
    test-C-A: 8731420735086889903
    test-C-B: 9344522328245138887
    test-C-C: 2621261912066111725
    validation: 10396855035348983397
  cv_accuracy: 0
  gamma_wheel_acc: 0
  gamma_body_acc: 0
