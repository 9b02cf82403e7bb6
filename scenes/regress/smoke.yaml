# The paper's scenes at smoke size, for `sawtooth regress` (docs/REGRESS.md): after a change to the
# model or a scene, `sawtooth regress check scenes/regress/smoke.yaml --baseline scenes/regress/baseline`
# says what moved. Every case keeps the paper's materials, drive and cell shape but only 4 teeth
# (17.2 cm), 120 beads, the fast setting of `figures --quick` (dt = 1e-5 s with the stiffness capped
# at 2e7 Pa) and 0.2 s of settling plus 0.6 s of shaking, so the whole suite runs in about 15 s.
name: smoke
set:
  - "container.teeth=4"
  - "species.steel.count=60"
  - "species.plastic.count=60"
  - "solver.dt=1e-5 s"
  - "solver.stiffness_cap=2e7 Pa"
  - "solver.settle_time=0.2 s"
  - "solver.duration=0.6 s"
  - "output.width=384"
  - "output.height=216"
snapshots: [0, end]
tolerances:
  # The metric of `sawtooth compare`: 8 bad pixels, a channel difference of 48. One bead recoloured or
  # moved by a diameter (about 5 px at this size) leaves more than 8.
  image: {bad_pixels: 8, threshold: 48}
  # Largest absolute deviation, in the column's SI unit (q in percent). One build and one thread count
  # repeat a run bit for bit, so these only absorb what a user accepts as noise in a change: q by
  # 5 points (6 beads of 120 changing halves), dx_cm by a quarter bead diameter, the kinetic energy by
  # 1 mJ (about a tenth of the shaken bed's), and no bead lost or gained.
  series: {q: 5, dx_cm: 1.5e-3, kinetic_energy: 1e-3, n_beads: 0}
  state_hash: report
cases:
  # Figs. 2-4: kappa = 0, horizontal drive, gates closed.
  - {name: horizontal_kappa0, scene: ../fig2_horizontal.yaml}
  # Fig. 2: the same cell shaken vertically.
  - {name: vertical_kappa0, scene: ../fig2_vertical.yaml}
  # Fig. 5: symmetric teeth, kappa = 0.5, at the paper's 10 Hz and 1 cm.
  - name: horizontal_kappa05
    scene: ../fig5_kappa.yaml
    set: ["container.asymmetry=0.5"]
  # Fig. 8: the gates open at 0.2 s and the inlet refills the cell; exits are counted.
  - name: gates_inlet
    scene: ../fig8_continuous.yaml
    set: ["gates.left.open_time=0.2 s", "gates.right.open_time=0.2 s"]
    tolerances:
      series: {q: 5, dx_cm: 1.5e-3, kinetic_energy: 1e-3, n_beads: 0, exited_left_heavy: 0, exited_left_light: 0,
               exited_right_heavy: 0, exited_right_light: 0}
  # The planar model (no plate contacts, no motion across the gap) of the Fig. 2 scene.
  - name: planar_horizontal
    scene: ../fig2_horizontal.yaml
    set: ["model.dimension=planar"]
