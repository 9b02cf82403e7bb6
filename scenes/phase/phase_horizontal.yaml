# The segregation phase diagram of this cell (docs/PHASE.md), horizontal drive: Figs. 2-4's scene (kappa = 0,
# gates closed, 500 beads) over a 6 x 6 grid of drive frequency and amplitude, Gamma = A (2 pi f)^2 / g from
# 0.06 to 9. The grid holds the paper's 15 Hz at 0.5 cm (Figs. 2-4) and 10 Hz at 1 cm (Fig. 5).
# The fast setting of the sensitivity study (dt = 1e-5 s, every pair's E' capped at 2e7 Pa; docs/TRADEOFF.md
# allows it with a cap of at most 1.2e8 Pa), 30 s runs averaged from 15 s, as the sensitivity study measures
# the plateau of Figs. 2-4 (t90 at the paper's drive: 8.5 s horizontal, 12.7 s vertical at this setting).
name: phase_horizontal
include: ../fig2_horizontal.yaml
solver: {duration: 30 s, dt: 1e-5 s, stiffness_cap: 2e7 Pa}
output: {movie: false}
sweep:
  vary:
    drive.frequency: [4 Hz, 6 Hz, 8 Hz, 10 Hz, 12.5 Hz, 15 Hz]
    drive.amplitude: [0.1 cm, 0.25 cm, 0.4 cm, 0.5 cm, 0.75 cm, 1 cm]
  seeds: 3
  average_from: 15 s
  render: false
  quick: {seeds: 1, average_from: 0.2 s, set: ["solver.duration=0.4 s", "solver.settle_time=0.1 s"],
          vary: {drive.frequency: [6 Hz, 15 Hz], drive.amplitude: [0.25 cm, 1 cm]}}
