# The sensitivity study (`sawtooth sensitivity`): how each claim of REPRODUCTION.md depends on the choices
# the paper leaves unstated. Every point is the figure runs the claims need, at scenes/paper_common.yaml
# with one parameter changed (then the crossed pairs), decided by the rules of scenes/claims.yaml. The report is
# docs/SENSITIVITY.md, with its twin docs/SENSITIVITY.json.
name: sensitivity

setting_note: >-
  The fast setting (velocity Verlet, dt = 1e-5 s, every pair's E' capped at 2e7 Pa, overlaps 4-5 % of d), at a
  fifth of the production setting's steps (dt = 2e-6 s, cap 1.2e9 Pa); docs/TRADEOFF.md allows dt = 1e-5 s
  only with a cap of at most 1.2e8 Pa, which 2e7 Pa is. Where a verdict differs from the baseline's, the study
  runs that point again at the production setting (confirm: below), so no change of verdict rests on the fast
  setting alone.

# Applied to every run of every point, before the point's own values.
setting:
  set: ["solver.dt=1e-5 s", "solver.stiffness_cap=2e7 Pa"]
  scenes:
    # Saturation needs runs that saturate: at 15 Hz t90 is 8.5 s (horizontal) and 12.7 s (vertical) in
    # REPRODUCTION.md. The rule asks whether t90 < 5 s; a run whose q has settled by 10 s has its plateau in
    # [15 s, 30 s], so 30 s runs decide the verdict both ways (a t90 beyond ~15 s is then a lower bound).
    fig2_horizontal: {seeds: 3, duration: 30 s, average_from: 15 s}
    fig2_vertical: {seeds: 3, duration: 30 s, average_from: 15 s}
    # The kappa trend is a slope over kappa <= 0.4 and the symmetric-teeth claim reads kappa = 0.5: three
    # values span the first (the figure's six cost twice as much), the fourth is the second.
    fig5_kappa: {seeds: 3, duration: 8 s, average_from: 4 s, vary: {container.asymmetry: [0, 0.2, 0.4, 0.5]}}
    # The plate-friction claim is the change of a least-squares line over mu in [0, 1]: four values.
    fig7_plate_friction:
      seeds: 3
      duration: 6 s
      average_from: 3 s
      vary: {plate_friction: {keys: ["species[*].plate_friction.static", "species[*].plate_friction.dynamic"], values: [0, 0.2, 0.6, 1.0]}}
    fig8_continuous: {seeds: 3, duration: 50 s, average_from: 35 s}

# --quick: a smoke test of the whole machinery in minutes; its verdicts are not evidence.
quick:
  set: ["solver.dt=1e-5 s", "solver.stiffness_cap=2e7 Pa", "solver.duration=0.5 s", "solver.settle_time=0.1 s",
        "gates.left.open_time=0.3 s", "gates.right.open_time=0.3 s"]
  scenes:
    fig2_horizontal: {seeds: 2, average_from: 0.25 s}
    fig2_vertical: {seeds: 2, average_from: 0.25 s}
    fig5_kappa: {seeds: 2, average_from: 0.25 s, vary: {container.asymmetry: [0, 0.5]}}
    fig7_plate_friction:
      seeds: 2
      average_from: 0.25 s
      vary: {plate_friction: {keys: ["species[*].plate_friction.static", "species[*].plate_friction.dynamic"], values: [0, 1.0]}}
    fig8_continuous: {seeds: 2, average_from: 0.3 s}

# Each claim (an id of scenes/claims.yaml, whose rule decides it) and the figures whose runs it reads.
# wall_friction is not here: it compares two points of this study (wall_friction = 0.1 and 0.6).
claims:
  saturation: [fig3, fig4]
  kappa_trend: [fig5, fig6]
  plate_friction: [fig7]
  dx_sign: [fig3]
  growth_same: [fig4]
  horizontal_above_vertical: [fig4]
  symmetric_teeth: [fig5, fig6]
  final_value_immediately: [fig8]
  steady_state: [fig8]

