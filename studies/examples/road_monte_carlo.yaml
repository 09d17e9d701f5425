# Monte Carlo over road realisations and parameter scatter: the paper's
# HOSM-NSTSM (Table 2 set C_B) against passive on class B, 20 realisations
# each with +-10 % damping and sprung mass scatter; the summary table gives
# the mean and a 95 % confidence interval over the 20 draws (group_by: []:
# the random draws are pooled, not each a group of one).
raisc: study
name: road_monte_carlo
seed: 5
base:
  road: {type: iso, class: B}
  simulation: {duration: 10}
profiles:
  quick:
    base: {simulation: {duration: 2, settle_time: 0.5}}
    stages:
      passive: {sweep: {random: {count: 3}}}
      hosm: {sweep: {random: {count: 3}}}
stages:
  - name: passive
    set: {controller.type: passive}
    sweep:
      random: {count: 20, seed: 9, params: {vehicle.damping: {relative: 0.1}, vehicle.sprung_mass: {relative: 0.1}}}
    summary: true
    group_by: []
  - name: hosm
    set: {controller.type: hosm, controller.kappa1: 440, controller.kappa2: 512, controller.beta1: 39, controller.beta2: 7.8}
    sweep:
      random: {count: 20, seed: 9, params: {vehicle.damping: {relative: 0.1}, vehicle.sprung_mass: {relative: 0.1}}}
    summary: true
    group_by: []
