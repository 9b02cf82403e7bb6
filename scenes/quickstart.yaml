# A small, fast scene that shows the separation starting: 300 beads in a 6-tooth cell, 4 s of
# horizontal shaking at the paper's 15 Hz / 5 mm. Runs in minutes rather than hours.
name: quickstart
include: defaults.yaml       # everything not said here is the paper default

container:
  teeth: 6                   # same L and h as the paper, fewer teeth: base 25.8 cm
  height: 12 cm              # the bed is ~4 cm deep; 12 cm leaves room to bounce

gates:                       # closed walls: watch the segregation, not the exit flow
  left: {open_time: never}
  right: {open_time: never}

species:                     # materials come from defaults.yaml (entries named like it inherit it)
  - {name: steel, count: 150}
  - {name: plastic, count: 150}

drive: {direction: horizontal, frequency: 15 Hz, amplitude: 5 mm}

solver:
  integrator: verlet
  dt: 1e-5 s                 # the paper's step
  # DOCUMENTED DEVIATION: the real moduli need dt ~ 1e-6 s. Capping every pair's E' at 2e7 Pa gives
  # ~20 steps per collision at dt = 1e-5 s (physics.md §2.6), at the price of overlaps of several per
  # cent of d. Restitution is unchanged (calibrated damping); contact times and static overlaps are not.
  stiffness_cap: 2e7 Pa
  duration: 4 s
  settle_time: 0.3 s

output:
  snapshots: [0, end]
  fps: 30
