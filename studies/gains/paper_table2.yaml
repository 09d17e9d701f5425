raisc: controller_database
controller: hosm
description: >
  The paper's Table 2: PSO-optimised HOSM-NSTSM gains C_A, C_B, C_C
  (kappa1, kappa2 in [0, 1000], beta1, beta2 in [0, 50]), as printed. These
  were tuned on the paper's model, not ours; `raisc tune` retunes them.
provenance: {source: "raisc-paper.txt, Table 2", tuned_by: "the paper's PSO (20 particles x 100 iterations)"}
sets:
  A:
    gains: {kappa1: 332, kappa2: 365, beta1: 14, beta2: 1.7}
  B:
    gains: {kappa1: 440, kappa2: 512, beta1: 39, beta2: 7.8}
  C:
    gains: {kappa1: 417, kappa2: 990, beta1: 14, beta2: 2.6}
