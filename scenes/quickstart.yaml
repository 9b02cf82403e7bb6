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
  # A setting the accuracy study accepts for slab scenes (docs/TRADEOFF.md, score 0.93): Verlet at 20 steps
  # per shortest collision with every contact's E' capped at 1.2e9 Pa. DOCUMENTED DEVIATION from the real moduli (steel-steel
  # is softened 97x): restitution stays exact (calibrated damping) and overlaps stay below 1 % of d,
  # while contacts last longer. The paper's dt = 1e-5 s with the real moduli creates energy (§2.4).
  integrator: verlet
  dt: 2e-6 s
  stiffness_cap: 1.2e9 Pa
  duration: 4 s
  settle_time: 0.3 s

output:
  snapshots: [0, end]
  fps: auto                  # 8 frames per drive period, played at 30 frames per second (docs/figures.md)
