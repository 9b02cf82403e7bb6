# A 3D separator of 10^5 beads, the scale-out case of docs/SCALE_OUT.md: the paper's sawtooth (kappa = 0,
# L = 43 mm, h = 14 mm) over 50 teeth (2.15 m), a gap of 20 bead diameters (12 cm), the paper's steel and
# plastic beads, half each, the Fig. 8 drive and gates (15 Hz / 5 mm horizontal, open at 5 s) with the
# inlet putting back every bead that leaves. A scene for one machine's hours or a cluster's: `check`
# estimates it, `export liggghts --slurm` writes its job.
name: separator_3d
include: paper_common.yaml

container:
  teeth: 50
  gap: 120 mm                # 20 d: a layered cell (docs/SCENES.md, container.gap)
  height: 0.20 m

species:
  - {name: steel, count: 50000}
  - {name: plastic, count: 50000}

gates:
  left: {open_time: 5 s}
  right: {open_time: 5 s}

inlet: {enabled: true}

drive: {direction: horizontal, frequency: 15 Hz, amplitude: 5 mm}

solver:
  # The fast setting of docs/TRADEOFF.md (E' capped at 2e7 Pa, 21 steps per shortest collision): what a
  # scene this size can afford on one machine; the export keeps it, so both codes run the same contacts.
  integrator: verlet
  dt: 1e-5 s
  stiffness_cap: 2e7 Pa
  duration: 20 s
  threads: 2

output:
  snapshots: [0, end]
  movie: false
  view: perspective
