# The trade-off study's observables (docs/TRADEOFF.md, `sawtooth tradeoff observables`): Figs. 2-4's
# horizontal drive (15 Hz, 0.5 cm, kappa = 0, gates closed, 500 beads) run to its plateau, 30 s averaged
# from 15 s as the sensitivity study measures it (t90 = 8-9 s at every setting measured). The numerical
# setting (integrator, dt, E' cap) is the study's: it sets them on the command line, one records folder
# per setting.
name: tradeoff_horizontal
include: ../fig2_horizontal.yaml
solver: {duration: 30 s}
output: {movie: false}
sweep:
  seeds: 3
  average_from: 15 s
  render: false
  quick: {seeds: 1, average_from: 0.2 s, set: ["solver.duration=0.4 s", "solver.settle_time=0.1 s"]}
