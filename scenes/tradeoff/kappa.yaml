# The trade-off study's observables (docs/TRADEOFF.md, `sawtooth tradeoff observables`): one asymmetric
# point of Figs. 5-6, kappa = 0.3 under Fig. 5's horizontal drive (10 Hz, 1 cm, gates closed, 500 beads),
# 20 s averaged from 10 s. The numerical setting is the study's (set on the command line).
name: tradeoff_kappa
include: ../fig5_kappa.yaml
container: {asymmetry: 0.3}
solver: {duration: 20 s}
output: {movie: false}
sweep:
  seeds: 3
  average_from: 10 s
  render: false
  quick: {seeds: 1, average_from: 0.2 s, set: ["solver.duration=0.4 s", "solver.settle_time=0.1 s"]}
