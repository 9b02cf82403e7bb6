# Every scene key with the paper's value, or where the paper is silent the reading of
# docs/MODEL.md §1.10. These equal paperDefaultScene() in sim/scene.cpp (tests check it), so a
# scene may `include: defaults.yaml` to make its starting point explicit. Units: a plain number is SI;
# "6 mm", "15 Hz", "7.714 g/cm3", "2 g/s", "216 GPa", "9.81 m/s2" are also accepted.
name: defaults

container:
  teeth: 10                  # Fig. 1: ten teeth, base length 10 L = 43 cm
  period: 4.3 cm             # L (Fig. 1, docs/MODEL.md §1.1)
  tooth_height: 1.4 cm       # h (Fig. 1)
  asymmetry: 0.0             # kappa = W/L in [0, 0.5]; 0 = right-triangle teeth (Figs. 2-4)
  orientation: steep_right   # Sec. 3.1: teeth inclined on the left, vertical on the right; sets the drift (docs/MODEL.md §1.1)
  height: 20 cm              # not in the paper: headroom above the bed (docs/MODEL.md §1.10)
  gap: 6.6 mm                # "slightly larger than d": G = 1.1 d keeps a monolayer (docs/MODEL.md §1.10)
  wall:
    youngs: 3.2 GPa          # not in the paper: PMMA, as the experiment's plexiglass (docs/MODEL.md §1.5); or 'rigid'
    poisson: 0.35            # PMMA, handbook range 0.35-0.40 (docs/MODEL.md §1.5)
    restitution: bead        # not in the paper: each bead's own e (docs/MODEL.md §1.5); or a number in (0, 1]

gates:                       # h1/h2 = 29/38 mm read as lower/upper edge of a 9 mm opening (docs/MODEL.md §1.1)
  left:
    lower: 29 mm             # h1, above the lowest point of the base
    opening: 9 mm            # d1 = 1.5 d: one bead at a time
    open_time: 30 s          # "~30 s" with the gates closed (text); 'never' keeps the wall closed
  right:
    lower: 29 mm             # the right gate read as the mirror of the left (docs/MODEL.md §1.1)
    opening: 9 mm            # d2 = d1
    open_time: 30 s

inlet:                       # "flow rate equal to exiting rate": one new bead per exiting bead (docs/MODEL.md §1.10)
  enabled: false             # off until the gates open and beads exit
  x: middle                  # top centre; or a length from the left wall
  y: auto                    # height - 2 d; or a length
  jitter: 6 mm               # uniform +-d on x (docs/MODEL.md §1.10)
  speed: 0 m/s               # released at rest

initial_state:                # where the beads start: empty file = the seeded random lattice of species[].count
  file: ""                   # particles_*.csv of a run, or a LAMMPS/LIGGGHTS data file (atom_style sphere/granular)
  file_hash: ""              # empty: any file; the resolved scene writes the file's hash, which the file must then match
  format: auto               # auto (by extension) | csv | lammps_data
  skip_settling: false       # true: start shaking at t = 0 without settling
  types: []                  # LAMMPS atom type k -> species name types[k-1]
  max_overlap: 0.05          # largest bead-bead or bead-wall overlap accepted in the file [d]
  checkpoint: ""             # a run folder to restart from (its beads, time, contacts, RNG) under this scene's settings

species:                     # Table 1; 500 beads in all, the monolayer estimate of docs/MODEL.md §1.10
  - name: steel              # heavy species
    diameter: 6 mm           # Table 1 masses give R = 3 mm (docs/MODEL.md §1.2)
    density: 7714 kg/m3      # 0.872 g per bead (Table 1)
    youngs: 216 GPa          # Table 1
    poisson: 0.276           # Table 1
    restitution: 0.70        # Table 1
    colour: [0.13, 0.70, 0.20]  # green, as the heavy beads in the paper's figures
    count: 250               # "roughly equal" numbers (docs/MODEL.md §1.10)
    wall_friction: {static: 0.40, dynamic: 0.30}   # Table 2 is empty: steel on PMMA (docs/MODEL.md §1.10)
    plate_friction: {static: 0.40, dynamic: 0.30}  # the plates are the same PMMA (Fig. 7 varies these)
  - name: plastic            # light species
    diameter: 6 mm
    density: 822 kg/m3       # 0.093 g per bead (Table 1)
    youngs: 2.0 GPa          # Table 1
    poisson: 0.24            # Table 1
    restitution: 0.87        # Table 1
    colour: [0.85, 0.12, 0.10]  # red
    count: 250
    wall_friction: {static: 0.50, dynamic: 0.40}   # plastic on PMMA (docs/MODEL.md §1.10)
    plate_friction: {static: 0.50, dynamic: 0.40}

friction:
  tangential_damping: 2 g/s  # gamma_t of eq. (2), a mass per time (docs/MODEL.md §1.6)
  pair:                      # bead-bead mu_d (Table 2 is empty; docs/MODEL.md §1.10); an unlisted pair gets 0.3
    steel-steel: 0.30
    plastic-plastic: 0.40
    steel-plastic: 0.30
  restitution_mixing: geometric  # e_sp = sqrt(e_s e_p) = 0.7804, LAMMPS's rule (docs/MODEL.md §1.5)

