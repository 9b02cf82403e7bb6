# The trade-off study's observables (docs/TRADEOFF.md, `sawtooth tradeoff observables`): Figs. 2-4's
# vertical drive (15 Hz, 0.5 cm, kappa = 0, gates closed, 500 beads) run to its plateau. The vertical bed
# separates more slowly than the horizontal one (q still rises at 20 s at the production setting), so
# 40 s averaged from 25 s. The numerical setting is the study's (set on the command line).
name: tradeoff_vertical
include: ../fig2_vertical.yaml
solver: {duration: 40 s}
output: {movie: false}
sweep:
  seeds: 3
  average_from: 25 s
  render: false
  quick: {seeds: 1, average_from: 0.2 s, set: ["solver.duration=0.4 s", "solver.settle_time=0.1 s"]}
