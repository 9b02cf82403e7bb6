#include "app/studies/validate_rules.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/fisher_f.hpp>

namespace saw {

const char* standingWord(Standing s) {
  switch (s) {
    case Standing::counted: return "counted";
    case Standing::identity: return "identity check";
    case Standing::margin_above_signal: return "margin ≥ signal";
  }
  return "counted";
}

// The margins: for each observable the smallest difference between the two codes that would matter,
// never the size of a difference the codes are known to have, and never fitted to the results.
const ValidationMargins& validationMargins() {
  static const ValidationMargins m{
      1e-4,   // e is an identity: the same damping formula and integrator; 1e-4 is its fourth decimal
      0.05,   // v_t'/v_n, Rω'/v_n: 5 % of the value, what a 5 % change of μ makes of a sliding impulse
      5.0,    // ⟨q⟩_t: the chance level of a random mixture of 500 beads, 100/√500 ≈ 4.5 points
      0.011,  // ⟨Δx_cm⟩_t: its chance level, (L/√12) √(1/250 + 1/250) = 1.1 cm for L = 43 cm
      0.1,    // bed heights: a tenth of a bead, a 1.5 % change of packing fraction in ~7 layers
      1e-3,   // the rolling stop (an identity): δ/R, what a lever arm at another point of the contact changes
      0.05,   // the epsd2 rock-back: a 0.05 change of ν moves G*/E*, so k_r, by 4 %
  };
  return m;
}

const std::vector<ObservableRule>& validationRules() {
  static const std::vector<ObservableRule> rules = {
      {"restitution", "restitution e (head-on)", "|Δe| < 1e-4 (identity)",
       "An identity check: one closed-form law (Hertz with LIGGGHTS' damping, whose coefficient both codes build "
       "from the same e), the same velocity Verlet step, nothing else acting. The two codes can differ only by "
       "round-off, so the check exposes a coding slip and is not evidence of agreement.",
       true},
      {"tangential", "tangential rebound v_t'/v_n", "5 % of the value",
       "A 5 % change of the friction coefficient (0.30 to 0.315, below the precision to which any friction "
       "coefficient is known) changes a sliding impact's tangential impulse by 5 %; a smaller difference "
       "changes no rebound a user could tell apart (≤ 1.5° of rebound angle here).",
       false},
      {"spin", "spin Rω'/v_n", "5 % of the value", "The same impulse as v_t'/v_n, read from the spin.", false},
      {"bed", "bed heights", "0.1 d = 0.6 mm",
       "A tenth of a bead in a bed of ~7 layers is a 1.5 % change of packing fraction, the spread of random "
       "packings of one bead set; below it two settled beds are the same bed.",
       false},
      {"q", "⟨q⟩_t", "5 points",
       "The chance level of q for a random mixture of the cell's 500 beads, 100/√500 ≈ 4.5 points, which is "
       "also the smallest margin of any claim of the paper on q (scenes/claims.yaml): a smaller difference "
       "changes no verdict on segregation.",
       false},
      {"dx", "⟨Δx_cm⟩_t", "1.1 cm",
       "The chance level of Δx_cm for 250 + 250 beads spread at random over L = 43 cm, (L/√12) √(1/250 + 1/250) "
       "= 1.1 cm: the same reason as for q.",
       false},
      {"rolling_stop", "epsd2: stop distance of a rolling bead", "1e-3 of the analytic distance (identity)",
       "An identity check: at the plastic limit both codes apply the same constant torque μ_r R m g, so the "
       "distance is the closed form 7 v0² / (10 μ_r g) in both; 1e-3 is the ratio δ/R of overlap to radius "
       "(1.1e-3 here), the most a lever arm taken at another point of the contact can change.",
       true},
      {"rock_back", "epsd2: elastic rock-back after the stop", "5 % of the value",
       "The rolling spring k_r = k_t R² sets how far the stopped bead swings back; a 0.05 change of the Poisson "
       "ratio (the precision to which ν is known) moves G*/E* = (1 − ν)/(2(2 − ν)), k_t and k_r by 4 %, and the "
       "rock-back ∝ 1/k_r with them.",
       false},
  };
  return rules;
}

const ObservableRule& ruleFor(const std::string& key) {
  for (const ObservableRule& r : validationRules())
    if (r.key == key) return r;
  throw std::logic_error("validate: no rule for '" + key + "'");
}

namespace {

// The signal a margin must be smaller than: the smaller magnitude of the two codes' values.
double signalOf(const Comparison& c) { return std::min(std::abs(c.sawtooth.value), std::abs(c.liggghts.value)); }

void classify(Comparison& c) {
  c.signal = signalOf(c);
  if (c.standing != Standing::identity && std::isfinite(c.signal) && !(c.margin < c.signal))
    c.standing = Standing::margin_above_signal;
}

stats::Quantity exact(double v, const std::string& unit) {
  stats::Quantity q;
  q.value = v;
  q.se = std::isfinite(v) ? 0.0 : kNotANumber;
  q.n = std::isfinite(v) ? 1 : 0;
  q.unit = unit;
  return q;
}

}  // namespace

Comparison compareSeeds(const std::vector<double>& sawtooth, const std::vector<double>& liggghts, double margin,
                        const std::string& unit) {
  Comparison c;
  c.sawtooth = stats::meanOf(sawtooth, unit);
  c.liggghts = stats::meanOf(liggghts, unit);
  c.difference = stats::difference(c.sawtooth, c.liggghts);
  c.margin = margin;
  c.interval = stats::confidenceInterval(c.difference, stats::kEquivalenceLevel);
  c.verdict = stats::equivalence(c.difference, margin);
  classify(c);
  return c;
}

Comparison compareExact(double sawtooth, double liggghts, double margin, const std::string& unit) {
  Comparison c;
  c.sawtooth = exact(sawtooth, unit);
  c.liggghts = exact(liggghts, unit);
  c.difference = exact(sawtooth - liggghts, unit);
  c.margin = margin;
  const double d = c.difference.value;
  c.interval = {d, d, 1.0};
  c.verdict = std::isfinite(d) && std::isfinite(margin) ? stats::verdictOf(c.interval, {-margin, margin})
                                                        : Verdict::not_measured;
  classify(c);
  return c;
}

Comparison identityCheck(double sawtooth, double liggghts, double tolerance, const std::string& unit) {
  Comparison c = compareExact(sawtooth, liggghts, tolerance, unit);
  c.standing = Standing::identity;
  return c;
}

std::string verdictWord(const Comparison& c) {
  switch (c.verdict) {
    case Verdict::agrees: return c.standing == Standing::identity ? "identical" : "agrees";
    case Verdict::disagrees: return "disagrees";
    case Verdict::inconclusive: return "inconclusive";
    case Verdict::not_measured: return "not measured";
  }
  return "not measured";
}

SpreadComparison compareSpreads(const std::vector<double>& sawtooth, const std::vector<double>& liggghts) {
  const stats::SampleSummary s = stats::summarize(sawtooth), l = stats::summarize(liggghts);
  SpreadComparison r;
  r.sdSawtooth = s.sd;
  r.sdLiggghts = l.sd;
  r.measured = s.n >= 2 && l.n >= 2 && std::isfinite(s.sd) && std::isfinite(l.sd);
  if (!r.measured) return r;
  r.ratio = s.sd > 0 ? l.sd / s.sd : (l.sd > 0 ? INFINITY : 1.0);
  // F = s_L² / s_S² with (n_L - 1, n_S - 1) degrees of freedom; two-sided at 5 %. With equal counts the
  // two tails are reciprocal, and the limit on the SD ratio is the square root of the upper quantile.
  const boost::math::fisher_f_distribution<double> upper(l.n - 1, s.n - 1), lower(s.n - 1, l.n - 1);
  const double hi = boost::math::quantile(upper, 0.975), loInv = boost::math::quantile(lower, 0.975);
  r.ratioLimit = std::sqrt(std::max(hi, loInv));
  const double f = r.ratio * r.ratio;
  r.differ = f > hi || f < 1 / loInv;
  return r;
}

LawChange lawChange(const std::vector<double>& paper, const std::vector<double>& matched, const std::string& unit) {
  LawChange c;
  c.change = stats::difference(stats::meanOf(paper, unit), stats::meanOf(matched, unit));
  c.interval = stats::confidenceInterval(c.change, stats::kTestLevel);
  if (!c.interval.finite()) return c;
  c.beyond = c.interval.lo > 0 || c.interval.hi < 0 ? Verdict::agrees : Verdict::disagrees;
  return c;
}

void ComparisonTally::add(const Comparison& c) {
  if (c.standing == Standing::identity) {
    ++identities;
    if (c.verdict == Verdict::agrees) ++identitiesHeld;
    if (c.verdict == Verdict::disagrees) ++disagrees;
    if (c.verdict == Verdict::not_measured) ++notMeasured;
    return;
  }
  switch (c.verdict) {
    case Verdict::agrees:
      if (c.standing == Standing::margin_above_signal) ++marginAboveSignal;
      else ++agrees;
      break;
    case Verdict::disagrees: ++disagrees; break;
    case Verdict::inconclusive:
      if (c.standing == Standing::margin_above_signal) ++marginAboveSignal;
      else ++inconclusive;
      break;
    case Verdict::not_measured: ++notMeasured; break;
  }
}

}  // namespace saw
