# Shared by every scenes/fig*.yaml: the paper's setup (defaults.yaml: Table 1, Fig. 1) plus, stated once,
# every choice that the paper leaves open and the numerical settings of the figure runs. Each entry gives
# the reasoning of docs/MODEL.md (section numbers in brackets). Change a choice here and every figure
# follows; `sawtooth figures` reports the values it ran with in REPRODUCTION.md.
include: defaults.yaml

container:
  # Fig. 1: ten teeth, L = 4.3 cm, h = 1.4 cm (from defaults.yaml). kappa = 0 unless a figure varies it.
  asymmetry: 0.0
  # Not in the paper: the cell height only has to leave headroom above the bed and room for the inlet
  # (docs/MODEL.md §1.10).
  height: 20 cm
  # "Slightly larger than d": G = 1.1 d keeps a monolayer, G < 2 d always (docs/MODEL.md §1.10).
  gap: 6.6 mm
  wall:
    # Not in the paper for the simulation: PMMA like the experiment's plexiglass walls and floor
    # (docs/MODEL.md §1.5, §1.10); the wall restitution is each bead's own e.
    youngs: 3.2 GPa
    poisson: 0.35
    restitution: bead

gates:
  # Fig. 1 gives h1 = 29 mm, h2 = 38 mm, d1 = d2 = 9 mm. Read as the lower and upper edge of a 9 mm opening
  # (38 - 29 = 9 = d1), the right gate the mirror of the left (docs/MODEL.md §1.1).
  left: {lower: 29 mm, opening: 9 mm}
  right: {lower: 29 mm, opening: 9 mm}

species:
  # "Roughly equal" numbers: 250 + 250, the monolayer estimate of docs/MODEL.md §1.10 (~460 beads fill the
  # cell 1-2 d above the upper gate edge).
  # Table 2 is empty: bead-PMMA friction steel mu_s 0.40 / mu_d 0.30, plastic 0.50 / 0.40, the same on the
  # base and end walls (wall_friction) and on the front/back plates (plate_friction, varied in Fig. 7)
  # (docs/MODEL.md §1.10, handbook ranges for steel and polymers on PMMA).
  - {name: steel, count: 250, wall_friction: {static: 0.40, dynamic: 0.30}, plate_friction: {static: 0.40, dynamic: 0.30}}
  - {name: plastic, count: 250, wall_friction: {static: 0.50, dynamic: 0.40}, plate_friction: {static: 0.50, dynamic: 0.40}}

friction:
  # Bead-bead mu_d (Table 2 empty): ss 0.30, pp 0.40, sp 0.30 (docs/MODEL.md §1.10); gamma_t = 2 g/s (§1.6).
  tangential_damping: 2 g/s
  pair: {steel-steel: 0.30, plastic-plastic: 0.40, steel-plastic: 0.30}
  # e_sp = sqrt(e_s e_p) = 0.7804 (docs/MODEL.md §1.5).
  restitution_mixing: geometric

model:
  # Eq. (1) with the k_n of reading C (exactly Hertz, docs/MODEL.md §1.3), gamma_n calibrated so that the
  # effective restitution at 0.5 m/s equals Table 1's e (§1.4), no attractive normal force (§1.4).
  kn_reading: hertz
  damping: paper_calibrated
  calibration_speed: 0.5 m/s
  clamp_attractive: true

solver:
  # DOCUMENTED DEVIATION (docs/MODEL.md §2.4, §2.6): the paper's dt = 1e-5 s gives ~1.6 steps per steel-steel
  # collision at the real moduli and creates energy (docs/TRADEOFF.md). The figure runs use a setting the
  # accuracy study accepts for slab scenes: velocity Verlet, every pair's E' capped at 1.2e9 Pa, dt = 2e-6 s
  # (>= 21 steps per collision at the 1.71 m/s impact speed; the study's dt for 20 steps is 2.15e-6 s,
  # rounded down). Study score 0.93: restitution within 0.0014 of the converged value, peak overlap
  # 0.93 % of d; steel-steel contacts last ~6x longer than at the real modulus ((E'/E'_cap)^(2/5)). The fast
  # setting (verlet, dt = 1e-5 s, cap 2e7 Pa, overlaps 4-5 % of d) can be set here to compare: docs/REPRODUCING.md
  # ("Sensitivity to the numerical setting") gives both settings' results.
  integrator: verlet
  dt: 2e-6 s
  stiffness_cap: 1.2e9 Pa
  settle_time: 0.3 s
  threads: 1                 # one core per run; parallelism comes from running seeds side by side

output:
  sample_interval: 0.01 s
  exit_window: 2 s
  snapshots: [0, end]
  width: 1280
  height: 720
  fps: auto                  # 8 frames per drive period, played at 30 frames per second (docs/figures.md)
