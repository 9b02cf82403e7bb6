name: first_scene              # the output folder: outputs/first_scene/
include: defaults.yaml         # every key not given here: the paper's value (docs/SCENES.md)
container:
  teeth: 4                     # four sawtooth teeth of 4.3 cm: a 17.2 cm base
  height: 10 cm                # room above the bed for the beads to bounce
gates: {left: {open_time: never}, right: {open_time: never}}   # closed end walls
species:                       # named like a material of defaults.yaml: its density, moduli, colour
  - {name: steel, count: 100}
  - {name: plastic, count: 100}
drive: {direction: horizontal, frequency: 15 Hz, amplitude: 5 mm}
solver:                        # a softened, fast setting (docs/TRADEOFF.md)
  integrator: verlet
  dt: 2e-6 s
  stiffness_cap: 1.2e9 Pa
  duration: 2 s                # simulated seconds of shaking, after 0.3 s of settling
