# The trade-off study's observables (docs/TRADEOFF.md, `sawtooth tradeoff observables`): Fig. 8's
# continuous separation long enough to be steady (fig8_long.yaml: gates open at 30 s, the inlet replacing
# every bead that leaves, 140 s), its exit rate and the q of what left, averaged over [60 s, 140 s]. The
# numerical setting is the study's (set on the command line). The scene keeps fig8_long's name: it is that
# scene, so fig8_long's committed records (docs/continuous/fig8_long/) are this study's runs at the fast
# setting, which the sweep's scene comparison confirms before it counts them.
name: fig8_long
include: ../fig8_long.yaml
output: {movie: false}
sweep:
  seeds: 3
  average_from: 60 s
  render: false
  quick:
    seeds: 1
    average_from: 1 s
    set: ["solver.duration=2.5 s", "gates.left.open_time=0.5 s", "gates.right.open_time=0.5 s"]
