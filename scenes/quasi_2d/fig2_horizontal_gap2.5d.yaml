# The paper's Fig. 2 horizontal case (kappa = 0, 15 Hz, 0.5 cm, gates closed, 20 s) in a cell 2.5 bead
# diameters deep instead of 1.1: the quasi-2D study of docs/QUASI_2D.md. The bead count per unit gap is
# the paper's (500 beads at G = 6.6 mm), so the bed is as high: 500 x 2.5 / 1.1 = 1136 beads.
name: fig2_horizontal_gap2.5d
include: ../fig2_horizontal.yaml
container: {gap: 15 mm}
species:
  - {name: steel, count: 568}
  - {name: plastic, count: 568}
output: {movie: false}
sweep:
  seeds: 3
  average_from: 10 s         # the plateau window of Fig. 2, [10 s, 20 s]
  render: false
