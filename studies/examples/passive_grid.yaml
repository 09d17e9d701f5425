# Grid sweep of sprung mass and damping on the passive car, class B, 3 road
# realisations per point, with a summary table (mean and 95 % CI).
raisc: study
name: passive_grid
seed: 11
base:
  road: {type: iso, class: B}
  simulation: {duration: 10}
  controller: {type: passive}
profiles:
  quick:
    base: {simulation: {duration: 2, settle_time: 0.5}}
    stages: {grid: {sweep: {replicates: 1}}}
stages:
  - name: grid
    kind: simulate
    sweep:
      grid:
        vehicle.sprung_mass: [300, 342.5, 400]
        vehicle.damping: [700, 1000, 1500, 2000]
      replicates: 3
    summary: true
