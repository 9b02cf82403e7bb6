// The figures command's pure parts: figure names, the claims' measurements and report table, and the mean over
// seeds used for Fig. 8's error bars. Composition itself is exercised by `sawtooth figures --quick`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "app/studies/figures_compose.h"
#include "app/studies/figures_plan.h"
#include "app/studies/figures_report.h"
#include "app/scene/claims_reader.h"
#include "app/scene/scene_error.h"

namespace saw {
namespace {

TEST(Figures, FigureListKeepsPaperOrderAndRejectsUnknownNames) {
  EXPECT_EQ(parseFigureList("fig8,fig5"), (std::vector<std::string>{"fig5", "fig8"}));
  EXPECT_EQ(parseFigureList("2, 3"), (std::vector<std::string>{"fig2", "fig3"}));
  EXPECT_THROW(parseFigureList("fig5,fig9"), std::invalid_argument);
  EXPECT_THROW(parseFigureList("fig5,"), std::invalid_argument);
  EXPECT_EQ(figureScenes("fig6"), (std::vector<std::string>{"fig5_kappa"}));
}

// q = 10 + 10 t up to 8 s, then 90, sampled every 0.05 s. q0 is the mean over t ≤ 0.2 s (10 ... 12): 11; the
// target is 11 + 0.9 (90 - 11) = 82.1. The window starting at t holds q of t ... t + 0.45 (mean 10 + 10 (t +
// 0.225)): 81.75 at t = 6.95, 82.25 at t = 7.0, so t90 is reported at that window's centre, 7.25 s.
TEST(Figures, GrowthAndT90OfALinearRise) {
  std::vector<double> t, q;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(0.05 * i);
    q.push_back(t.back() < 8 ? 10 + 10 * t.back() : 90);
  }
  const Growth g = growthOf(t, q, 90);
  EXPECT_NEAR(g.q0, 11, 1e-9);  // mean over t ≤ 0.2 s: 10, 10.5, 11, 11.5, 12
  EXPECT_NEAR(g.tSat, 7.25, 1e-9);
  const Growth never = growthOf(t, q, 200);
  EXPECT_TRUE(std::isnan(never.tSat));
}

// A constant exit flow of 20 beads/s: both halves exit at that rate, and a flat q_exit_window has no change.
TEST(Figures, ExitHalvesOfASteadyFlow) {
  std::vector<double> t, n, qw;
  for (int i = 0; i <= 100; ++i) t.push_back(0.5 * i), n.push_back(t.back() < 30 ? 0 : 20 * (t.back() - 30)), qw.push_back(95);
  const ExitHalves h = exitHalves(t, n, qw, 35);
  ASSERT_TRUE(h.valid);
  EXPECT_NEAR(h.r1, 20, 1e-9);
  EXPECT_NEAR(h.r2, 20, 1e-9);
  EXPECT_NEAR(h.rate, 20, 1e-9);
  EXPECT_NEAR(h.dq, 0, 1e-12);
  EXPECT_FALSE(exitHalves(t, n, qw, 60).valid);  // the window starts after the end
}

// Claims the runs do not measure are listed, not measured, with the reason; the table and the twin hold
// every claim of the file.
TEST(Figures, EveryClaimOfTheFileIsReportedAndTheTwinHoldsItsQuantities) {
  const ClaimsFile file = readClaimsFile(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/claims.yaml");
  std::map<std::string, ClaimMeasurement> measured;
  ClaimMeasurement& m = measured["horizontal_above_vertical"];
  m.quantities = {{"q_difference", stats::meanOf({4, 5, 6}, "percentage points")}};
  m.samples = {{"q_difference", {4, 5, 6}}};
  m.measured = "d";
  const std::vector<ClaimResult> r = judgeClaims(file, measured);
  ASSERT_EQ(r.size(), file.claims.size());
  const Table t = claimsTable(r);
  ASSERT_EQ(t.rows.size(), file.claims.size());
  for (const ClaimResult& c : r) {
    const Verdict expected = c.claim->id == "horizontal_above_vertical" ? Verdict::agrees : Verdict::not_measured;
    EXPECT_EQ(c.judgement.verdict, expected) << c.claim->id;
    if (c.claim->id == "wall_friction") {
      EXPECT_NE(c.note.find("sensitivity study"), std::string::npos) << c.note;
    }
  }
  const std::string md = markdownTable(t);
  EXPECT_NE(md.find("| **agrees** |"), std::string::npos) << md;
  EXPECT_NE(md.find("95 % interval of q_difference inside (0, 10) percentage points"), std::string::npos) << md;
}

// The rule-changes table names, per claim, what changed its verdict from the earlier rules' verdict.
TEST(Figures, RuleChangesNameTheMarginThatChangedAVerdict) {
  const ClaimsFile file = readClaimsFile(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/claims.yaml");
  ASSERT_FALSE(file.earlierReport.empty());
  std::map<std::string, ClaimMeasurement> measured;
  // "Slightly larger" with d = 51 points: the earlier rule (d > 2 SE) agreed, the (0, 10) margin disagrees.
  measured["horizontal_above_vertical"].quantities = {{"q_difference", stats::meanOf({49, 51, 53}, "percentage points")}};
  // Opposite signs, far from 0: agrees under both rules.
  measured["dx_sign"].quantities = {{"dx_horizontal", stats::meanOf({-190, -192, -194}, "mm")},
                                    {"dx_vertical", stats::meanOf({70, 75, 80}, "mm")}};
  const std::vector<ClaimResult> r = judgeClaims(file, measured);
  const Table t = ruleChangesTable(r);
  ASSERT_EQ(t.rows.size(), file.claims.size());
  std::map<std::string, std::string> changedBy, earlier;
  for (std::size_t i = 0; i < r.size(); ++i) {
    changedBy[r[i].claim->id] = t.rows[i].back().text;
    earlier[r[i].claim->id] = t.rows[i][2].text;
  }
  EXPECT_EQ(earlier["horizontal_above_vertical"], "agrees");
  EXPECT_EQ(changedBy["horizontal_above_vertical"].rfind("the margin of the rule (95 % interval of q_difference inside (0, 10)", 0), 0u)
      << changedBy["horizontal_above_vertical"];
  EXPECT_NE(changedBy["horizontal_above_vertical"].find("\"Slightly larger\""), std::string::npos);  // its reason
  EXPECT_EQ(changedBy["dx_sign"], "unchanged");
  EXPECT_EQ(changedBy["growth_same"], "a claim the earlier rules did not test");
  EXPECT_EQ(changedBy["kappa_trend"], "not measured by these runs");
  const nlohmann::ordered_json twin = jsonTable(t);
  EXPECT_FALSE(twin.empty());
}

TEST(Figures, MeanOverRunsGivesMeanAndStdPerSampledRow) {
  SeriesTable a{"a", {"t", "q_exit"}, {{0, 1, 2}, {10, 20, 30}}, {}};
  SeriesTable b{"b", {"t", "q_exit"}, {{0, 1, 2}, {12, 24, NAN}}, {}};
  const SeriesTable m = meanOverRuns({a, b}, "q_exit", 2, "mean");
  EXPECT_EQ(m.columns, (std::vector<std::string>{"t", "q_exit", "q_exit_err"}));
  ASSERT_EQ(m.rows(), 2u);  // rows 0 and 2
  EXPECT_DOUBLE_EQ(m.values[1][0], 11);
  EXPECT_NEAR(m.values[2][0], std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.values[1][1], 30);  // NaN ignored
  EXPECT_DOUBLE_EQ(m.values[2][1], 0);
}

TEST(Figures, SetOverridesReachEveryFrozenSceneAndUnknownKeysAreRefused) {
  FiguresContext ctx;
  ctx.scenesDir = std::string(SAWTOOTH_SOURCE_DIR) + "/scenes";
  ctx.outDir = "unused";  // planning writes nothing
  ctx.figures = {"fig7", "fig8"};
  ctx.sets = {"container.gap=7.2 mm"};
  planFigures(ctx);
  ASSERT_EQ(ctx.sweeps.size(), 2u);
  for (const auto& [stem, s] : ctx.sweeps) EXPECT_NE(s.plan.frozenText.find("\"gap\": 0.0072"), std::string::npos) << stem;
  FiguresContext bad = ctx;
  bad.sweeps.clear();
  bad.sets = {"container.gapp=7.2 mm"};
  EXPECT_THROW(planFigures(bad), SceneError);
}

// A Fig. 7 sweep of two plate frictions x two seeds whose q is one level before t = 10 s and another
// after: the early window [3 s, 6 s] reads the first level, the main window [15 s, end] the second
// (its aggregate row). The change over mu in [0, 1] is then, by hand, the difference of the two points'
// means: early (40 + 42) / 2 - (60 + 62) / 2 = -20 points, main (79 + 80) / 2 - (80 + 81) / 2 = -1.
TEST(Figures, TheEarlyWindowMeasuresTheSameRunsOverTheirEarlierWindow) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sawtooth_figures_early_window";
  fs::remove_all(dir);
  FigureSweep s;
  s.stem = "fig7_plate_friction";
  s.plan.outDir = dir.string();
  s.plan.spec.averageFrom = 15;
  s.plan.spec.earlyFrom = 3;
  s.plan.spec.earlyTo = 6;
  const struct {
    const char* mu;
    int seed;
    double early, plateau;
  } runs[] = {{"0", 1, 60, 80}, {"0", 2, 62, 81}, {"1", 1, 40, 79}, {"1", 2, 42, 80}};
  for (const auto& r : runs) {
    SweepRun run;
    run.folder = std::string("plate_friction=") + r.mu + "_seed" + std::to_string(r.seed);
    run.axisValues = {r.mu};
    run.seed = static_cast<std::uint64_t>(r.seed);
    s.plan.runs.push_back(run);
    fs::create_directories(dir / run.folder);
    std::ofstream csv(dir / run.folder / "series.csv");
    csv << "t,q,dx_cm\n";
    for (int i = 0; i <= 60; ++i) csv << 0.5 * i << "," << (0.5 * i < 10 ? r.early : r.plateau) << ",0.01\n";
    RunSummary row;
    row.status = "completed";
    row.qMean = r.plateau;
    row.axisValues = run.axisValues;
    s.rows.push_back(row);
  }
  FiguresContext ctx;
  ctx.sweeps[s.stem] = s;
  const auto main = measureClaims(ctx), early = measureClaims(ctx, ClaimWindow::early);
  ASSERT_TRUE(main.count("plate_friction") && early.count("plate_friction"));
  EXPECT_NEAR(main.at("plate_friction").quantities.at(0).second.value, -1, 1e-9);
  EXPECT_NEAR(early.at("plate_friction").quantities.at(0).second.value, -20, 1e-9);
  EXPECT_EQ(main.at("plate_friction").windowText, "[15 s, end]");
  EXPECT_EQ(early.at("plate_friction").windowText, "[3 s, 6 s]");
  EXPECT_EQ(early.at("plate_friction").window, ClaimWindow::early);

  // Judged by the same rule (within +-5 points): the early window's -20 lies wholly outside.
  const ClaimsFile file = readClaimsFile(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/claims.yaml");
  const std::vector<ClaimResult> r = judgeClaims(file, main, early);
  const Table t = earlyWindowsTable(r);
  ASSERT_EQ(t.rows.size(), 1u);
  // The main window's -1 +- 0.71 (SE of the slope through four points with residuals +-0.5) has its
  // 90 % interval (t = 2.92, 2 dof) inside +-5: agrees. The earlier report (disagrees) read the early
  // window, so the window, not the margin, changed the verdict.
  const Table changes = ruleChangesTable(r);
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i].claim->id != "plate_friction") continue;
    EXPECT_EQ(r[i].earlyJudgement.verdict, Verdict::disagrees);
    EXPECT_EQ(r[i].judgement.verdict, Verdict::agrees);
    EXPECT_EQ(changes.rows[i].back().text, "the window: disagrees over [3 s, 6 s], agrees over [15 s, end]");
  }
  EXPECT_EQ(t.rows[0][1].text, "[3 s, 6 s]");

  // A sweep without an early window measures nothing over one.
  ctx.sweeps[s.stem].plan.spec.earlyTo = 0;
  EXPECT_TRUE(measureClaims(ctx, ClaimWindow::early).empty());
  EXPECT_TRUE(earlyWindowsTable(judgeClaims(file, main, {})).rows.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saw
