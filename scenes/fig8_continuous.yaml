# Fig. 8: continuous separation. Horizontal shaking at 5.7 Hz, 1 cm, kappa = 0 (the experiment's drive),
# gates closed for the first 30 s ("about 30 seconds"), then open; the inlet at the top centre inserts one
# randomly mixed bead (p = 1/2 each species) per exiting bead, so N stays constant (docs/MODEL.md §1.10).
# q of the exit flows (q_exit: all beads that left so far; q_exit_window: those of the last 2 s) with
# error bars = standard deviation over 5 repetitions (seeds), as the paper's 5 cycles.
name: fig8_continuous
include: paper_common.yaml
gates:
  left: {open_time: 30 s}
  right: {open_time: 30 s}
inlet: {enabled: true}
drive: {direction: horizontal, frequency: 5.7 Hz, amplitude: 1 cm}
solver: {duration: 50 s}     # 30 s closed + 20 s of exit flow (the 2-hour budget)
output: {movie: true, fps: 10}   # 10 frames per simulated second: five 50 s movies would cost more than a figure
sweep:
  seeds: 5
  average_from: 35 s         # q and the exit rate are judged over [35 s, 50 s], after the opening transient
  render: true               # fig8.mp4 is seed 1's movie
  # --quick is a smoke test of the pipeline, not evidence: the fast setting (dt 1e-5 s, cap 2e7 Pa)
  # keeps it under 10 minutes.
  quick:
    seeds: 2
    average_from: 1 s
    set: ["solver.dt=1e-5 s", "solver.stiffness_cap=2e7 Pa", "solver.duration=2.5 s", "gates.left.open_time=1 s", "gates.right.open_time=1 s"]
