// The claims file and its rules: scenes/claims.yaml reads and holds every claim of the paper, a bad file
// fails with file:line, key path and a suggestion, and each rule kind gives each of its verdicts on
// synthetic per-seed samples (a rule that cannot give one of them is a defect).
#include <gtest/gtest.h>

#include <cmath>

#include "app/report/claims.h"
#include "app/scene/claims_reader.h"
#include "app/scene/enum_names.h"
#include "app/scene/scene_error.h"

namespace saw {
namespace {

ClaimsFile repositoryClaims() { return readClaimsFile(std::string(SAWTOOTH_TEST_DATA) + "/../scenes/claims.yaml"); }

TEST(ClaimsFile, HoldsEveryClaimOfThePaperWithAReasonedMargin) {
  const ClaimsFile f = repositoryClaims();
  // The paper's claims, in its order: §3.1 (four), §3.2 (two), §3.3, §5 (walls), §4 (two).
  const std::vector<std::string> ids = {"saturation",      "dx_sign",        "growth_same",
                                        "horizontal_above_vertical", "kappa_trend", "symmetric_teeth",
                                        "plate_friction",  "wall_friction",  "final_value_immediately",
                                        "steady_state"};
  EXPECT_EQ(f.ids(), ids);
  for (const PaperClaim& c : f.claims) {
    SCOPED_TRACE(c.id);
    EXPECT_FALSE(c.quote.empty());
    EXPECT_FALSE(c.section.empty());
    EXPECT_FALSE(c.rule.reason.empty());
    EXPECT_FALSE(c.scenes.empty());
    EXPECT_GT(c.line, 0);
  }
  const PaperClaim* slightly = f.find("horizontal_above_vertical");
  ASSERT_NE(slightly, nullptr);
  EXPECT_EQ(slightly->rule.kind, RuleKind::between);
  EXPECT_EQ(slightly->rule.lo, 0);
  EXPECT_EQ(slightly->rule.hi, 10);
  EXPECT_EQ(f.find("nonsense"), nullptr);
  // The claims the earlier rules tested keep their earlier verdict; the ones added with the file have none.
  EXPECT_FALSE(f.earlierReport.empty());
  EXPECT_TRUE(slightly->earlier.has_value());
  EXPECT_EQ(slightly->earlier->verdict, Verdict::agrees);
  EXPECT_FALSE(f.find("growth_same")->earlier.has_value());
}

std::string oneClaim(const std::string& rule, const std::string& extra = "") {
  return "claims:\n  c:\n    quote: \"words\"\n    section: \"3.1\"\n    scenes: [s]\n    statistic: x\n"
         "    quantities: [a]\n" + extra + "    rule:\n" + rule;
}

void expectError(const std::string& text, int line, const std::string& key, const std::string& piece) {
  try {
    readClaimsFromString(text, "claims.yaml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file, "claims.yaml");
    EXPECT_EQ(e.line, line) << e.what();
    EXPECT_EQ(e.keyPath, key) << e.what();
    EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
  }
}

TEST(ClaimsFile, BadInputNamesTheLineTheKeyAndWhatWasExpected) {
  const std::string within = "      kind: within\n      margin: 5\n      reason: because\n";
  EXPECT_NO_THROW(readClaimsFromString(oneClaim(within), "claims.yaml"));
  expectError(oneClaim(within, "    statistc: y\n"), 8, "claims.c.statistc", "did you mean 'statistic'?");
  expectError(oneClaim("      kind: withn\n      margin: 5\n      reason: r\n"), 9, "claims.c.rule.kind", "did you mean 'within'?");
  expectError(oneClaim("      kind: within\n      margin: -1\n      reason: r\n"), 10, "claims.c.rule.margin", "> 0");
  expectError(oneClaim("      kind: within\n      margin: 5\n"), 9, "claims.c.rule.reason", "a text");
  expectError(oneClaim("      kind: within\n      margin: 5\n      hi: 3\n      reason: r\n"), 11, "claims.c.rule.hi",
              "no 'hi' for a rule of kind within");
  expectError(oneClaim("      kind: between\n      lo: 5\n      hi: 1\n      reason: r\n"), 11, "claims.c.rule.hi", "above lo");
  expectError(oneClaim("      kind: opposite_signs\n      reason: r\n"), 9, "claims.c.rule.kind", "two quantities");
  expectError(oneClaim(within, "    figures: [fig9]\n"), 8, "claims.c.figures[0]", "one of fig2");
  expectError(oneClaim(within) + "  c:\n", 12, "claims.c", "each key once");
  expectError("claims:\n  Bad-Id: {}\n", 2, "claims.Bad-Id", "a claim id");
  expectError("claim: {}\n", 1, "claim", "did you mean 'claims'?");
  // An earlier verdict is a verdict word, with its rule, and needs the report it comes from.
  const std::string earlier = "    earlier:\n      verdict: agres\n      rule: r\n";
  expectError("earlier_report: \"R\"\n" + oneClaim(within) + earlier, 14, "claims.c.earlier.verdict", "did you mean 'agrees'?");
  expectError("earlier_report: \"R\"\n" + oneClaim(within) + "    earlier:\n      verdict: agrees\n", 14, "claims.c.earlier.rule",
              "a text");
  expectError(oneClaim(within) + "    earlier:\n      verdict: agrees\n      rule: r\n", 13, "claims.c.earlier", "earlier_report");
  const ClaimsFile ok =
      readClaimsFromString("earlier_report: \"R\"\n" + oneClaim(within) + "    earlier:\n      verdict: disagrees\n      rule: r\n", "c.yaml");
  ASSERT_TRUE(ok.claims[0].earlier.has_value());
  EXPECT_EQ(ok.claims[0].earlier->verdict, Verdict::disagrees);
  EXPECT_EQ(ok.earlierReport, "R");
}

PaperClaim claimOf(RuleKind kind, double lo, double hi, double margin, std::vector<std::string> quantities) {
  PaperClaim c;
  c.id = "t";
  c.quantities = std::move(quantities);
  c.rule.kind = kind;
  c.rule.lo = lo;
  c.rule.hi = hi;
  c.rule.margin = margin;
  return c;
}

// Three seeds with the given mean and standard deviation.
stats::Quantity seeds(double mean, double sd) { return stats::meanOf({mean - sd, mean, mean + sd}, ""); }

Verdict judged(const PaperClaim& c, ClaimQuantities q) { return judgeClaim(c, q).verdict; }

TEST(ClaimRules, BetweenGivesEachVerdict) {
  // "Slightly higher": (0, 10) points. 77 % against 26 % (d = 51) is a factor, not slightly.
  const PaperClaim c = claimOf(RuleKind::between, 0, 10, 0, {"d"});
  EXPECT_EQ(judged(c, {{"d", seeds(5, 1)}}), Verdict::agrees);
  EXPECT_EQ(judged(c, {{"d", seeds(51, 1.3)}}), Verdict::disagrees);
  EXPECT_EQ(judged(c, {{"d", seeds(-5, 1)}}), Verdict::disagrees);
  EXPECT_EQ(judged(c, {{"d", seeds(1, 2)}}), Verdict::inconclusive);
  EXPECT_EQ(judged(c, {}), Verdict::not_measured);
}

TEST(ClaimRules, BelowGivesEachVerdictAndTheWorstQuantityDecides) {
  const PaperClaim c = claimOf(RuleKind::below, 0, 5, 0, {"h", "v"});
  EXPECT_EQ(judged(c, {{"h", seeds(2, 0.2)}, {"v", seeds(3, 0.2)}}), Verdict::agrees);
  EXPECT_EQ(judged(c, {{"h", seeds(2, 0.2)}, {"v", seeds(12, 1)}}), Verdict::disagrees);
  EXPECT_EQ(judged(c, {{"h", seeds(2, 0.2)}, {"v", seeds(5, 1)}}), Verdict::inconclusive);
  const ClaimJudgement j = judgeClaim(c, {{"h", seeds(2, 0.2)}, {"v", seeds(12, 1)}});
  EXPECT_EQ(j.statistic.value, 12);  // the quantity that decided
  EXPECT_EQ(judged(c, {{"h", seeds(2, 0.2)}}), Verdict::not_measured);
}

TEST(ClaimRules, WithinGivesEachVerdict) {
  const PaperClaim c = claimOf(RuleKind::within, 0, 0, 5, {"change"});
  EXPECT_EQ(judged(c, {{"change", stats::meanOf({0, 0, 0}, "")}}), Verdict::agrees);  // an exact zero
  EXPECT_EQ(judged(c, {{"change", seeds(-20.5, 3)}}), Verdict::disagrees);          // a huge change
  EXPECT_EQ(judged(c, {{"change", seeds(1, 4)}}), Verdict::inconclusive);           // a noisy one
}

TEST(ClaimRules, RatioWithinGivesEachVerdict) {
  // Within a factor 1.5: 73 against 22 points is a factor 3.3.
  const PaperClaim c = claimOf(RuleKind::ratio_within, 0, 0, 1.5, {"h", "v"});
  EXPECT_EQ(judged(c, {{"h", seeds(50, 1)}, {"v", seeds(48, 1)}}), Verdict::agrees);
  EXPECT_EQ(judged(c, {{"h", seeds(73, 4)}, {"v", seeds(22, 2.5)}}), Verdict::disagrees);
  EXPECT_EQ(judged(c, {{"h", seeds(60, 10)}, {"v", seeds(40, 10)}}), Verdict::inconclusive);
  EXPECT_EQ(judged(c, {{"h", seeds(50, 1)}, {"v", seeds(-1, 1)}}), Verdict::not_measured);  // no logarithm
}

TEST(ClaimRules, OppositeSignsGivesEachVerdict) {
  const PaperClaim c = claimOf(RuleKind::opposite_signs, 0, 0, 0, {"h", "v"});
  EXPECT_EQ(judged(c, {{"h", seeds(-192, 1)}, {"v", seeds(75, 9)}}), Verdict::agrees);
  EXPECT_EQ(judged(c, {{"h", seeds(-192, 1)}, {"v", seeds(-75, 9)}}), Verdict::disagrees);
  EXPECT_EQ(judged(c, {{"h", seeds(-192, 1)}, {"v", seeds(5, 9)}}), Verdict::inconclusive);
}

TEST(ClaimRules, EveryRuleOfTheFileIsWorded) {
  for (const PaperClaim& c : repositoryClaims().claims) EXPECT_FALSE(ruleText(c).empty()) << c.id;
  EXPECT_EQ(ruleText(claimOf(RuleKind::between, 0, 10, 0, {"d"})), "95 % interval of d inside (0, 10)");
}

}  // namespace
}  // namespace saw
