# Fig. 2(c), Figs. 3 and 4 (vertical curves): vertical shaking, f = 15 Hz, x0 = 0.5 cm, kappa = 0,
# gates closed ("in all simulations in this section, gates are closed"). Fig. 2(a) is the t = 0 snapshot
# (settled, before the drive starts) of the horizontal run; fig2c.mp4 is the movie of seed 1 here.
name: fig2_vertical
include: paper_common.yaml
container: {asymmetry: 0.0}
gates: {left: {open_time: never}, right: {open_time: never}}
drive: {direction: vertical, frequency: 15 Hz, amplitude: 0.5 cm}
solver: {duration: 40 s}     # Fig. 3 saturates "after a few seconds"; the horizontal q does by 15 s, the vertical still rises at 40 s
output: {movie: true}
sweep:
  seeds: 3                   # spread over repetitions for the horizontal-vs-vertical claims
  average_from: 20 s         # [20 s, 40 s]: the horizontal plateau; a lower bound of the vertical level
  early_window: [10 s, 20 s] # the window of 20 s runs: shown beside, decides nothing
  render: true               # snapshots for Fig. 2 and the movie fig2b.mp4
  # --quick is a smoke test of the pipeline, not evidence: the fast setting (dt 1e-5 s, cap 2e7 Pa)
  # keeps it under 10 minutes.
  quick: {seeds: 1, average_from: 1 s, early_window: [0.5 s, 1 s], set: ["solver.dt=1e-5 s", "solver.stiffness_cap=2e7 Pa", "solver.duration=2 s"]}
