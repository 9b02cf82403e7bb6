# Figs. 5 and 6: the asymmetry kappa = W/L = 0, 0.1, ..., 0.5 under horizontal shaking at 10 Hz, 1 cm
# (Fig. 5 caption), gates closed. Fig. 5 shows the final snapshot of seed 1 per kappa; Fig. 6(a) <q>_t
# against kappa with mean +- std over seeds, Fig. 6(b) q(t) per kappa.
name: fig5_kappa
include: paper_common.yaml
gates: {left: {open_time: never}, right: {open_time: never}}
drive: {direction: horizontal, frequency: 10 Hz, amplitude: 1 cm}
solver: {duration: 30 s}      # to the plateau: q saturates after about 8 s at these drives
output: {movie: false}       # snapshots only
sweep:
  vary:
    container.asymmetry: [0, 0.1, 0.2, 0.3, 0.4, 0.5]
  seeds: 3
  average_from: 15 s         # the paper does not state its window: the plateau, as Fig. 2's second half
  early_window: [4 s, 8 s]   # the window of 8 s runs, before q saturates: shown beside, decides nothing
  render: true
  # --quick is a smoke test of the pipeline, not evidence: the fast setting (dt 1e-5 s, cap 2e7 Pa)
  # keeps it under 10 minutes.
  quick: {seeds: 1, average_from: 0.5 s, early_window: [0.25 s, 0.5 s], set: ["solver.dt=1e-5 s", "solver.stiffness_cap=2e7 Pa", "solver.duration=1 s"]}
