# The paper's horizontal-shaking scene (Fig. 2) with the laws the rest of the DEM field uses: Hertz-Mindlin
# with a tangential spring between beads and at the walls, LIGGGHTS' Hertz damping, constant-torque rolling
# resistance (docs/MODEL.md §1.11). Compare its q(t) with fig2_horizontal.yaml, the paper's laws.
name: mindlin_horizontal
include: paper_common.yaml
container: {asymmetry: 0.0}
gates: {left: {open_time: never}, right: {open_time: never}}
drive: {direction: horizontal, frequency: 15 Hz, amplitude: 0.5 cm}
model: {tangential: mindlin, wall_tangential: mindlin, damping: liggghts, rolling: cdt, rolling_friction: 0.02}
solver: {duration: 20 s}
