# The paper's experiment (§4), as Sawtooth's prediction for it: 3 mm steel and plastic beads of Table 1's
# densities (7.714 and 0.822 g/cm^3), kappa = 0, horizontal shaking of 1 cm at 5.7 Hz, plexiglass (PMMA)
# floor and side walls (paper_common's wall), the cell of the simulations ("the experimental setup is the
# same as the setup used for the simulation"). Not in the paper: the bead count, the gap and when the
# gates open, stated here.
name: experiment_3mm
include: fig8_continuous.yaml
container:
  # "Slightly larger than the grains diameter": 1.1 d, as the figure scenes.
  gap: 3.3 mm
gates:
  # The experiment starts from a random mixture with the gates open ("q starts from zero at the beginning").
  left: {open_time: 0 s}
  right: {open_time: 0 s}
inlet: {jitter: 3 mm}
species:
  # The bed of the figure scenes (500 beads of 6 mm, 1-2 d above the upper gate edge) in 3 mm beads: four
  # times as many for the same area, half of each species. Frictions as paper_common.
  - {name: steel, diameter: 3 mm, count: 1000, wall_friction: {static: 0.40, dynamic: 0.30}, plate_friction: {static: 0.40, dynamic: 0.30}}
  - {name: plastic, diameter: 3 mm, count: 1000, wall_friction: {static: 0.50, dynamic: 0.40}, plate_friction: {static: 0.50, dynamic: 0.40}}
solver: {duration: 50 s}
output: {movie: false}
sweep:
  seeds: 3
  average_from: 10 s
  render: false
