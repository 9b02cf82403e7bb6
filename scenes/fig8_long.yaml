# Fig. 8's continuous separation for long enough to be steady: the scene of fig8_continuous.yaml (gates
# closed for 30 s, then open, the inlet replacing every bead that leaves) run to 140 s, so that 110 s of
# open-gate flow pass, five residence times of the bed at its exit rate (about 22 s each). Every bead
# that leaves is in exits.csv with its origin (initial or inlet) and insertion time, so the exit streams
# of inlet-born beads alone, which the state before the gates opened cannot bias, show whether the
# separation is steady; `sawtooth exits` reduces them (docs/CONTINUOUS.md).
# The fast setting of the sensitivity study (dt = 1e-5 s, every pair's E' capped at 2e7 Pa; docs/TRADEOFF.md
# allows it with a cap of at most 1.2e8 Pa): 140 s at the production setting would cost about five times
# as much.
name: fig8_long
include: fig8_continuous.yaml
solver: {duration: 140 s, dt: 1e-5 s, stiffness_cap: 2e7 Pa}
output: {movie: false}
sweep:
  seeds: 3
  average_from: 60 s         # aggregate.csv's means over [60 s, 140 s], after the first residence time
  render: false
  quick:
    seeds: 1
    average_from: 1 s
    set: ["solver.duration=2.5 s", "gates.left.open_time=0.5 s", "gates.right.open_time=0.5 s"]
