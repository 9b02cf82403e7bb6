// The sensitivity study: plan-file validation (file, key and line in every message), the expansion into
// points, the statistic read from a claim's measured text, and, through the binary, --dry-run's list, a
// tiny study that writes its report, resumes without rerunning and reports a refused value as not run,
// and the point records that carry a finished point into a study folder without its runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/scene/claims_reader.h"
#include "app/scene/sensitivity_plan_reader.h"
#include "app/studies/sensitivity_points.h"
#include "app/studies/sensitivity_report.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

const char* kMinimalPlan =
    "setting: {set: [\"solver.dt=1e-5 s\"]}\n"
    "claims: {plate_friction: [fig7]}\n"
    "parameters:\n"
    "  gap: {reason: r, keys: [container.gap], baseline: 6.6 mm, values: [6.6 mm, 7.2 mm]}\n";

// The SceneError of a plan text, or a failure when it is accepted.
SceneError planError(const std::string& text) {
  try {
    readSensitivityPlanFromString(text, "plan.yaml", false, figureSceneTable());
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return SceneError("", 0, 0, "", "", "");
}

TEST(SensitivityPlan, ErrorsNameFileKeyAndLine) {
  SceneError e = planError(std::string(kMinimalPlan) + "crosss: []\n");
  EXPECT_EQ(e.file, "plan.yaml");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.keyPath, "crosss");
  e = planError("setting: {}\nclaims: {plate_friction: [fig7]}\nparameters:\n  gap: {keys: [container.gap], baseline: 1, values: [1, 2]}\n");
  EXPECT_EQ(e.keyPath, "parameters.gap.reason");
  EXPECT_EQ(e.line, 4);
  e = planError("setting: {}\nclaims: {plate_friction: [fig7]}\nparameters:\n  gap:\n    reason: r\n    values: [1, 2]\n");
  EXPECT_EQ(e.keyPath, "parameters.gap.values[0]");  // plain values need keys:
  EXPECT_EQ(e.line, 6);
  e = planError("setting: {}\nclaims: {saturation: [fig7]}\nparameters: {}\n");
  EXPECT_EQ(e.keyPath, "claims.saturation");  // saturation reads the Fig. 2-4 runs
  EXPECT_NE(std::string(e.what()).find("fig2_horizontal"), std::string::npos) << e.what();
  e = planError("setting: {}\nclaims: {plate_friction: [fig7]}\nparameters:\n"
                "  law: {reason: r, values: [{value: a}, {value: b}]}\n");
  EXPECT_EQ(e.keyPath, "parameters.law.values");  // two baselines
  e = planError(std::string(kMinimalPlan) + "cross: [[gap, tangential]]\n");
  EXPECT_EQ(e.keyPath, "cross[0]");
  EXPECT_EQ(e.line, 5);
  e = planError("setting: {scenes: {fig9: {seeds: 3}}}\nclaims: {plate_friction: [fig7]}\nparameters: {}\n");
  EXPECT_EQ(e.keyPath, "setting.scenes.fig9");
  EXPECT_EQ(e.line, 1);
}

// The plan is read with the scene key table: a misspelt key, at any depth, is named with its file, line and
// column and the nearest key of its map; a bad value in the quick: setting is refused without --quick too.
TEST(SensitivityPlan, AMisspeltKeyNamesItsPositionAndTheNearestKey) {
  SceneError e = planError("setting: {set: []}\nclaims: {plate_friction: [fig7]}\nparameters:\n"
                           "  gap:\n    reasn: r\n    keys: [container.gap]\n    baseline: 1\n    values: [1, 2]\n");
  EXPECT_EQ(e.file, "plan.yaml");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.column, 5);
  EXPECT_EQ(e.keyPath, "parameters.gap.reasn");
  EXPECT_EQ(e.note, "did you mean 'reason'?");
  e = planError("setting:\n  scenes:\n    fig5_kappa: {seeds: 3, averge_from: 4 s}\nclaims: {plate_friction: [fig7]}\n"
                "parameters: {}\n");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.column, 28);
  EXPECT_EQ(e.keyPath, "setting.scenes.fig5_kappa.averge_from");
  EXPECT_EQ(e.note, "did you mean 'average_from'?");
  e = planError(std::string(kMinimalPlan) + "confirm: {sett: []}\n");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.keyPath, "confirm.sett");
  EXPECT_EQ(e.note, "did you mean 'set'?");
  e = planError("setting: {}\nclaims: {plate_frictoin: [fig7]}\nparameters: {}\n");
  EXPECT_EQ(e.keyPath, "claims.plate_frictoin");
  EXPECT_EQ(e.note, "did you mean 'plate_friction'?");
  e = planError(std::string(kMinimalPlan) + "quick: {scenes: {fig8_continuous: {seeds: 0}}}\n");
  EXPECT_EQ(e.keyPath, "quick.scenes.fig8_continuous.seeds");
  EXPECT_EQ(e.line, 5);
}

