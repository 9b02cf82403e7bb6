// The rules of `sawtooth validate liggghts`, built on the claims layer's statistics (app/report/statistics.h).
// Each observable has a margin: the smallest difference between the two codes that would matter for it,
// stated with its reason (validate_rules.cpp), fixed before the results are read.
//
//  - Over seeds: the Welch difference of the two codes' means and its 90 % Student-t interval against
//    (-margin, margin), i.e. equivalence by two one-sided tests at alpha = 0.05: agrees when the interval
//    lies inside, disagrees when it lies wholly outside, inconclusive when it straddles a bound, not
//    measured with fewer than two seeds in a code.
//  - Deterministic (one impact, one rolling bead): the interval is the difference itself; agrees when
//    |difference| <= margin, disagrees otherwise.
//  - An identity check compares one closed-form result with itself (the same law, the same integrator,
//    nothing else acting): it can only expose a coding slip. It is reported, a failed one counts as a
//    disagreement, and a passed one is not counted as an agreement.
//  - A comparison whose margin is not smaller than its signal (the smaller of the two codes' |mean|)
//    cannot tell a code that gets the observable from one that gives zero: its agreement is not counted
//    either ("margin ≥ signal"); a disagreement still counts.
//  - The seed-to-seed spreads of the two codes: their SD ratio and the two-sided F test of equal
//    variances at 5 %; a case whose spreads differ is noted.
#pragma once

#include <string>
#include <vector>

#include "app/report/statistics.h"

namespace saw {

// What a comparison's verdict counts for in the summary.
enum class Standing {
  counted,             // a discriminating comparison: its verdict counts
  identity,            // an identity check
  margin_above_signal  // the margin is not smaller than the signal: an agreement says nothing
};
const char* standingWord(Standing s);  // "counted", "identity check", "margin ≥ signal"

struct ObservableRule {
  std::string key;       // "q", "restitution", ...
  std::string quantity;  // for people: "⟨q⟩_t"
  std::string margin;    // the margin as written in the rule table: "5 points", "5 % of the value"
  std::string reason;    // the smallest difference that matters, and why
  bool identity = false;
};
// Every observable's rule, in the report's order.
const std::vector<ObservableRule>& validationRules();
const ObservableRule& ruleFor(const std::string& key);

// The numbers of the rules, each beside its reason in validation_rules.cpp.
struct ValidationMargins {
  double restitutionIdentity;  // |Δe| of an identity
  double impactRelative;       // share of the value: v_t'/v_n, Rω'/v_n
  double qPoints;              // ⟨q⟩_t [points]
  double dxMetres;             // ⟨Δx_cm⟩_t [m] (of the matched cell: 250 + 250 beads over L = 43 cm)
  double bedPerD;              // bed heights, in bead diameters
  double rollingStopRelative;  // the rolling bead's stop distance (an identity), share of the analytic value
  double rockBackRelative;     // its elastic rock-back, share of the value
};
const ValidationMargins& validationMargins();

struct Comparison {
  stats::Quantity sawtooth, liggghts, difference;  // difference: Sawtooth - LIGGGHTS
  stats::Interval interval;                        // of the difference (90 %; a point when deterministic)
  double margin = kNotANumber, signal = kNotANumber;
  Verdict verdict = Verdict::not_measured;
  Standing standing = Standing::counted;
};

// Over seeds (each value one seed's); unit for the Quantities.
Comparison compareSeeds(const std::vector<double>& sawtooth, const std::vector<double>& liggghts, double margin,
                        const std::string& unit);
// Two deterministic values.
Comparison compareExact(double sawtooth, double liggghts, double margin, const std::string& unit);
// An identity check of two deterministic values: agrees ("identical") when |difference| <= tolerance.
Comparison identityCheck(double sawtooth, double liggghts, double tolerance, const std::string& unit);
// "agrees", "identical" (an identity that holds), "disagrees", "inconclusive", "not measured".
std::string verdictWord(const Comparison& c);

// The seed-to-seed spreads: SDs, their ratio LIGGGHTS / Sawtooth and the F test (two-sided, 5 %) of
// equal variances. differ: the test rejects equal variances; measured: both codes have >= 2 seeds.
struct SpreadComparison {
  double sdSawtooth = kNotANumber, sdLiggghts = kNotANumber, ratio = kNotANumber;
  double ratioLimit = kNotANumber;  // the SD ratio (either way) beyond which the test rejects
  bool measured = false, differ = false;
};
SpreadComparison compareSpreads(const std::vector<double>& sawtooth, const std::vector<double>& liggghts);

// Sawtooth with the paper's laws against Sawtooth with the matched laws: the Welch difference and its
// 95 % interval; beyond the seeds when the interval excludes 0.
struct LawChange {
  stats::Quantity change;
  stats::Interval interval;
  Verdict beyond = Verdict::not_measured;  // agrees: the interval excludes 0; disagrees: it contains 0
};
LawChange lawChange(const std::vector<double>& paper, const std::vector<double>& matched, const std::string& unit);

// The summary's counts.
struct ComparisonTally {
  int agrees = 0, disagrees = 0, inconclusive = 0, notMeasured = 0;
  int identities = 0, identitiesHeld = 0, marginAboveSignal = 0;
  void add(const Comparison& c);
};

}  // namespace saw