# One value of each parameter is paper_common's (no set:, or the baseline: value); it is the shared
# baseline point and is run once.
parameters:
  tangential:
    reason: >-
      Haff-Werner gamma_t = 2 g/s (paper) is far below the Coulomb limit for a 6 mm bead sliding at 0.5 m/s
      (1 mN against mu m g ~ 3 mN), 20 g/s reaches it and 200 g/s is Coulomb-limited in nearly every contact;
      Hertz-Mindlin is the elastic law the paper could equally have meant
    values:
      - {value: 2 g/s}
      - {value: 20 g/s, set: ["friction.tangential_damping=20 g/s"]}
      - {value: 200 g/s, set: ["friction.tangential_damping=200 g/s"]}
      - {value: mindlin, set: ["model.tangential=mindlin", "model.wall_tangential=mindlin"]}
  plate_friction:
    reason: >-
      The front/back plates' friction is unstated for Figs. 2-6 and 8 (Fig. 7 varies it): the same PMMA
      range, 0.1 to 0.6, around paper_common's 0.3-0.5
    keys: [species.steel.plate_friction.static, species.steel.plate_friction.dynamic,
           species.plastic.plate_friction.static, species.plastic.plate_friction.dynamic]
    baseline: paper_common
    values: [0.1, paper_common, 0.6]
  wall_friction:
    reason: >-
      Table 2 is empty: bead-PMMA friction on the sawtooth base and end walls spans ~0.1 (clean, polished)
      to ~0.6 (worn, dusty) for steel and polymer spheres; paper_common uses 0.3-0.5
    keys: [species.steel.wall_friction.static, species.steel.wall_friction.dynamic,
           species.plastic.wall_friction.static, species.plastic.wall_friction.dynamic]
    baseline: paper_common
    values: [0.1, paper_common, 0.6]
  bead_friction:
    reason: >-
      Table 2 is empty for bead-bead friction too: 0.1 (polished steel) to 0.6 (rough polymer) around
      paper_common's 0.3-0.4
    values:
      - {value: "0.1", set: ["friction.pair.steel-steel=0.1", "friction.pair.plastic-plastic=0.1", "friction.pair.steel-plastic=0.1"]}
      - {value: paper_common}
      - {value: "0.6", set: ["friction.pair.steel-steel=0.6", "friction.pair.plastic-plastic=0.6", "friction.pair.steel-plastic=0.6"]}
  rolling:
    reason: >-
      The paper has no rolling resistance, but beads rolling on the plates of a cell only slightly wider than d
      meet some; rolling friction 0.01-0.05 (in units of R) spans steel to soft polymer spheres, in the two
      usual models (constant torque, elastic-plastic spring-dashpot)
    values:
      - {value: none}
      - {value: cdt 0.01, set: ["model.rolling=cdt", "model.rolling_friction=0.01"]}
      - {value: cdt 0.05, set: ["model.rolling=cdt", "model.rolling_friction=0.05"]}
      - {value: epsd2 0.01, set: ["model.rolling=epsd2", "model.rolling_friction=0.01"]}
  restitution_mixing:
    reason: >-
      Table 1 gives e per species only; the steel-plastic e is unstated: geometric mean (paper_common), the
      arithmetic mean, or the smaller of the two
    keys: [friction.restitution_mixing]
    baseline: geometric
    values: [geometric, arithmetic, min]
  calibration_speed:
    reason: >-
      The speed at which Table 1's restitution holds is unstated; impacts in the shaken bed range from
      ~0.2 m/s (bed) to ~1.7 m/s (thrown beads); paper_common calibrates at 0.5 m/s
    keys: [model.calibration_speed]
    baseline: 0.5 m/s
    values: [0.2 m/s, 0.5 m/s, 1.5 m/s]
  bead_count:
    reason: >-
      "Roughly equal numbers" without a total: 400 beads fill the cell to about the upper gate edge, 600 to
      about 3 d above it (paper_common: 500, 1-2 d above)
    values:
      - {value: "400", set: ["species.steel.count=200", "species.plastic.count=200"]}
      - {value: "500"}
      - {value: "600", set: ["species.steel.count=300", "species.plastic.count=300"]}
  gap:
    reason: >-
      "Slightly larger than d": from 1.05 d (beads touch both plates often) to 1.3 d (room to tilt past each
      other, still a monolayer); paper_common 1.1 d
    keys: [container.gap]
    baseline: 6.6 mm
    values: [6.3 mm, 6.6 mm, 7.8 mm]
  cell_height:
    reason: >-
      Unstated: a lower lid caps the beads thrown up at 15 Hz, a higher one changes nothing if the bed never
      reaches it; 15 cm to 30 cm around paper_common's 20 cm
    keys: [container.height]
    baseline: 20 cm
    values: [15 cm, 20 cm, 30 cm]
  # The damping as printed and the other common reading (docs/MODEL.md §1.4): restitution sets the granular
  # temperature, so this is the unstated choice most likely to matter.
  damping:
    reason: >-
      Eq. (1)'s damping term is garbled in the paper: paper_calibrated (the baseline) calibrates it to Table 1's
      restitution at the calibration speed; paper_literal takes the printed coefficients as they stand
      (effective restitution 0.93-0.99, far above Table 1's), tsuji is the Hertz dashpot of Tsuji et al.
      calibrated to the same restitution at every speed
    keys: [model.damping]
    baseline: paper_calibrated
    values: [paper_calibrated, paper_literal, tsuji]
  kn_reading:
    reason: >-
      Eq. (1)'s stiffness reads either as Hertz's k_n = (4/3) E' sqrt(R_eff d) (the baseline) or, literally from
      the OCR copy, as (4/3) E' R_eff, 0.5-0.7 x softer (docs/MODEL.md §1.3)
    keys: [model.kn_reading]
    baseline: hertz
    values: [hertz, literal_ocr]
  # Fig. 8 only: the other reading of the gates' heights h1, h2 (docs/MODEL.md §1.1), and the gates open
  # from the start (the caption's "q starts from zero at the beginning").
  gate_heights:
    reason: >-
      h1 = 29 mm and h2 = 38 mm read as the lower and upper edges of both 9 mm openings (the baseline), or as
      the left gate's and the right gate's lower edges; it decides which beads reach each gate in Fig. 8
    figures: [fig8]
    cross: false
    values:
      - {value: edges of both}
      - {value: left 29 mm right 38 mm, set: ["gates.left.lower=29 mm", "gates.right.lower=38 mm"]}
  gates_open_from:
    reason: >-
      Fig. 8's caption says q starts from zero at the beginning, which reads as gates open from t = 0 rather
      than after about 30 s of separation with closed gates (the baseline, Sec. 3.4's text)
    figures: [fig8]
    cross: false
    values:
      - {value: 30 s}
      - {value: 0 s, set: ["gates.left.open_time=0 s", "gates.right.open_time=0 s"], quick: ["gates.left.open_time=0 s", "gates.right.open_time=0 s"]}
  # The drive of Figs. 5-7: Fig. 5's caption gives 10 Hz at 1 cm, Fig. 7's drive is not stated (its scene uses
  # Figs. 2-4's 15 Hz at 0.5 cm); each figure at both drives.
  figs5_7_drive:
    reason: >-
      The paper states the drive of Fig. 5 (10 Hz, 1 cm) but not of Fig. 7 (the scene uses Figs. 2-4's 15 Hz,
      0.5 cm); running both figures at both drives asks whether the kappa and plate-friction verdicts depend on it
    figures: [fig5, fig6, fig7]
    cross: false
    values:
      - {value: scenes}
      - {value: 15 Hz 0.5 cm, set: ["drive.frequency=15 Hz", "drive.amplitude=0.5 cm"]}
      - {value: 10 Hz 1 cm, set: ["drive.frequency=10 Hz", "drive.amplitude=1 cm"]}
    # The order in which Kondic's law treats a bead's simultaneous wall contacts (base and both plates, frequent
  # at a gap of 1.1 d): where it could matter, plate friction matters most, so Fig. 7.
  wall_contact_order:
    reason: >-
      Kondic's law treats a bead's several wall contacts one after another, each seeing the friction of those
      before it (docs/MODEL.md §1.7, item 5); a bead touching the base and both plates at once is frequent in a
      gap of 1.1 d, so the order is a choice of the method that Fig. 7's plate friction could reveal
    figures: [fig7]
    cross: false
    keys: [model.wall_contact_order]
    baseline: as_found
    values: [as_found, reversed]
  # A choice of how Figs. 5-7 were measured rather than of the model: the paper gives neither their run
  # length nor their averaging window. Its points run those figures only, and the automatic crosses, which
  # combine the model's choices, leave it out.
  window:
    reason: >-
      The run length and averaging window of Figs. 5-7 are unstated; the scenes' 8 s (from 4 s) and 6 s (from
      3 s) end before q saturates (t90 ~ 8 s at 15 Hz), while 30 s averaged from 15 s measures the plateau,
      as Fig. 2 does
    figures: [fig5, fig6, fig7]
    cross: false
    values:
      - {value: scenes}
      - {value: 30 s from 15 s, set: ["solver.duration=30 s", "sweep.average_from=15 s"],
         quick: ["solver.duration=1 s", "sweep.average_from=0.5 s"]}

# Crossed after the one-at-a-time pass: every pair of the two parameters that move the claims disagreeing at
# the baseline most (largest change of a claim's statistic in SE units; docs/SENSITIVITY.md "What moves each
# claim"), chosen by the study itself once that pass is complete. A crossed point runs only the figures of
# the claims that disagree at the baseline (the cross asks whether a pair makes them hold); the agreeing
# claims that read the same figures are measured there too. {auto: 3} crosses three (three pairs, about
# three times the runs).
cross: {auto: 2}

# Where a claim's verdict differs from the baseline's, that point (its claim's figures) and the baseline (the
# figures of every such claim) run again at the production setting: the figure scenes' own, scenes/paper_common.yaml's dt = 2e-6 s
# and cap 1.2e9 Pa (about 5x the steps), with the seeds, run lengths and windows above.
confirm: {set: []}
