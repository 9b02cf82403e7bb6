# The claims of the paper "Segregation of a binary granular mixture in a vibrating sawtooth base
# container", each with the paper's words, the figures and scenes that measure it, the statistic and the
# rule that decides it. `sawtooth figures` (REPRODUCTION.md) and `sawtooth sensitivity` (docs/SENSITIVITY.md)
# read their claims from here, by id. docs/CLAIMS.md explains the rules.
#
# Every rule compares a confidence interval over seeds (Student's t; app/report/statistics.h) with the
# region the claim's words allow: agrees when the interval lies inside the region, disagrees when it lies
# wholly outside, inconclusive when it straddles a bound. The margins below turn the paper's words into
# numbers; they were fixed before the records were evaluated under them, and are not tuned to the results.
#
# q and <q>_t are in per cent (paper eq. 4), so differences of q are in percentage points.

# earlier: the verdict each claim had in the report composed before this file existed, under the rule
# that report wrote in code, so that the report can say which rule changed a verdict.
earlier_report: "REPRODUCTION.md of commit cc805dd (43 runs of commit 54afcb8)"

claims:
  saturation:
    quote: "Δx_cm starts to grow relatively fast with time and after a few seconds the separation becomes complete."
    section: "3.1"
    figures: [fig3, fig4]
    scenes: [fig2_horizontal, fig2_vertical]
    statistic: >-
      t90 per seed: the first time the 0.5 s running mean of q reaches q(t < 0.2 s) + 0.9 (<q>_t - q(t < 0.2 s));
      the mean over seeds, for each drive
    quantities: [t90_horizontal, t90_vertical]
    rule:
      kind: below
      hi: 5
      unit: s
      reason: >-
        "After a few seconds" read as under 5 s for both drives: longer than the 1-2 s of a transient, shorter
        than the 10 s at which a 20 s run's second half begins
    earlier:
      verdict: disagrees
      rule: "growth g > 2 SE for both drives and mean t90 < 5 s agrees; g > 2 SE with t90 >= 5 s, or g < -2 SE, disagrees"

  dx_sign:
    quote: "The difference between the sign of Δx_cm at any time during the simulation is indicated by the formation of clusters of heavy grains in the opposite sides of the container during horizontal and vertical shaking."
    section: "3.1"
    figures: [fig3]
    scenes: [fig2_horizontal, fig2_vertical]
    statistic: "<Δx_cm>_t per seed over the averaging window, mean over seeds, for each drive [mm]"
    quantities: [dx_horizontal, dx_vertical]
    rule:
      kind: opposite_signs
      unit: mm
      reason: "A sign needs no margin: each interval must exclude 0, and the two must lie on opposite sides"
    earlier:
      verdict: agrees
      rule: "the two means of opposite signs, each more than 2 SE from 0"

  growth_same:
    quote: "The growth of q in time is roughly the same for both vertical and horizontal shaking."
    section: "3.1"
    figures: [fig4]
    scenes: [fig2_horizontal, fig2_vertical]
    statistic: >-
      growth g = <q>_t - q(t < 0.2 s) per seed (the rise from the random-mixture level), mean over seeds, for
      each drive; the ratio horizontal / vertical
    quantities: [growth_horizontal, growth_vertical]
    rule:
      kind: ratio_within
      margin: 1.5
      reason: >-
        "Roughly the same" read as within a factor 1.5 either way: curves that far apart still overlap within
        the scatter of one run of Fig. 4, while a factor 2 reads as different

  horizontal_above_vertical:
    quote: "However, the final value of q at the stationary state is slightly larger for the horizontal shaking."
    section: "3.1 (and 5: \"horizontal shaking often provides a slightly larger steady-state value of q\")"
    figures: [fig4]
    scenes: [fig2_horizontal, fig2_vertical]
    statistic: d = <q>_t(horizontal) - <q>_t(vertical), Welch's difference of the means over seeds
    quantities: [q_difference]
    rule:
      kind: between
      lo: 0
      hi: 10
      unit: percentage points
      reason: >-
        "Slightly larger" read as above 0 and at most 10 points, a tenth of the range of q: a difference of tens
        of points (a factor in q) is not slight
    earlier:
      verdict: agrees
      rule: "d > 2 SE agrees, d < -2 SE disagrees"

  kappa_trend:
    quote: "<q>_t slightly increases by increasing κ."
    section: "3.2"
    figures: [fig5, fig6]
    scenes: [fig5_kappa]
    statistic: >-
      the rise of <q>_t over κ in [0, 0.4]: 0.4 × the least-squares slope of the per-seed <q>_t on κ (each run a
      point)
    quantities: [kappa_rise]
    rule:
      kind: between
      lo: 0
      hi: 10
      unit: percentage points
      reason: >-
        "Slightly increases" read as the claim above: a rise above 0 and at most 10 points over the range of
        asymmetric teeth
    earlier:
      verdict: disagrees
      rule: "the slope of <q>_t on κ over κ <= 0.4 above 2 SE agrees, below -2 SE disagrees"

  symmetric_teeth:
    quote: "However, the separation suddenly vanishes for the symmetric system, (i.e., κ = 0.5), which indicates the role of symmetry breaking in the separation process."
    section: "3.2"
    figures: [fig5, fig6]
    scenes: [fig5_kappa]
    statistic: the excess e = <q>_t - q(t < 0.2 s) at κ = 0.5 per seed, mean over seeds
    quantities: [excess_symmetric]
    rule:
      kind: within
      margin: 5
      unit: percentage points
      reason: >-
        "Vanishes" read as no more than the chance level of a random mixture: q of 500 beads split at random
        into two halves is of order 100/√500 ≈ 4.5 points
    earlier:
      verdict: agrees
      rule: "the excess at κ = 0.5 below 25 % of the mean excess over κ <= 0.4 agrees, above 50 % disagrees"

  plate_friction:
    quote: "The segregation quality q is approximately constant for a wide range of friction coefficients, indicating the irrelevance of the side wall friction in the separation process."
    section: "3.3"
    figures: [fig7]
    scenes: [fig7_plate_friction]
    statistic: >-
      the change of <q>_t over the plate friction range: (μ_max - μ_min) × the least-squares slope of the
      per-seed <q>_t on μ
    quantities: [plate_friction_change]
    rule:
      kind: within
      margin: 5
      unit: percentage points
      reason: >-
        "Approximately constant" read as an equivalence within ±5 points over the whole range: half the
        10 points that "slightly" allows, so that "constant" is stricter than "slightly"
    earlier:
      verdict: disagrees
      rule: "|Δ| < 20 % of the mean <q>_t agrees; |Δ| >= 20 % and > 2 SE disagrees"

  wall_friction:
    quote: "Our computational results show that the friction between the container walls and the grains has no effect on the segregation mechanism but the geometry of the sawtooth base will influence the segregation efficiency."
    section: "5"
    figures: [fig4]
    scenes: ["sensitivity: wall_friction=0.1", "sensitivity: wall_friction=0.6"]
    statistic: >-
      <q>_t under horizontal shaking (Fig. 4's runs) at bead-wall friction 0.6 minus at 0.1 (the base and the
      end walls; the plates are plate_friction), Welch's difference, from two points of the sensitivity study
    quantities: [wall_friction_change]
    rule:
      kind: within
      margin: 5
      unit: percentage points
      reason: '"No effect" read as plate_friction''s "approximately constant": within ±5 points'

  final_value_immediately:
    quote: "However, the separation factor reaches to its final value immediately and remains roughly constant in time which means that the system reaches a steady state"
    section: "4"
    figures: [fig8]
    scenes: [fig8_continuous]
    statistic: >-
      Δq_exit_window per seed: the mean of q_exit_window (the beads that left in the last 2 s) over the second
      half of [average_from, end] minus over the first half; mean over seeds
    quantities: [exit_q_change]
    rule:
      kind: within
      margin: 5
      unit: percentage points
      reason: >-
        "Reaches its final value immediately" read as no rise of q after the opening transient (the window
        starts 5 s after the gates open): the two halves agree within the 5 points of a random mixture's chance
        level

  steady_state:
    quote: "in which the segregation continues in time at a constant rate."
    section: "4"
    figures: [fig8]
    scenes: [fig8_continuous]
    statistic: >-
      the drift of the exit rate: (r2 - r1) / r per seed, r1 and r2 the exit rates over the two halves of
      [average_from, end] and r over the whole; mean over seeds
    quantities: [exit_rate_drift]
    rule:
      kind: within
      margin: 0.1
      unit: share of the rate
      reason: >-
        "A constant rate" read as a change between the halves below a tenth of the rate, the precision at which
        a rate is read off a plot of counts against time
    earlier:
      verdict: disagrees
      rule: "exit rate > 2 SE above 0 with |r2 - r1| <= 2 SE and |Δq_exit_window| <= 2 SE agrees; either change above 2 SE disagrees"

