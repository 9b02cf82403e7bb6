// The statistics module and the report layer's writers: textbook values computed by hand, Student's t
// against the printed table, and each interval test giving each of its verdicts on synthetic samples.
#include <gtest/gtest.h>

#include <cmath>

#include "app/report/json_table.h"
#include "app/report/number_format.h"
#include "app/report/report_provenance.h"
#include "app/report/statistics.h"
#include "app/report/table.h"
#include "app/scene/enum_names.h"

namespace saw {
namespace {

using stats::Interval;
using stats::Quantity;
using stats::SampleSummary;
using stats::LineFit;
using stats::summarize;
using stats::median;
using stats::meanOf;
using stats::difference;
using stats::logRatio;
using stats::fitLine;
using stats::studentT;
using stats::confidenceInterval;
using stats::superiority;
using stats::boundedSuperiority;
using stats::belowBound;
using stats::equivalence;
using stats::verdictOf;

// A sample of n values with the given mean and (n - 1) standard deviation: mean ± sd·k for symmetric k.
std::vector<double> sampleOf(double mean, double sd) { return {mean - sd, mean, mean + sd}; }  // SD = sd exactly

TEST(Statistics, SummaryOfASmallSample) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, Σ(x - 5)² = 32, SD = √(32/7), median (4 + 5)/2.
  const SampleSummary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(32.0 / 7));
  EXPECT_DOUBLE_EQ(s.se, std::sqrt(32.0 / 7) / std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
}

TEST(Statistics, NonFiniteValuesAreNotMeasurements) {
  const SampleSummary s = summarize({1, NAN, 3, INFINITY});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  const Quantity one = meanOf({4.0, NAN}, "%");
  EXPECT_EQ(one.n, 1);
  EXPECT_FALSE(one.measured());  // a single value has no spread
  EXPECT_TRUE(std::isnan(confidenceInterval(one, 0.95).lo));
  EXPECT_EQ(superiority(one, 0), Verdict::not_measured);
  EXPECT_EQ(equivalence(meanOf({}, "%"), 1), Verdict::not_measured);
}

TEST(Statistics, StudentTMatchesThePrintedTable) {
  // t_{0.975, dof} for dof 1..5 and t_{0.95, 2} (any table of Student's t, 3 decimals).
  const double t975[] = {12.706, 4.303, 3.182, 2.776, 2.571};
  for (int dof = 1; dof <= 5; ++dof) EXPECT_NEAR(studentT(0.975, dof), t975[dof - 1], 5e-4) << dof;
  EXPECT_NEAR(studentT(0.95, 2), 2.920, 5e-4);
  EXPECT_TRUE(std::isnan(studentT(0.975, 0)));
}

TEST(Statistics, ConfidenceIntervalOfThreeSeeds) {
  // 10, 12, 14: mean 12, SD 2, SE 2/√3, 95 % half-width 4.303 × 1.1547 = 4.968.
  const Interval ci = confidenceInterval(meanOf({10, 12, 14}, "%"), 0.95);
  EXPECT_NEAR(ci.lo, 12 - 4.968, 1e-3);
  EXPECT_NEAR(ci.hi, 12 + 4.968, 1e-3);
}

TEST(Statistics, WelchDifferenceAndItsDegreesOfFreedom) {
  // SE_a² = 1, SE_b² = 4, dof 2 and 4: Welch-Satterthwaite (1 + 4)² / (1/2 + 16/4) = 25/4.5.
  Quantity a{10, 1, 3, "%", 2}, b{4, 2, 5, "%", 4};
  const Quantity d = difference(a, b);
  EXPECT_DOUBLE_EQ(d.value, 6);
  EXPECT_DOUBLE_EQ(d.se, std::sqrt(5.0));
  EXPECT_NEAR(d.dof, 25 / 4.5, 1e-12);
}

TEST(Statistics, LogRatioByTheDeltaMethod) {
  Quantity a{20, 2, 3, "%", 2}, b{10, 0.5, 3, "%", 2};
  const Quantity r = logRatio(a, b);
  EXPECT_DOUBLE_EQ(r.value, std::log(2.0));
  EXPECT_DOUBLE_EQ(r.se, std::hypot(0.1, 0.05));
  EXPECT_FALSE(logRatio(Quantity{-1, 1, 3, "%", 2}, b).measured());
}

TEST(Statistics, SlopeOfAnExactLineAndOfANoisyOne) {
  const LineFit exact = fitLine({0, 1, 2, 3}, {1, 3, 5, 7}, "%/unit");
  EXPECT_DOUBLE_EQ(exact.slope.value, 2);
  EXPECT_DOUBLE_EQ(exact.slope.se, 0);
  EXPECT_DOUBLE_EQ(exact.intercept, 1);
  EXPECT_EQ(exact.slope.dof, 2);
  // y = 0, 1, 0, 1 at x = 0..3: b = Σ(x - 1.5)(y - 0.5)/Σ(x - 1.5)² = 1/5; residuals ±(0.2·...) by hand:
  // fitted 0.2, 0.4, 0.6, 0.8 → residuals -0.2, 0.6, -0.6, 0.2, Σr² = 0.8, SE = √(0.8/2/5).
  const LineFit noisy = fitLine({0, 1, 2, 3}, {0, 1, 0, 1}, "");
  EXPECT_DOUBLE_EQ(noisy.slope.value, 0.2);
  EXPECT_NEAR(noisy.slope.se, std::sqrt(0.8 / 2 / 5), 1e-12);
  EXPECT_FALSE(fitLine({1, 1, 1}, {1, 2, 3}, "").slope.measured());
  EXPECT_FALSE(fitLine({1, 2}, {1, 2}, "").slope.measured());
}

// Every test gives each of its three verdicts: a sample far inside the region, far outside, and one
// whose interval straddles the bound.
TEST(Statistics, SuperiorityGivesEachVerdict) {
  EXPECT_EQ(superiority(meanOf(sampleOf(10, 1), ""), 0), Verdict::agrees);
  EXPECT_EQ(superiority(meanOf(sampleOf(-10, 1), ""), 0), Verdict::disagrees);
  EXPECT_EQ(superiority(meanOf(sampleOf(1, 3), ""), 0), Verdict::inconclusive);
}

TEST(Statistics, BoundedSuperiorityGivesEachVerdict) {
  EXPECT_EQ(boundedSuperiority(meanOf(sampleOf(5, 1), ""), 0, 10), Verdict::agrees);
  EXPECT_EQ(boundedSuperiority(meanOf(sampleOf(50, 1), ""), 0, 10), Verdict::disagrees);  // a factor, not "slightly"
  EXPECT_EQ(boundedSuperiority(meanOf(sampleOf(-5, 1), ""), 0, 10), Verdict::disagrees);
  EXPECT_EQ(boundedSuperiority(meanOf(sampleOf(9, 2), ""), 0, 10), Verdict::inconclusive);
}

TEST(Statistics, BelowBoundGivesEachVerdict) {
  EXPECT_EQ(belowBound(meanOf(sampleOf(2, 0.2), "s"), 5), Verdict::agrees);
  EXPECT_EQ(belowBound(meanOf(sampleOf(9, 0.5), "s"), 5), Verdict::disagrees);
  EXPECT_EQ(belowBound(meanOf(sampleOf(5, 1), "s"), 5), Verdict::inconclusive);
}

TEST(Statistics, EquivalenceGivesEachVerdict) {
  // An exact zero difference is equivalent; a huge one is not; a noisy zero is undecided. The 90 %
  // interval of three seeds is ± 2.920 SE.
  EXPECT_EQ(equivalence(meanOf({0, 0, 0}, ""), 1), Verdict::agrees);
  EXPECT_EQ(equivalence(meanOf(sampleOf(0, 0.5), ""), 1), Verdict::agrees);  // 2.92 × 0.289 = 0.84 < 1
  EXPECT_EQ(equivalence(meanOf(sampleOf(20, 1), ""), 1), Verdict::disagrees);
  EXPECT_EQ(equivalence(meanOf(sampleOf(0, 3), ""), 1), Verdict::inconclusive);
}

TEST(Statistics, VerdictOfAnIntervalOnTheRegionsBounds) {
  EXPECT_EQ(verdictOf({1, 2, 0.95}, {1, 2}), Verdict::agrees);
  EXPECT_EQ(verdictOf({2, 3, 0.95}, {1, 2}), Verdict::disagrees);
  EXPECT_EQ(verdictOf({1.5, 3, 0.95}, {1, 2}), Verdict::inconclusive);
  EXPECT_EQ(verdictOf({}, {1, 2}), Verdict::not_measured);
}

TEST(NumberFormat, OneSpellingForWhatWasNotMeasured) {
  EXPECT_EQ(formatNumber(NAN, fixedDigits(1)), "n/a");
  EXPECT_EQ(formatNumber(INFINITY, significantDigits(3)), "n/a");
  EXPECT_EQ(formatNumber(3.14159, fixedDigits(2)), "3.14");
  EXPECT_EQ(formatNumber(-0.04, fixedDigits(1)), "0.0");
  EXPECT_EQ(formatNumber(2.5, withSign(fixedDigits(1))), "+2.5");
  EXPECT_EQ(formatNumber(123456, significantDigits(3)), "1.23e+05");
  EXPECT_EQ(machineNumber(NAN), "");
  EXPECT_EQ(machineNumber(0.1), "0.1");
  EXPECT_EQ(formatValueSe(Quantity{42.13, 1.94, 3, "%", 2}, fixedDigits(1)), "42.1 ± 1.9");
  EXPECT_EQ(formatInterval(Interval{}, fixedDigits(1)), "n/a");
}

Table sampleTable() {
  Table t;
  t.columns = {{"claim", "claim", {}}, {"value", "value [%]", fixedDigits(1)}, {"verdict", "verdict", {}}};
  t.addRow({textCell("a | b, \"c\""), numberCell(42.123), textCell("agrees", true)});
  t.addRow({textCell("d"), numberCell(NAN), textCell(nameOf(Verdict::not_measured))});
  return t;
}

TEST(ReportTable, MarkdownCsvAndJsonWritersAgree) {
  const Table t = sampleTable();
  EXPECT_EQ(markdownTable(t), "| claim | value [%] | verdict |\n|---|---|---|\n| a \\| b, \"c\" | 42.1 | **agrees** |\n"
                              "| d | n/a | not_measured |\n");
  EXPECT_EQ(csvTable(t), "claim,value,verdict\n\"a | b, \"\"c\"\"\",42.123,agrees\nd,,not_measured\n");
  const nlohmann::ordered_json j = jsonTable(t);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["value"].get<double>(), 42.123);
  EXPECT_TRUE(j[1]["value"].is_null());
  EXPECT_EQ(j[1]["verdict"], "not_measured");
  Table bad = t;
  EXPECT_THROW(bad.addRow({textCell("x")}), std::logic_error);
  Table empty;
  empty.columns = t.columns;
  empty.emptyNote = "(no runs)";
  EXPECT_EQ(markdownTable(empty), "| claim | value [%] | verdict |\n|---|---|---|\n| (no runs) | | |\n");
}