TEST(SensitivityPlan, ShippedPlanReadsAndExpands) {
  for (bool quick : {false, true}) {
    const SensitivityPlan p = readSensitivityPlan(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/sensitivity.yaml", quick, figureSceneTable());
    // Every claim of scenes/claims.yaml that the figure runs measure (wall_friction compares two points).
    EXPECT_EQ(p.claims.size(), p.claimsFile.claims.size() - 1);
    for (const std::string& id : p.claims) EXPECT_NE(p.claimsFile.find(id), nullptr) << id;
    ASSERT_GE(p.parameters.size(), 8u);
    for (const SensitivityParameter& q : p.parameters) EXPECT_FALSE(q.reason.empty()) << q.name;
    for (const auto& [stem, s] : p.setting.scenes) EXPECT_GE(s.seeds, quick ? 2 : 3) << stem;
  }
}

TEST(SensitivityPoints, BaselineThenOneAtATimeThenCrosses) {
  const SensitivityPlan p = readSensitivityPlanFromString(
      std::string(kMinimalPlan) + "  law: {reason: r, values: [{value: a}, {value: b, set: [x=1]}, {value: c, set: [x=2]}]}\n"
                                  "cross: [[gap, law]]\n",
      "plan.yaml", false, figureSceneTable());
  const std::vector<SensitivityPoint> pts = expandSensitivityPoints(p, {});
  std::vector<std::string> folders;
  for (const SensitivityPoint& s : pts) folders.push_back(s.folder);
  EXPECT_EQ(folders, (std::vector<std::string>{"baseline", "gap=7.2_mm", "law=b", "law=c", "gap=7.2_mm+law=b",
                                               "gap=7.2_mm+law=c"}));
  EXPECT_EQ(pts[4].sets, (std::vector<std::string>{"container.gap=7.2 mm", "x=1"}));
  EXPECT_TRUE(pts[4].crossed);
  EXPECT_EQ(expandSensitivityPoints(p, {"law"}).size(), 3u);  // the cross needs both
  EXPECT_THROW(expandSensitivityPoints(p, {"gapp"}), std::invalid_argument);
}

// A point's claim is judged on its quantities by the rule of scenes/claims.yaml; the statistic its table
// shows is the rule's first quantity (the log ratio for a ratio rule), with the rule's interval.
TEST(SensitivityReport, PointClaimsAreJudgedOnTheirQuantities) {
  const ClaimsFile claims = readClaimsFile(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/claims.yaml");
  const PaperClaim& plate = *claims.find("plate_friction");  // within ±5 points, 90 % interval
  const stats::Quantity flat{0.5, 0.5, 12, "percentage points", 10}, steep{-20.5, 3.1, 12, "percentage points", 10};
  const PointClaim a = judgePointClaim(plate, {{"plate_friction_change", flat}}, "");
  EXPECT_EQ(a.verdict, Verdict::agrees);
  EXPECT_TRUE(a.stat.ok);
  EXPECT_DOUBLE_EQ(a.stat.value, 0.5);
  EXPECT_NEAR(a.interval.hi - a.interval.lo, 2 * 1.812 * 0.5, 1e-3);  // t_{0.95, 10} = 1.812
  EXPECT_EQ(judgePointClaim(plate, {{"plate_friction_change", steep}}, "").verdict, Verdict::disagrees);
  const PointClaim none = judgePointClaim(plate, {}, "");
  EXPECT_EQ(none.verdict, Verdict::not_measured);
  EXPECT_FALSE(none.stat.ok);
  const PaperClaim& growth = *claims.find("growth_same");
  const stats::Quantity h{73, 2.5, 3, "percentage points", 2}, v{22, 1.4, 3, "percentage points", 2};
  const PointClaim g = judgePointClaim(growth, {{"growth_horizontal", h}, {"growth_vertical", v}}, "");
  EXPECT_EQ(g.verdict, Verdict::disagrees);
  EXPECT_NEAR(g.stat.value, std::log(73.0 / 22.0), 1e-12);
}

// wall_friction compares two points of the study: <q>_t of horizontal shaking at wall friction 0.6 minus at
// 0.1, within ±5 points. Equal values agree; 20 points apart disagree.
TEST(SensitivityReport, WallFrictionIsJudgedBetweenTheTwoWallFrictionPoints) {
  const SensitivityPlan plan = readSensitivityPlanFromString(kMinimalPlan, "plan.yaml", false, figureSceneTable());
  std::vector<SensitivityPoint> points(2);
  points[0].folder = "wall_friction=0.1";
  points[1].folder = "wall_friction=0.6";
  const auto verdictFor = [&](double q06) {
    std::vector<PointResult> results(2);
    for (int i = 0; i < 2; ++i) {
      results[i].point = &points[i];
      PointClaim c = pointClaimOf(Verdict::agrees, "");
      c.quantities = {{"q_horizontal", stats::meanOf({i ? q06 - 1 : 76.0, i ? q06 : 77.0, i ? q06 + 1 : 78.0}, "%")}};
      results[i].claims["horizontal_above_vertical"] = c;
    }
    const nlohmann::ordered_json j = sensitivityJson(plan, results);
    EXPECT_EQ(j["between_points"].size(), 1u);
    return j["between_points"][0]["verdict"].get<std::string>();
  };
  EXPECT_EQ(verdictFor(77), "agrees");
  EXPECT_EQ(verdictFor(97), "disagrees");
  EXPECT_EQ(verdictFor(81), "inconclusive");  // 4 ± 1.15 points: the 90 % interval reaches past 5
}

// Two claims of two figures and two parameters a, b of one value each besides the baseline.
const char* kTwoClaimsTwoParameters =
    "setting: {set: [\"solver.dt=1e-5 s\"]}\n"
    "claims: {plate_friction: [fig7], dx_sign: [fig3]}\n"
    "parameters:\n"
    "  a: {reason: r, values: [{value: base}, {value: x, set: [k=1]}]}\n"
    "  b: {reason: r, values: [{value: base}, {value: x, set: [k=2]}]}\n";

// cross: {auto: N} picks the N parameters with the largest one-at-a-time effect (in SE units) on the claims
// that disagree at the baseline, and only once every one-at-a-time point is finished.
TEST(SensitivityPoints, AutomaticCrossesPairTheParametersThatMoveTheDisagreeingClaimsMost) {
  const SensitivityPlan plan = readSensitivityPlanFromString(
      std::string(kTwoClaimsTwoParameters) +
      "  c: {reason: r, values: [{value: base}, {value: x, set: [k=3]}]}\n"
      "cross: {auto: 2}\n",
      "plan.yaml", false, figureSceneTable());
  EXPECT_EQ(plan.autoCross, 2);
  EXPECT_TRUE(plan.crosses.empty());
  const std::vector<SensitivityPoint> pts = expandSensitivityPoints(plan, {});
  ASSERT_EQ(pts.size(), 4u);  // no crossed point before the choice
  // plate_friction disagrees at the baseline (10 ± 1); a moves it 0.4 SE, b 7.1 SE, c 2.8 SE. dx_sign
  // agrees there, and a moves it most: it must not count.
  const double plate[] = {10, 10.5, 20, 14}, dx[] = {0, 50, 0, 0};
  std::vector<PointResult> results;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    PointResult r;
    r.point = &pts[i];
    r.runsDone = r.runsTotal = 4;
    r.claims["plate_friction"] = pointClaimOf(i == 0 ? Verdict::disagrees : Verdict::inconclusive, "", {true, plate[i], 1});
    r.claims["dx_sign"] = pointClaimOf(Verdict::agrees, "", {true, dx[i], 1});
    results.push_back(r);
  }
  EXPECT_EQ(chooseCrosses(plan, results), (std::vector<std::pair<std::string, std::string>>{{"b", "c"}}));
  // The crossed points run the disagreeing claim's figure only; with no claim disagreeing, every claim's.
  EXPECT_EQ(crossedClaims(plan, results), (std::set<std::string>{"plate_friction"}));
  EXPECT_EQ(figuresOfClaims(plan, crossedClaims(plan, results)), (std::vector<std::string>{"fig7"}));
  results[0].claims["plate_friction"].verdict = Verdict::agrees;
  EXPECT_EQ(figuresOfClaims(plan, crossedClaims(plan, results)), (std::vector<std::string>{"fig3", "fig7"}));
  results[0].claims["plate_friction"].verdict = Verdict::disagrees;
  results[2].runsDone = 3;  // b's point unfinished: no choice yet
  EXPECT_TRUE(chooseCrosses(plan, results).empty());
  const SceneError e = planError(std::string(kMinimalPlan) + "cross: {auto: 5}\n");
  EXPECT_EQ(e.keyPath, "cross.auto");
  EXPECT_NE(std::string(e.what()).find("2 to 4"), std::string::npos) << e.what();
}

// figures: restricts a parameter's points to some figures (a crossed point to the figures both of its
// parameters allow); cross: false keeps a parameter out of the automatic crosses however much it moves a
// claim.
TEST(SensitivityPoints, AParameterOfSomeFiguresRunsThemOnlyAndCanStayOutOfTheCrosses) {
  const SensitivityPlan plan = readSensitivityPlanFromString(
      std::string(kTwoClaimsTwoParameters) +
      "  w: {reason: r, figures: [fig7], cross: false, values: [{value: base}, {value: long, set: [k=3]}]}\n"
      "cross: [[a, w]]\n",
      "plan.yaml", false, figureSceneTable());
  EXPECT_EQ(plan.parameters[2].figures, (std::vector<std::string>{"fig7"}));
  EXPECT_FALSE(plan.parameters[2].autoCross);
  EXPECT_TRUE(plan.parameters[0].autoCross);
  const std::vector<SensitivityPoint> pts = expandSensitivityPoints(plan, {});
  ASSERT_EQ(pts.size(), 5u);  // baseline, a, b, w, a x w
  EXPECT_TRUE(pts[1].figures.empty());  // every figure
  EXPECT_EQ(pts[3].folder, "w=long");
  EXPECT_EQ(pts[3].figures, (std::vector<std::string>{"fig7"}));
  EXPECT_EQ(pts[4].figures, (std::vector<std::string>{"fig7"}));
  // w moves the disagreeing claim most (20 SE), then b (7.1) and a (0.4): an automatic pair is a x b.
  SensitivityPlan automatic = plan;
  automatic.crosses.clear();
  automatic.autoCross = 2;
  const double plate[] = {10, 10.5, 20, 38};
  std::vector<PointResult> results;
  for (std::size_t i = 0; i < 4; ++i) {
    PointResult r;
    r.point = &pts[i];
    r.runsDone = r.runsTotal = 4;
    r.claims["plate_friction"] = pointClaimOf(i == 0 ? Verdict::disagrees : Verdict::inconclusive, "", {true, plate[i], 1});
    results.push_back(r);
  }
  EXPECT_EQ(chooseCrosses(automatic, results), (std::vector<std::pair<std::string, std::string>>{{"a", "b"}}));
  // w does not run dx_sign's figure, so its point leaves no measurement of dx_sign outstanding.
  for (std::size_t i = 0; i < 3; ++i) results[i].claims["dx_sign"] = pointClaimOf(Verdict::disagrees, "", {true, 1, 1});
  const fs::path plots = fs::temp_directory_path() / ("sawtooth_sens_figures_" + std::to_string(getpid()));
  const std::string report = sensitivityReport(automatic, results, "out", "rec", plots.string(), "s/");
  fs::remove_all(plots);
  EXPECT_EQ(report.find("Measured at"), std::string::npos) << report;
  EXPECT_NE(report.find("- **dx_sign** (baseline: disagrees). Disagrees at every one of the 3 points measured. No setting"),
            std::string::npos) << report;
  // quick: replaces a value's set: under --quick (a 30 s window would dwarf a smoke run).
  const std::string withQuick = "setting: {set: []}\nquick: {set: []}\nclaims: {plate_friction: [fig7]}\nparameters:\n"
                                "  w: {reason: r, values: [{value: base}, {value: long, set: [k=30], quick: [k=1]}]}\n";
  EXPECT_EQ(readSensitivityPlanFromString(withQuick, "plan.yaml", false, figureSceneTable()).parameters[0].values[1].sets,
            (std::vector<std::string>{"k=30"}));
  EXPECT_EQ(readSensitivityPlanFromString(withQuick, "plan.yaml", true, figureSceneTable()).parameters[0].values[1].sets,
            (std::vector<std::string>{"k=1"}));
  for (const char* bad : {"figures: [fig9]", "figures: []", "cross: maybe"}) {
    const SceneError e = planError(std::string(kMinimalPlan).substr(0, std::string(kMinimalPlan).find("values")) + bad +
                                   ", " + std::string(kMinimalPlan).substr(std::string(kMinimalPlan).find("values")));
    EXPECT_NE(std::string(e.what()).find(std::string("parameters.")), std::string::npos) << bad << ": " << e.what();
  }
}

// A point that measures only some claims (a crossed point runs the disagreeing claims' figures) is not
// counted where every claim agrees; it is listed apart with the claims it leaves open.
TEST(SensitivityReport, PointMeasuringSomeClaimsIsListedApart) {
  const SensitivityPlan plan = readSensitivityPlanFromString(
      "setting: {set: [\"solver.dt=1e-5 s\"]}\n"
      "claims: {plate_friction: [fig7], dx_sign: [fig3]}\n"
      "parameters:\n"
      "  a: {reason: r, values: [{value: base}, {value: x, set: [k=1]}, {value: y, set: [k=2]}]}\n",
      "plan.yaml", false, figureSceneTable());
  const std::vector<SensitivityPoint> pts = expandSensitivityPoints(plan, {});
  ASSERT_EQ(pts.size(), 3u);
  std::vector<PointResult> results(3);
  for (std::size_t i = 0; i < 3; ++i) {
    results[i].point = &pts[i];
    results[i].runsDone = results[i].runsTotal = 4;
    results[i].claims["plate_friction"] = pointClaimOf(Verdict::agrees, "", {true, 10, 1});
    if (i != 1) results[i].claims["dx_sign"] = pointClaimOf(Verdict::agrees, "", {true, 5, 1});
  }
  results[2].claims["dx_sign"].verdict = Verdict::disagrees;
  const fs::path plots = fs::temp_directory_path() / ("sawtooth_sens_partial_" + std::to_string(getpid()));
  const std::string report = sensitivityReport(plan, results, "out", "rec", plots.string(), "s/");
  fs::remove_all(plots);
  EXPECT_NE(report.find("Every claim agrees at: the baseline (paper_common).\n"), std::string::npos) << report;
  EXPECT_NE(report.find("Every claim measured agrees at: a = x (not measured there: dx_sign).\n"), std::string::npos)
      << report;
  EXPECT_EQ(report.find("a = y (not measured"), std::string::npos) << report;  // measured both; one disagrees
  // A claim with one verdict everywhere says so; otherwise each verdict's points are listed.
  EXPECT_NE(report.find("- **plate_friction** (baseline: agrees). Agrees at every one of the 3 points measured."),
            std::string::npos) << report;
  EXPECT_NE(report.find("- **dx_sign** (baseline: agrees). Agrees at: the baseline (paper_common). Disagrees at: a = y."),
            std::string::npos) << report;
}

// Confirmation points: the baseline with the changed claims' figures, and each finished point whose verdict of a claim
// differs from the baseline's, with that claim's figures only; a claim still missing changes nothing.
TEST(SensitivityPoints, ConfirmationsAreTheBaselineAndThePointsWhereAVerdictChanged) {
  const SensitivityPlan plan = readSensitivityPlanFromString(
      "setting: {set: [\"solver.dt=1e-5 s\"]}\n"
      "claims: {plate_friction: [fig7], kappa_trend: [fig5, fig6]}\n"
      "parameters:\n"
      "  a: {reason: r, values: [{value: base}, {value: x, set: [k=1]}, {value: y, set: [k=2]}]}\n"
      "confirm: {set: [\"solver.dt=2e-6 s\"]}\n",
      "plan.yaml", false, figureSceneTable());
  ASSERT_TRUE(plan.confirm);
  EXPECT_EQ(plan.confirmSets, (std::vector<std::string>{"solver.dt=2e-6 s"}));
  const std::vector<SensitivityPoint> pts = expandSensitivityPoints(plan, {});
  ASSERT_EQ(pts.size(), 3u);
  std::vector<std::map<std::string, Verdict>> verdicts = {
      {{"plate_friction", Verdict::disagrees}, {"kappa_trend", Verdict::disagrees}},
      {{"plate_friction", Verdict::agrees}},                                       // a = x: plate friction changed; kappa_trend missing
      {{"plate_friction", Verdict::disagrees}, {"kappa_trend", Verdict::disagrees}}};  // a = y: nothing changed
  const std::vector<SensitivityPoint> c = confirmationPoints(plan, pts, verdicts);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].folder, "confirm/baseline");
  EXPECT_EQ(c[0].figures, (std::vector<std::string>{"fig7"}));  // the changed claims' figures
  EXPECT_EQ(c[1].folder, "confirm/a=x");
  EXPECT_EQ(c[1].figures, (std::vector<std::string>{"fig7"}));
  EXPECT_EQ(c[1].sets, (std::vector<std::string>{"k=1"}));
  EXPECT_TRUE(c[1].confirm);
  verdicts[1]["plate_friction"] = Verdict::disagrees;
  EXPECT_TRUE(confirmationPoints(plan, pts, verdicts).empty());  // nothing changed: not even the baseline
  SensitivityPlan without = plan;
  without.confirm = false;
  verdicts[1]["plate_friction"] = Verdict::agrees;
  EXPECT_TRUE(confirmationPoints(without, pts, verdicts).empty());
  // The report puts a confirmation beside the study's verdict and says when they differ.
  std::vector<SensitivityPoint> all = pts;
  all.insert(all.end(), c.begin(), c.end());
  const auto result = [](const SensitivityPoint& p, Verdict verdict, double stat) {
    PointResult r;
    r.point = &p;
    r.runsDone = r.runsTotal = 4;
    r.claims["plate_friction"] = pointClaimOf(verdict, "", {true, stat, 1}, "Δ over the range = " + std::to_string(stat) +
                                                                   " ± 1.0 (SE), mean <q>_t = 40.0 %");
    return r;
  };
  const std::vector<PointResult> results = {
      result(all[0], Verdict::disagrees, -30), result(all[1], Verdict::agrees, -2), result(all[2], Verdict::disagrees, -29),
      result(all[3], Verdict::disagrees, -31), result(all[4], Verdict::disagrees, -25)};
  const fs::path plots = fs::temp_directory_path() / ("sawtooth_sensitivity_confirm_" + std::to_string(getpid()));
  const std::string report = sensitivityReport(plan, results, "study", "records", plots.string(), "p/");
  fs::remove_all(plots);
  // The confirmations sit beside the study's verdicts; the claim's table gives the statistic and its SE.
  EXPECT_NE(report.find("| a = x | plate_friction | -2 ± 1 | agrees | -25 ± 1 | disagrees | **no** |"), std::string::npos)
      << report;
  EXPECT_NE(report.find("| the baseline (paper_common) | plate_friction | -30 ± 1 | disagrees | -31 ± 1 | disagrees | yes |"),
            std::string::npos) << report;
  EXPECT_NE(report.find("| (baseline) | paper_common | -30 | 1 | n/a | – | **disagrees** |"), std::string::npos) << report;
  // The tables of the claims hold the grid's points only.
  EXPECT_EQ(report.find("| (baseline) | paper_common | -31"), std::string::npos) << report;
  // "Where each claim holds" gives the production setting's verdicts, and an agreement they overturn makes no
  // setting that holds: a = x agrees at the study's setting only.
  EXPECT_NE(report.find("At the production setting (\"Confirmation\" below): the baseline (paper_common) disagrees; "
                        "a = x disagrees (agrees at the study's setting)."),
            std::string::npos) << report;
  EXPECT_NE(report.find("No setting of the study makes it hold"), std::string::npos) << report;
  EXPECT_EQ(report.find("If the paper's runs satisfied it"), std::string::npos) << report;
}

