# A layered (3D) cell: the quickstart's sawtooth with a gap of 5 bead diameters instead of 1.1, and the
# same number of beads per unit width of the bed (300 x 5 / 1.1 = 1360). The beads form layers across
# the gap, the plates act on them with the wall law, and the movie shows the box in perspective. A
# cell the paper does not have: it tests its quasi-2D assumption (docs/QUASI_2D.md).
name: layered_cell
include: quickstart.yaml

container:
  gap: 30 mm                 # 5 d: >= 2 d makes the cell layered (docs/SCENES.md, container.gap)

species:
  - {name: steel, count: 680}
  - {name: plastic, count: 680}

output:
  view: perspective          # 'side': the front view, beads far to near and darker with depth