TEST(ReportTable, QuantityRoundTripsThroughJsonWithNaNAsNull) {
  const Quantity q{1.5, kNotANumber, 3, "beads/s", 2};
  const nlohmann::ordered_json j = jsonQuantity(q);
  EXPECT_TRUE(j["se"].is_null());
  const Quantity back = quantityFromJson(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back.value, 1.5);
  EXPECT_TRUE(std::isnan(back.se));
  EXPECT_EQ(back.n, 3);
  EXPECT_EQ(back.dof, 2);
  EXPECT_EQ(back.unit, "beads/s");
}

TEST(ReportProvenance, TimestampIsIso8601Utc) {
  EXPECT_EQ(utcTimestamp(0), "1970-01-01T00:00:00Z");
  EXPECT_EQ(utcTimestamp(1798125631), "2026-12-24T15:20:31Z");
  ReportProvenance p;
  p.runCommits = {{"abc1234", 43}};
  p.composedAt = "abc1234";
  p.machine = "2 cores";
  p.date = "1970-01-01T00:00:00Z";
  p.load = "unknown";
  EXPECT_NE(provenanceMarkdown(p).find("- runs made by: commit abc1234 (43 runs)\n"), std::string::npos);
  EXPECT_EQ(provenanceJson(p)["run_commits"]["abc1234"], 43);
}

}  // namespace
}  // namespace saw
