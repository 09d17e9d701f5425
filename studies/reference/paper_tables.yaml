# The paper's published figures, typed from raisc-paper.txt so that our
# regenerated tables can print them beside our own. Nothing here is an
# input to any computation; every "ours" column is computed.
table2:  # PSO-optimised HOSM-NSTSM gains C_j = [kappa1 kappa2 beta1 beta2]
  ranges: {kappa1: [0, 1000], kappa2: [0, 1000], beta1: [0, 50], beta2: [0, 50]}
  A: {kappa1: 332, kappa2: 365, beta1: 14, beta2: 1.7}
  B: {kappa1: 440, kappa2: 512, beta1: 39, beta2: 7.8}
  C: {kappa1: 417, kappa2: 990, beta1: 14, beta2: 2.6}
table4:  # RMS sprung mass acceleration [m/s^2] and % decrease (eq 43)
  passive: {A: 0.233, B: 0.444, C: 0.933, All: 0.611}
  ann:     {A: 0.175, B: 0.337, C: 0.668, All: 0.445}
  ihosm:   {A: 0.147, B: 0.306, C: 0.595, All: 0.401}
  raisc:   {A: 0.133, B: 0.276, C: 0.557, All: 0.396}
  decrease_pct:
    ann:   {A: 25, B: 24, C: 28, All: 27}
    ihosm: {A: 37, B: 31, C: 36, All: 34}
    raisc: {A: 43, B: 38, C: 40, All: 40}
table5:  # RAISC % decrease under uncertainty and sensor noise
  m_b_5:        {A: 40.3, B: 34.1, C: 37.3}
  m_b_7.5:      {A: 38.1, B: 31.9, C: 35.5}
  k_s_10:       {A: 38.9, B: 37.1, C: 35.8}
  k_s_20:       {A: 34.3, B: 32.3, C: 30.5}
  c_p_10:       {A: 37.7, B: 32.6, C: 30.5}
  c_p_20:       {A: 32.2, B: 27.7, C: 25.8}
  beta_e_C_tp_5:   {A: 37.7, B: 32.9, C: 31.5}
  beta_e_C_tp_7.5: {A: 34.7, B: 29.9, C: 28.2}
  stroke_noise_2.5e-3: {A: 39.1, B: 33.1, C: 35.1}
  stroke_noise_5e-3:   {A: 38.2, B: 32.2, C: 30.7}
classifier:
  f_score_testing: 0.987
  f_score_validation: 0.947
  f_score_interval_1s: 0.981
online_decrease_pct: {A: 42.9, B: 37.8, C: 40.3}  # Sect 4.3