// --- through the binary -----------------------------------------------------------------------------

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sawtooth_sensitivity_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A plan of two points (and one refused), each the Fig. 7 runs of 20 beads in a 2-tooth cell for a few
// milliseconds: seconds in all.
fs::path writeTinyPlan(const fs::path& d) {
  const bool sanitizer = std::getenv("SAWTOOTH_SANITIZER_BUILD") != nullptr;
  const std::string duration = sanitizer ? "0.004 s" : "0.02 s";
  std::ofstream(d / "plan.yaml")
      << "setting:\n  set: [\"solver.dt=1e-5 s\", \"solver.stiffness_cap=2e7 Pa\", \"container.teeth=2\", "
         "\"container.height=8 cm\", \"species.steel.count=10\", \"species.plastic.count=10\", "
         "\"solver.settle_time=0.005 s\", \"solver.duration=" << duration << "\"]\n"
         "  scenes:\n    fig7_plate_friction:\n      seeds: 2\n      average_from: 0 s\n"
         "      vary: {plate_friction: {keys: [\"species[*].plate_friction.static\", "
         "\"species[*].plate_friction.dynamic\"], values: [0, 1.0]}}\n"
         "claims: {plate_friction: [fig7]}\n"
         "parameters:\n"
         "  gap: {reason: r, keys: [container.gap], baseline: 6.6 mm, values: [6.6 mm, 7.2 mm]}\n"
         "  law: {reason: r, values: [{value: paper}, {value: bogus, set: [\"model.tangential=no_such_law\"]}]}\n";
  return d / "plan.yaml";
}

