# The scene `sawtooth validate liggghts` runs in both Sawtooth and LIGGGHTS: the paper's cell and beads
# (paper_common.yaml) with the laws both codes have, so that every difference between the two runs is a
# difference of implementation, not of physics. The command derives its cases from this file with --set
# (drive direction, asymmetry, seed, duration, the initial state) and states them in its report.
name: validation_matched
include: ../paper_common.yaml
container:
  asymmetry: 0.0
  # One Poisson ratio for every body: LIGGGHTS forms the tangential stiffness G* from per-type moduli,
  # Sawtooth caps each contact's G* in the ratio of its E'; with one nu both give the same G*/E* for every
  # contact (docs/VALIDATION.md, "Matched physics").
  wall: {poisson: 0.30}
gates: {left: {open_time: never}, right: {open_time: never}}
species:
  - {name: steel, count: 250, poisson: 0.30, wall_friction: {static: 0.40, dynamic: 0.30}, plate_friction: {static: 0.40, dynamic: 0.30}}
  - {name: plastic, count: 250, poisson: 0.30, wall_friction: {static: 0.50, dynamic: 0.40}, plate_friction: {static: 0.50, dynamic: 0.40}}
drive: {direction: horizontal, frequency: 15 Hz, amplitude: 0.5 cm}
model:
  tangential: mindlin
  wall_tangential: mindlin
  damping: liggghts
  rolling: cdt
  rolling_friction: 0.02
solver:
  # Softened contacts, the same in both codes: every contact's E* is 2e7 Pa (the cap is below every real
  # E*, so LIGGGHTS' per-type moduli reproduce it exactly), which allows the paper's dt = 1e-5 s with
  # >= 21 steps per collision at 1.71 m/s (`sawtooth check`). A matched comparison needs the same modulus in both codes, not
  # steel's; this is the fast setting of docs/TRADEOFF.md, whose q(t) agrees with the stiff setting within
  # the spread over seeds (docs/REPRODUCING.md).
  integrator: verlet
  dt: 1e-5 s
  stiffness_cap: 2e7 Pa
  settle_time: 0.3 s
  threads: 1                 # each study run on one core; the speed comparison sets 1 and 2
  duration: 20 s
output:
  sample_interval: 0.05 s    # LIGGGHTS writes one dump per sample: 400 dumps of 500 beads in 20 s
  snapshots: [end]
  movie: false
