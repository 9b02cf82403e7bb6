// The rules of `sawtooth validate liggghts` (app/studies/validate_rules.h) on synthetic samples: each rule
// produces each of its verdicts (agrees, disagrees, inconclusive, and not measured where it can), the
// standings that keep an identity check or a margin wider than the signal out of the agreements, the F
// test of the seed-to-seed spreads, the paper's-laws change, and the summary's tally.
//
// Expected values are worked by hand from Student's t and Fisher's F quantiles (tables, not the code):
// t_{0.95, 2} = 2.920, t_{0.95, 4} = 2.132, t_{0.975, 4} = 2.776, F_{0.975}(2, 2) = 39.0.
#include <gtest/gtest.h>

#include <cmath>

#include "app/studies/validate_rules.h"

namespace saw {
namespace {

// Three seeds with mean m and SD 1 (m - 1, m, m + 1): SE 1/√3.
std::vector<double> seedsAround(double m, double sd = 1) { return {m - sd, m, m + sd}; }

TEST(ValidateRules, OverSeedsAnIntervalInsideTheMarginAgrees) {
  // Difference 1, SE √(2/3) = 0.816, Welch dof 4: 90 % interval 1 ± 2.132 × 0.816 = [-0.74, 2.74] inside ±5.
  const Comparison c = compareSeeds(seedsAround(46), seedsAround(45), 5, "%");
  EXPECT_EQ(c.verdict, Verdict::agrees);
  EXPECT_EQ(c.standing, Standing::counted);
  EXPECT_NEAR(c.difference.value, 1, 1e-12);
  EXPECT_NEAR(c.difference.dof, 4, 1e-9);
  EXPECT_NEAR(c.interval.lo, 1 - 2.132 * std::sqrt(2.0 / 3), 2e-3);
  EXPECT_NEAR(c.interval.hi, 1 + 2.132 * std::sqrt(2.0 / 3), 2e-3);
  EXPECT_EQ(verdictWord(c), "agrees");
}

TEST(ValidateRules, OverSeedsAnIntervalWhollyOutsideTheMarginDisagrees) {
  // Difference 10, interval [8.26, 11.74]: wholly above +5.
  const Comparison c = compareSeeds(seedsAround(55), seedsAround(45), 5, "%");
  EXPECT_EQ(c.verdict, Verdict::disagrees);
  EXPECT_EQ(verdictWord(c), "disagrees");
}

TEST(ValidateRules, OverSeedsAnIntervalAcrossTheMarginIsInconclusive) {
  // LIGGGHTS' seeds scatter with SD 6.4 (as one case of the study did), Sawtooth's with 0.35: difference
  // -4.6, SE 3.7, Welch dof ≈ 2: the interval ±10.8 straddles -5. The old rule (2 SE + 5) said agrees.
  const Comparison c = compareSeeds(seedsAround(46.4, 0.35), seedsAround(51.0, 6.4), 5, "%");
  EXPECT_EQ(c.verdict, Verdict::inconclusive);
  EXPECT_LT(c.interval.lo, -5);
  EXPECT_GT(c.interval.hi, -5);
}

TEST(ValidateRules, OneSeedInACodeIsNotMeasured) {
  const Comparison c = compareSeeds({46}, seedsAround(45), 5, "%");
  EXPECT_EQ(c.verdict, Verdict::not_measured);
  EXPECT_EQ(verdictWord(c), "not measured");
  EXPECT_EQ(compareSeeds({}, {}, 5, "%").verdict, Verdict::not_measured);
}

TEST(ValidateRules, AMarginNotBelowTheSignalKeepsTheAgreementOutOfTheCount) {
  // κ = 0.5: q of 1.2 and 1.9 % against a 5-point margin (the margin is 2.6× the signal).
  const Comparison c = compareSeeds(seedsAround(1.2, 0.35), seedsAround(1.9, 0.7), 5, "%");
  EXPECT_EQ(c.verdict, Verdict::agrees);
  EXPECT_EQ(c.standing, Standing::margin_above_signal);
  EXPECT_NEAR(c.signal, 1.2, 1e-12);
  ComparisonTally t;
  t.add(c);
  EXPECT_EQ(t.agrees, 0);
  EXPECT_EQ(t.marginAboveSignal, 1);
  // The same margin on a signal of 45 points counts.
  EXPECT_EQ(compareSeeds(seedsAround(46), seedsAround(45), 5, "%").standing, Standing::counted);
}

TEST(ValidateRules, ADeterministicValueAgreesWithinTheMarginAndDisagreesBeyondIt) {
  EXPECT_EQ(compareExact(0.626, 0.625, 0.03, "").verdict, Verdict::agrees);
  EXPECT_EQ(compareExact(0.415, 0.395, 0.010, "").verdict, Verdict::disagrees);
  EXPECT_EQ(compareExact(0.415, NAN, 0.010, "").verdict, Verdict::not_measured);
  const Comparison c = compareExact(0.415, 0.395, 0.010, "");
  EXPECT_DOUBLE_EQ(c.interval.lo, c.interval.hi);  // a point: no interval to straddle a bound
  EXPECT_NEAR(c.difference.value, 0.020, 1e-12);
}

TEST(ValidateRules, AnIdentityHoldsOrFailsAndIsNeverAnAgreement) {
  const Comparison same = identityCheck(0.71790, 0.71791, 1e-4, "");
  EXPECT_EQ(same.verdict, Verdict::agrees);
  EXPECT_EQ(same.standing, Standing::identity);
  EXPECT_EQ(verdictWord(same), "identical");
  const Comparison slip = identityCheck(0.7179, 0.7200, 1e-4, "");
  EXPECT_EQ(slip.verdict, Verdict::disagrees);
  ComparisonTally t;
  t.add(same);
  t.add(slip);
  EXPECT_EQ(t.agrees, 0);
  EXPECT_EQ(t.identities, 2);
  EXPECT_EQ(t.identitiesHeld, 1);
  EXPECT_EQ(t.disagrees, 1);  // a failed identity is a disagreement
}

TEST(ValidateRules, SpreadsThatDifferBeyondTheFTestAreFlagged) {
  // SD ratio 6.4 / 0.35 = 18.3, F = 334 > F_{0.975}(2, 2) = 39.0: the spreads differ.
  const SpreadComparison wide = compareSpreads(seedsAround(46.4, 0.35), seedsAround(51.0, 6.4));
  EXPECT_TRUE(wide.measured);
  EXPECT_TRUE(wide.differ);
  EXPECT_NEAR(wide.ratio, 6.4 / 0.35, 1e-9);
  EXPECT_NEAR(wide.ratioLimit, std::sqrt(39.0), 1e-2);
  // Ratio 3 (F = 9 < 39): not distinguishable with 3 seeds each; nor is the reciprocal.
  EXPECT_FALSE(compareSpreads(seedsAround(0, 1), seedsAround(0, 3)).differ);
  EXPECT_FALSE(compareSpreads(seedsAround(0, 3), seedsAround(0, 1)).differ);
  // The other way round: Sawtooth scattering more is flagged too.
  EXPECT_TRUE(compareSpreads(seedsAround(0, 6.4), seedsAround(0, 0.35)).differ);
  EXPECT_FALSE(compareSpreads({1.0}, seedsAround(0)).measured);
}

TEST(ValidateRules, APaperLawChangeIsBeyondTheSeedsWhenItsIntervalExcludesZero) {
  // +31.6 with SE 0.4 (dof 4): the 95 % interval [30.5, 32.7] excludes 0.
  EXPECT_EQ(lawChange(seedsAround(78.0, 0.5), seedsAround(46.4, 0.5), "%").beyond, Verdict::agrees);
  // +5.0 with SE 3.5 (Welch dof 3.3): the 95 % interval, about ±10.5 wide each way, contains 0.
  const LawChange c = lawChange(seedsAround(34.6, 3.1), seedsAround(29.6, 5.2), "%");
  EXPECT_EQ(c.beyond, Verdict::disagrees);
  EXPECT_LT(c.interval.lo, 0);
  EXPECT_EQ(lawChange({34.6}, seedsAround(29.6), "%").beyond, Verdict::not_measured);
}

TEST(ValidateRules, EveryObservableHasAMarginAndAReason) {
  for (const ObservableRule& r : validationRules()) {
    SCOPED_TRACE(r.key);
    EXPECT_FALSE(r.margin.empty());
    EXPECT_GT(r.reason.size(), 40u);
    EXPECT_EQ(&ruleFor(r.key), &r);
  }
  EXPECT_TRUE(ruleFor("restitution").identity);
  EXPECT_TRUE(ruleFor("rolling_stop").identity);
  EXPECT_FALSE(ruleFor("rock_back").identity);
  EXPECT_THROW(ruleFor("nothing"), std::logic_error);
  // The margins of q and Δx_cm are the chance levels the reasons derive: 100/√500 and (L/√12) √(2/250).
  EXPECT_NEAR(validationMargins().qPoints, 100 / std::sqrt(500.0), 0.6);
  EXPECT_NEAR(validationMargins().dxMetres, 0.43 / std::sqrt(12.0) * std::sqrt(2.0 / 250), 2e-4);
}

}  // namespace
}  // namespace saw