// The tiny plan with two runnable parameters crossed automatically.
void writeTinyAutoCrossPlan(const fs::path& d) {
  writeTinyPlan(d);
  std::ofstream(d / "plan.yaml", std::ios::app)
      << "  height: {reason: r, keys: [container.height], baseline: 8 cm, values: [8 cm, 9 cm]}\n"
         "cross: {auto: 2}\n";
}

int sawtooth(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(SAWTOOTH_BINARY) + " sensitivity " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string common(const fs::path& d, const std::string& study = "study") {
  return "'" + (d / "plan.yaml").string() + "' --out '" + (d / study).string() + "' --report '" +
         (d / "SENSITIVITY.md").string() + "' --scenes '" + SAWTOOTH_SOURCE_DIR + "/scenes' --jobs 2";
}

TEST(SensitivityStudy, DryRunListsEveryRunAndRunsNothing) {
  const fs::path d = tempDir("dry");
  writeTinyPlan(d);
  ASSERT_EQ(sawtooth(common(d) + " --dry-run", d / "out.txt"), 0) << readAll(d / "out.txt");
  const std::string out = readAll(d / "out.txt");
  // baseline and gap=7.2 mm: 2 plate-friction values x 2 seeds each; law=bogus is not run.
  for (const char* run : {"baseline/runs/fig7_plate_friction/plate_friction=0_seed1",
                          "baseline/runs/fig7_plate_friction/plate_friction=1.0_seed2",
                          "gap=7.2_mm/runs/fig7_plate_friction/plate_friction=1.0_seed1"})
    EXPECT_NE(out.find(run), std::string::npos) << run << "\n" << out;
  EXPECT_NE(out.find("3 points, 8 runs (8 to run)"), std::string::npos) << out;
  EXPECT_NE(out.find("CPU-hours"), std::string::npos) << out;
  EXPECT_NE(out.find("not run: law=bogus"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "study/baseline"));
}

TEST(SensitivityStudy, TinyStudyWritesReportResumesAndReportsRefusedValues) {
  const fs::path d = tempDir("tiny");
  writeTinyPlan(d);
  ASSERT_EQ(sawtooth(common(d), d / "first.txt"), 0) << readAll(d / "first.txt");
  const std::string report = readAll(d / "SENSITIVITY.md");
  EXPECT_NE(report.find("## Claim plate_friction"), std::string::npos) << report;
  EXPECT_NE(report.find("| gap | 7.2 mm |"), std::string::npos) << report;
  EXPECT_NE(report.find("law=bogus: not run: "), std::string::npos) << report;
  EXPECT_NE(report.find("model.tangential"), std::string::npos) << report;  // the reader's reason
  EXPECT_TRUE(report.find("Agrees at:") != std::string::npos || report.find(" at every one of the ") != std::string::npos)
      << report;
  const fs::path runJson = d / "study/baseline/runs/fig7_plate_friction/plate_friction=0_seed1/run.json";
  ASSERT_TRUE(fs::exists(runJson));
  const auto written = fs::last_write_time(runJson);
  // An existing study is refused without --resume, and resumed with it, reusing every finished run.
  EXPECT_EQ(sawtooth(common(d), d / "again.txt"), 2) << readAll(d / "again.txt");
  ASSERT_EQ(sawtooth(common(d) + " --resume", d / "resume.txt"), 0) << readAll(d / "resume.txt");
  EXPECT_EQ(fs::last_write_time(runJson), written);
  EXPECT_NE(readAll(d / "resume.txt").find("0 completed"), std::string::npos) << readAll(d / "resume.txt");
  fs::remove_all(d);
}

// The table rows of a report ("| gap | 7.2 mm | ... |"), which must not depend on where the results came from.
std::string claimRows(const std::string& report) {
  std::istringstream in(report);
  std::string line, rows;
  while (std::getline(in, line))
    if (line.rfind("| gap |", 0) == 0 || line.rfind("| (baseline) |", 0) == 0) rows += line + "\n";
  return rows;
}

TEST(SensitivityStudy, FinishedPointsAreRecordedAndNotRunAgainInAFreshStudyFolder) {
  const fs::path d = tempDir("records");
  writeTinyPlan(d);
  ASSERT_EQ(sawtooth(common(d), d / "first.txt"), 0) << readAll(d / "first.txt");
  const std::string first = readAll(d / "SENSITIVITY.md");
  // Each finished point is recorded next to the report as soon as its last run completes.
  const fs::path records = d / "sensitivity/points";
  ASSERT_TRUE(fs::exists(records / "baseline.json")) << readAll(d / "first.txt");
  ASSERT_TRUE(fs::exists(records / "gap=7.2_mm.json"));
  EXPECT_FALSE(fs::exists(records / "law=bogus.json"));  // refused: nothing ran
  EXPECT_NE(readAll(d / "first.txt").find("point gap=7.2_mm finished; recorded in"), std::string::npos);
  // A checkout without the run folders (another --out, as a fresh clone has no outputs/): nothing runs,
  // and the report's tables are those of the first study, read from the records.
  const std::string other = common(d, "elsewhere");
  ASSERT_EQ(sawtooth(other, d / "second.txt"), 0) << readAll(d / "second.txt");
  EXPECT_NE(readAll(d / "second.txt").find("0 one-at-a-time runs"), std::string::npos) << readAll(d / "second.txt");
  const std::string second = readAll(d / "SENSITIVITY.md");
  ASSERT_FALSE(claimRows(first).empty()) << first;
  EXPECT_EQ(claimRows(second), claimRows(first));
  EXPECT_NE(second.find("2 of them read from their records"), std::string::npos) << second;
  // A record keeps quantities, not verdicts: the rule of scenes/claims.yaml judges them again when the report
  // is written, and a record made under another rule says so.
  {
    nlohmann::json rec = nlohmann::json::parse(readAll(records / "gap=7.2_mm.json"));
    ASSERT_TRUE(rec["claims"]["plate_friction"]["quantities"].contains("plate_friction_change")) << rec.dump(2);
    rec["claims"]["plate_friction"]["quantities"]["plate_friction_change"] =
        {{"value", 40.0}, {"se", 0.5}, {"n", 4}, {"dof", 2}, {"unit", "percentage points"}};
    rec["claims"]["plate_friction"]["rule"] = "an older rule";
    rec["claims"]["plate_friction"]["verdict"] = "agrees";
    std::ofstream(records / "gap=7.2_mm.json") << rec.dump(2);
    ASSERT_EQ(sawtooth(common(d, "elsewhere") + " --report-only", d / "other.txt"), 0) << readAll(d / "other.txt");
    const std::string report = readAll(d / "SENSITIVITY.md");
    EXPECT_NE(report.find("| gap | 7.2 mm | 40 | 0.5 | "), std::string::npos) << report;
    EXPECT_NE(report.find("| **disagrees** | the record's rule: agrees |"), std::string::npos) << report;
    EXPECT_NE(report.find("judged by the rule \"an older rule\""), std::string::npos) << report;
    EXPECT_TRUE(fs::exists(d / "SENSITIVITY.json"));
    const nlohmann::json twin = nlohmann::json::parse(readAll(d / "SENSITIVITY.json"));
    EXPECT_EQ(twin["claims"][0]["id"], "plate_friction");
  }
  // A study whose runs were finished before records existed records them before it runs anything.
  fs::remove(records / "baseline.json");
  ASSERT_EQ(sawtooth(common(d) + " --resume --only gap --jobs 1", d / "resumed.txt"), 0) << readAll(d / "resumed.txt");
  EXPECT_TRUE(fs::exists(records / "baseline.json")) << readAll(d / "resumed.txt");
  // A pass limited by --only still writes the whole plan's report: the points it did not run are in it.
  EXPECT_NE(readAll(d / "SENSITIVITY.md").find("law=bogus: not run: "), std::string::npos) << readAll(d / "SENSITIVITY.md");
  // A record whose key differs (another program version hashes its scene text differently) but whose
  // recorded scenes are the plan's is the same runs: it is kept, and nothing runs.
  {
    std::string text = readAll(records / "gap=7.2_mm.json");
    const std::size_t at = text.find("\"key\": \"");
    ASSERT_NE(at, std::string::npos) << text;
    text[at + 9] = text[at + 9] == '0' ? '1' : '0';
    std::ofstream(records / "gap=7.2_mm.json") << text;
  }
  fs::remove_all(d / "elsewhere");
  ASSERT_EQ(sawtooth(other, d / "kept.txt"), 0) << readAll(d / "kept.txt");
  const std::string kept = readAll(d / "kept.txt");
  EXPECT_NE(kept.find("gap=7.2_mm.json kept: the same runs"), std::string::npos) << kept;
  EXPECT_NE(kept.find("0 one-at-a-time runs"), std::string::npos) << kept;
  // A record of other runs (a recorded scene value differs from the plan's) is stale: the point runs again.
  {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(readAll(records / "gap=7.2_mm.json"));
    ASSERT_TRUE(j.contains("scenes")) << j.dump();
    for (auto& [stem, scene] : j["scenes"].items()) scene["container"]["gap"] = 0.0073;
    std::ofstream(records / "gap=7.2_mm.json") << j.dump(2);
  }
  fs::remove_all(d / "elsewhere");
  ASSERT_EQ(sawtooth(other, d / "third.txt"), 0) << readAll(d / "third.txt");
  const std::string third = readAll(d / "third.txt");
  EXPECT_NE(third.find("stale record"), std::string::npos) << third;
  EXPECT_NE(third.find("container.gap: recorded 0.0073, planned 0.0072"), std::string::npos) << third;
  EXPECT_NE(third.find("4 one-at-a-time runs"), std::string::npos) << third;  // gap=7.2 mm's 2 values x 2 seeds
  // A file that is not a record is an error naming it, not a silent rerun.
  std::ofstream(records / "baseline.json") << "{\"format\": 7}";
  EXPECT_EQ(sawtooth(other + " --dry-run", d / "fourth.txt"), 2) << readAll(d / "fourth.txt");
  EXPECT_NE(readAll(d / "fourth.txt").find("baseline.json: expected a point record"), std::string::npos)
      << readAll(d / "fourth.txt");
  fs::remove_all(d);
}

TEST(SensitivityStudy, APointWhoseVerdictChangedIsConfirmedAtTheConfirmSetting) {
  const fs::path d = tempDir("confirm");
  writeTinyPlan(d);
  // The confirm setting: the study's with half the time step (as the production setting refines the fast one).
  std::ofstream(d / "plan.yaml", std::ios::app)
      << "confirm: {set: [\"solver.dt=5e-6 s\", \"solver.stiffness_cap=2e7 Pa\", \"container.teeth=2\", "
         "\"container.height=8 cm\", \"species.steel.count=10\", \"species.plastic.count=10\", "
         "\"solver.settle_time=0.005 s\", \"solver.duration=0.02 s\"]}\n";
  ASSERT_EQ(sawtooth(common(d), d / "first.txt"), 0) << readAll(d / "first.txt");
  // Runs of 20 beads for milliseconds change no verdict, so nothing is confirmed ...
  EXPECT_NE(readAll(d / "first.txt").find("0 confirmation runs"), std::string::npos) << readAll(d / "first.txt");
  EXPECT_NE(readAll(d / "SENSITIVITY.md").find("Nothing to confirm"), std::string::npos);
  // ... until a point's record says its verdict differs from the baseline's (the records decide in a study
  // folder without the runs): that point (its Fig. 7 runs) and the baseline run again at the confirm setting.
  const fs::path rec = d / "sensitivity/points/gap=7.2_mm.json";
  const nlohmann::json base = nlohmann::json::parse(readAll(d / "sensitivity/points/baseline.json"));
  const std::string atBase = base["claims"]["plate_friction"]["verdict"];
  ASSERT_TRUE(atBase == "agrees" || atBase == "disagrees" || atBase == "inconclusive") << atBase;
  // A change of 40 ± 0.5 points lies outside ±5 points; none at all inside.
  const std::string flipped = atBase == "disagrees" ? "agrees" : "disagrees";
  nlohmann::json point = nlohmann::json::parse(readAll(rec));
  point["claims"]["plate_friction"]["quantities"]["plate_friction_change"] =
      {{"value", flipped == "agrees" ? 0.0 : 40.0}, {"se", flipped == "agrees" ? 0.0 : 0.5}, {"n", 4}, {"dof", 2},
       {"unit", "percentage points"}};
  std::ofstream(rec) << point.dump(2);
  ASSERT_EQ(sawtooth(common(d, "elsewhere"), d / "second.txt"), 0) << readAll(d / "second.txt");
  const std::string log = readAll(d / "second.txt");
  EXPECT_NE(log.find("to confirm at the confirm setting: confirm/baseline, confirm/gap=7.2_mm"), std::string::npos) << log;
  EXPECT_NE(log.find("8 confirmation runs"), std::string::npos) << log;  // 2 points x 2 values x 2 seeds
  EXPECT_TRUE(fs::exists(d / "sensitivity/points/confirm/gap=7.2_mm.json"));
  const std::string sweep = readAll(d / "elsewhere/confirm/gap=7.2_mm/runs/fig7_plate_friction/sweep_scene.json");
  EXPECT_NE(sweep.find("\"dt\": 5e-06"), std::string::npos) << sweep;
  const std::string report = readAll(d / "SENSITIVITY.md");
  EXPECT_NE(report.find("| gap = 7.2 mm | plate_friction | "), std::string::npos) << report;
  EXPECT_NE(report.find("| " + flipped + " | "), std::string::npos) << report;
  fs::remove_all(d);
}

TEST(SensitivityStudy, AutomaticCrossIsChosenAfterTheOneAtATimePassAndRun) {
  const fs::path d = tempDir("autocross");
  writeTinyAutoCrossPlan(d);
  ASSERT_EQ(sawtooth(common(d) + " --dry-run", d / "dry.txt"), 0) << readAll(d / "dry.txt");
  EXPECT_NE(readAll(d / "dry.txt").find("chosen once the one-at-a-time pass is complete"), std::string::npos);
  ASSERT_EQ(sawtooth(common(d), d / "run.txt"), 0) << readAll(d / "run.txt");
  const std::string log = readAll(d / "run.txt");
  // law=bogus is refused, so the two runnable parameters are the pair.
  EXPECT_NE(log.find("crossed pairs chosen from the one-at-a-time results: gap × height (1 points)"), std::string::npos)
      << log;
  EXPECT_TRUE(fs::exists(d / "sensitivity/points/gap=7.2_mm+height=9_cm.json")) << log;
  const std::string report = readAll(d / "SENSITIVITY.md");
  EXPECT_NE(report.find("| gap × height | 7.2 mm, 9 cm |"), std::string::npos) << report;
  // In a fresh study folder the records decide the choice (the dry run reads no run folder) and nothing runs.
  ASSERT_EQ(sawtooth(common(d, "elsewhere") + " --dry-run", d / "dry2.txt"), 0) << readAll(d / "dry2.txt");
  EXPECT_NE(readAll(d / "dry2.txt").find("(0 to run)"), std::string::npos) << readAll(d / "dry2.txt");
  EXPECT_NE(readAll(d / "dry2.txt").find("gap=7.2_mm+height=9_cm"), std::string::npos) << readAll(d / "dry2.txt");
  fs::remove_all(d);
}

}  // namespace
}  // namespace saw