drive:
  direction: horizontal      # Figs. 2-4
  frequency: 15 Hz           # f; omega = 2 pi f (docs/MODEL.md §1.8)
  amplitude: 5 mm            # x0, half the peak-to-peak motion: Gamma = 4.53

model:
  dimension: slab            # 3D beads between the plates; 'planar' drops the plate contacts
  normal: hertz              # eq. (1); 'hooke' is LIGGGHTS' linear spring-dashpot (docs/MODEL.md §1.11)
  damping: paper_calibrated  # eq. (1) with gamma_n set so that e_eff(calibration_speed) = e (docs/MODEL.md §1.4)
  kn_reading: hertz          # reading C of the garbled k_n: eq. (1) is exactly Hertz (docs/MODEL.md §1.3)
  calibration_speed: 0.5 m/s # v_ref for paper_calibrated, a typical impact speed (docs/MODEL.md §1.4)
  clamp_attractive: true     # F_n >= 0 (docs/MODEL.md §1.4)
  gravity: 9.81 m/s2
  tangential: haff_werner    # bead-bead friction: the paper's eq. (2); 'mindlin': Hertz-Mindlin spring with history
  wall_tangential: kondic    # walls, lid and plates: Kondic's law; 'mindlin': the same spring as between beads
  wall_contact_order: as_found  # Kondic: a bead's wall contacts base first, plates last; 'reversed' (docs/MODEL.md §1.7)
  rolling: none              # rolling resistance: none, 'cdt' (constant torque) or 'epsd2' (spring-dashpot)
  rolling_friction: 0        # mu_r of the rolling law (dimensionless)

solver:
  integrator: gear5          # the paper's Gear predictor-corrector (docs/MODEL.md §2.1)
  dt: 1e-6 s                 # 20 steps per steel-steel contact with the real moduli (docs/MODEL.md §2.6)
  duration: 5 s              # simulated time after settling
  settle_time: 0.3 s         # settling under gravity before t = 0, drive off
  seed: 1
  threads: 1
  stiffness_cap: none        # real moduli; docs/MODEL.md §2.6 suggests 6.6e9 Pa with dt = 1e-6 s
  allow_unresolved: false    # refuse to run below 5 steps per collision (docs/MODEL.md §2.3)
  impact_speed: auto         # estimated from the drive: 2 x0 omega + sqrt(2 g h) (docs/MODEL.md §2.6)
  max_overlap_abort: 0.1     # stop when an overlap exceeds 10 % of d (docs/MODEL.md §2.5)

output:
  dir: ""                    # empty: outputs/<name>
  sample_interval: 0.01 s    # one series.csv row per 10 ms
  exit_window: 2 s           # sliding window for q from exit counts and the exit rates (docs/MODEL.md §1.9)
  mixing_cell: 4             # Lacey's cells for lacey_m: 4 mean bead diameters a side (docs/OBSERVABLES.md)
  checkpoint_interval: 60 s  # wall-clock time between checkpoints (checkpoint.bin); 0: only at a stop and the end
  snapshots: [0, end]        # particle dumps and PNGs at these times ('end' = solver.duration), or "every 0.5 s"
  render: true
  movie: true
  width: 1280
  height: 720
  fps: auto                  # movie frames per simulated second; auto: 8 per drive period, at least 30 Hz
  slow_motion: auto          # movie seconds per simulated second; auto: played at 30 frames per second
  quality: 23                # H.264 CRF
  frame: lab                 # 'lab': the container visibly shakes; 'container': it stands still
  view: side                 # 'side': the front view; 'perspective': the box from above and to the left
  q_inset: true              # the q(t) plot in a corner of the movie
  inset: {corner: top_left, size: 0.25}  # its corner and width (fraction of the frame width), kept clear of the cell
  legend: true               # species colour key in the captions
  scale_bar: true            # a length bar in the captions
  background: [1, 1, 1]
  wall_colour: [0.55, 0.55, 0.6]
  trajectory:                # per-bead frames for ParaView (vtk) and OVITO/LAMMPS (lammps_dump)
    every: 0.01 s            # frame interval from t = 0 (none while settling)
    formats: []              # none by default; e.g. [vtk, lammps_dump]
    compress: true           # zlib-compressed VTK binary data (docs/TRAJECTORIES.md)
  fields:                    # coarse-grained fields, per frame and time-averaged (docs/OBSERVABLES.md)
    every: 0 s               # frame interval from t = 0; 0: no fields (the default), e.g. 0.05 s
    cell: 1 d                # grid spacing in mean bead diameters
    width: 0.5 d             # standard deviation of the Gaussian kernel (cut at 3 widths)
    average: [0 s, end]      # window of the time average (fields_mean.vti / .csv)
    quantities: [packing_fraction, concentration, velocity, granular_temperature, stress]
