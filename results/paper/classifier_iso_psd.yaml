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
  stage_hash: 3ce45ab898bc0e1d
  classifier_seed: 17843986718805235280
  road_seeds:
    test-A-A: 292149237732779598
    test-A-B: 1558844305615705528
    test-A-C: 5322349376631768956
    test-B-A: 2464024944819082943
    test-B-B: 13404792825080099503
    test-B-C: 8760060675555308331
    test-C-A: 2617710532769841931
    test-C-B: 9347638467811159429
    test-C-C: 12909771809430170501
    validation: 5990377635204283266
  cv_accuracy: 0
  gamma_wheel_acc: 0
  gamma_body_acc: 0
