# Fig. 7: q against the friction coefficient between the beads and the side walls of the Hele-Shaw cell,
# i.e. the front/back plates (plate_friction). Static and dynamic coefficients are set equal and changed
# together for both species. The paper does not give the drive of Fig. 7: the Fig. 2-4 parameters are used
# (horizontal, 15 Hz, 0.5 cm, kappa = 0, gates closed).
name: fig7_plate_friction
include: paper_common.yaml
gates: {left: {open_time: never}, right: {open_time: never}}
drive: {direction: horizontal, frequency: 15 Hz, amplitude: 0.5 cm}
solver: {duration: 30 s}      # to the plateau: q saturates after about 8 s at this drive
sweep:
  vary:
    plate_friction:
      keys: ["species[*].plate_friction.static", "species[*].plate_friction.dynamic"]
      values: [0, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0]
  seeds: 2
  average_from: 15 s         # the paper does not state its window: the plateau, as Fig. 2's second half
  early_window: [3 s, 6 s]   # the window of 6 s runs, before q saturates: shown beside, decides nothing
  # --quick is a smoke test of the pipeline, not evidence: the fast setting (dt 1e-5 s, cap 2e7 Pa)
  # keeps it under 10 minutes.
  quick:
    seeds: 1
    average_from: 0.5 s
    early_window: [0.25 s, 0.5 s]
    set: ["solver.dt=1e-5 s", "solver.stiffness_cap=2e7 Pa", "solver.duration=1 s"]
    vary:
      plate_friction:
        keys: ["species[*].plate_friction.static", "species[*].plate_friction.dynamic"]
        values: [0, 0.4, 1.0]
