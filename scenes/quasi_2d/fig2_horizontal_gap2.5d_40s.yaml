# The G = 2.5 d case of docs/QUASI_2D.md run twice as long: at 20 s its q is still rising, so its plateau
# is measured over [30 s, 40 s]. The runs are the 20 s runs extended (`sawtooth run --extend 20s`), which
# gives bit for bit the 40 s runs.
name: fig2_horizontal_gap2.5d
include: fig2_horizontal_gap2.5d.yaml
solver: {duration: 40 s}
sweep:
  seeds: 3
  average_from: 30 s
  render: false
