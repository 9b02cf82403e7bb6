// The observable trade-off study (`sawtooth tradeoff observables`): its verdicts, choice of setting and
// evidence file on synthetic seed samples whose statistics follow by hand; its plan against the scene
// reader and the stability check; and the command and `check --tolerance` end to end on a quick run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/scene/scene_reader.h"
#include "app/studies/tradeoff_observables.h"
#include "app/studies/tradeoff_observables_report.h"
#include "sim/world.h"
#include "tests/app/binary_test_support.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

// A plan of one scene with one statistic (<q>_t, margin 5 points) and four settings.
ObservablesPlan tinyPlan() {
  ObservablesPlan p;
  p.settings = {{"cheap_wrong", "", {"solver.integrator=verlet"}},
                {"mid_right", "", {"solver.integrator=verlet"}},
                {"noisy", "", {"solver.integrator=verlet"}},
                {"ref", "", {"solver.integrator=verlet"}, true}};
  p.scenes = {{"horizontal", "", {{"q_horizontal", "⟨q⟩_t", "points", ObservableField::q_mean, 5, "", {1, 2, 5, 10}}}, {}, ""}};
  return p;
}

SettingRuns runsOf(const std::vector<double>& q, double cpuSeconds) {
  SettingRuns r;
  r.planned = static_cast<int>(q.size());
  r.beads = 100;
  r.simulatedSecondsPerRun = 10;
  for (double v : q) {
    RunSummary s;
    s.qMean = v;
    s.cpuSeconds = cpuSeconds;
    s.status = "completed";
    s.commit = "abc";
    r.rows.push_back(s);
  }
  return r;
}

// Reference {49, 50, 51}: mean 50, SE 1/sqrt 3 = 0.577.
//   mid_right {50, 50.5, 51}: mean 50.5, SE 0.289; d = +0.5, SE 0.645, Welch dof 2.94, t_0.95 = 2.36:
//     90 % interval [-1.02, 2.02], inside +-5: agrees (and inside +-2.5, outside +-1).
//   cheap_wrong {69, 70, 71}: d = +20, interval [18.6, 21.4], wholly above 5: disagrees.
//   noisy {40, 55, 60}: mean 51.67, SE 6.01; d = +1.67, SE 6.04, dof 2.04, t_0.95 = 2.89:
//     interval [-15.8, 19.1], straddles +-5: inconclusive.
// Costs (CPU s / (100 beads x 10 s)): cheap_wrong 1e-4, mid_right 2e-4, noisy 3e-4, ref 1e-3.
std::vector<std::vector<SettingRuns>> tinyRuns() {
  return {{runsOf({69, 70, 71}, 0.1), runsOf({50, 50.5, 51}, 0.2), runsOf({40, 55, 60}, 0.3),
           runsOf({49, 50, 51}, 1.0)}};
}

TEST(TradeoffObservables, EachVerdictFromSyntheticSeeds) {
  const ObservablesPlan plan = tinyPlan();
  const ObservablesResults r = reduceObservables(plan, tinyRuns());
  ASSERT_EQ(r.statistics.size(), 4u);
  const StatisticResult* mid = r.find("q_horizontal", "mid_right");
  ASSERT_NE(mid, nullptr);
  EXPECT_NEAR(mid->difference.value, 0.5, 1e-12);
  EXPECT_NEAR(mid->difference.se, std::sqrt(1.0 / 3 + 0.25 / 3), 1e-12);
  EXPECT_NEAR(mid->interval.lo, -1.02, 0.02);
  EXPECT_NEAR(mid->interval.hi, 2.02, 0.02);
  EXPECT_EQ(mid->verdict, Verdict::agrees);
  EXPECT_EQ(r.find("q_horizontal", "cheap_wrong")->verdict, Verdict::disagrees);
  EXPECT_EQ(r.find("q_horizontal", "noisy")->verdict, Verdict::inconclusive);
  EXPECT_EQ(r.find("q_horizontal", "ref")->verdict, Verdict::agrees);  // the reference, by definition
  EXPECT_NEAR(r.costOf("cheap_wrong"), 1e-4, 1e-15);
  EXPECT_NEAR(r.costOf("ref"), 1e-3, 1e-15);
  EXPECT_EQ(r.runsDone, 12);
}

TEST(TradeoffObservables, TheCheapestSettingThatIsShownWithinTheTolerance) {
  const ObservablesPlan plan = tinyPlan();
  const ObservablesResults r = reduceObservables(plan, tinyRuns());
  // Within 5 or 2.5 points: mid_right (cheap_wrong is cheaper, but 20 points off). Within 1 point, no
  // setting but the reference is shown inside: its interval [-1.02, 2.02] crosses 1.
  EXPECT_EQ(cheapestWithin(plan, r, "q_horizontal", 5), "mid_right");
  EXPECT_EQ(cheapestWithin(plan, r, "q_horizontal", 2.5), "mid_right");
  EXPECT_EQ(cheapestWithin(plan, r, "q_horizontal", 1), "ref");
  EXPECT_EQ(cheapestWithin(plan, r, "no_such_statistic", 5), "");
  const ObservablesRecommendation rec = recommendSetting(plan, r);
  EXPECT_EQ(rec.setting, "mid_right");
  EXPECT_EQ(rec.unrefuted, "");  // the one cheaper setting is refuted (20 points off)
}

TEST(TradeoffObservables, WithoutAnAgreeingSettingTheReferenceIsRecommended) {
  ObservablesPlan plan = tinyPlan();
  std::vector<std::vector<SettingRuns>> runs = tinyRuns();
  runs[0][1] = runsOf({30, 31, 32}, 0.2);  // mid_right now disagrees too
  const ObservablesRecommendation rec = recommendSetting(plan, reduceObservables(plan, runs));
  // Only the reference is shown within the margin; noisy is the cheapest setting that nothing shows
  // wrong, but nothing shows it right either, and the recommendation says which statistic leaves it open.
  EXPECT_EQ(rec.setting, "ref");
  EXPECT_EQ(rec.unrefuted, "noisy");
  EXPECT_EQ(rec.inconclusive, std::vector<std::string>{"q_horizontal"});
  const SettingStanding mid = standingOf(reduceObservables(plan, runs), "mid_right", rec.basis);
  EXPECT_EQ(mid.disagrees, std::vector<std::string>{"q_horizontal"});
}

// A setting is recommended only once it is measured on every observable the reference is: the cheap
// setting that agrees on <q>_t but has no t90 runs is passed over for the one measured on both.
TEST(TradeoffObservables, ARecommendationRestsOnEveryObservableTheReferenceHas) {
  ObservablesPlan plan = tinyPlan();
  plan.scenes[0].statistics.push_back({"t90_horizontal", "t90", "s", ObservableField::t90, 1, "", {0.5, 1, 2, 5}});
  std::vector<std::vector<SettingRuns>> runs = tinyRuns();
  runs[0][0] = runsOf({50, 50.5, 51}, 0.1);  // cheap_wrong now agrees on <q>_t ...
  for (RunSummary& row : runs[0][0].rows) row.t90 = kNotANumber;  // ... but has no t90
  for (std::size_t k = 1; k < 4; ++k)
    for (std::size_t i = 0; i < 3; ++i) runs[0][k].rows[i].t90 = 8 + 0.1 * i;
  const ObservablesRecommendation rec = recommendSetting(plan, reduceObservables(plan, runs));
  EXPECT_EQ(rec.setting, "mid_right");
  EXPECT_EQ(rec.basis, (std::vector<std::string>{"q_horizontal", "t90_horizontal"}));
}

TEST(TradeoffObservables, NotMeasuredWithoutSeeds) {
  const ObservablesPlan plan = tinyPlan();
  std::vector<std::vector<SettingRuns>> runs = tinyRuns();
  runs[0][3] = runsOf({50}, 1.0);  // one reference seed: no standard error
  const ObservablesResults r = reduceObservables(plan, runs);
  EXPECT_EQ(r.find("q_horizontal", "mid_right")->verdict, Verdict::not_measured);
  EXPECT_EQ(r.find("q_horizontal", "ref")->verdict, Verdict::not_measured);
  EXPECT_EQ(cheapestWithin(plan, r, "q_horizontal", 5), "");
}

TEST(TradeoffObservables, TheEvidenceFileGivesCheckTheSameChoice) {
  const ObservablesPlan plan = tinyPlan();
  const ObservablesResults r = reduceObservables(plan, tinyRuns());
  const nlohmann::json j = nlohmann::json::parse(observablesEvidence(plan, r, ReportProvenance{}).dump());
  const ObservablesResults back = resultsFromEvidence(j);
  for (double tol : {1.0, 2.5, 5.0}) EXPECT_EQ(cheapestWithin(plan, back, "q_horizontal", tol), cheapestWithin(plan, r, "q_horizontal", tol));
  EXPECT_EQ(back.find("q_horizontal", "noisy")->verdict, Verdict::inconclusive);
  nlohmann::json wrong = j;
  wrong["format"] = "something-else";
  EXPECT_THROW(resultsFromEvidence(wrong), std::runtime_error);
}

TEST(TradeoffObservables, TheScenesStandForTheirKind) {
  const std::string dir = std::string(SAWTOOTH_TEST_DATA) + "/../scenes/";
  EXPECT_EQ(nearestObservableScene(readScene(dir + "fig2_horizontal.yaml")), "horizontal");
  EXPECT_EQ(nearestObservableScene(readScene(dir + "fig2_vertical.yaml")), "vertical");
  EXPECT_EQ(nearestObservableScene(readScene(dir + "fig5_kappa.yaml", {"container.asymmetry=0.3"})), "kappa");
  EXPECT_EQ(nearestObservableScene(readScene(dir + "fig8_continuous.yaml")), "continuous");
  const ObservablesPlan& plan = observablesPlan();
  EXPECT_EQ(statisticFor(plan, "vertical", "t90")->name, "t90_vertical");
  EXPECT_EQ(statisticFor(plan, "continuous", "exit_rate")->name, "exit_rate");
  EXPECT_EQ(statisticFor(plan, "kappa", "t90"), nullptr);
}

// The report says every setting resolves the shortest collision with about 20 steps, so that the settings
// differ in stiffness and integrator, not in resolution: each must give 19-30 steps (the run's own
// stability check at the expected impact speed) on every scene of the plan.
TEST(TradeoffObservables, EverySettingIsAcceptedAndResolvesTheShortestCollision) {
  const ObservablesPlan& plan = observablesPlan();
  EXPECT_NO_THROW(plan.reference());
  for (const ObservableScene& scene : plan.scenes)
    for (const NumericalSetting& s : plan.settings) {
      const Scene sc = readScene(std::string(SAWTOOTH_TEST_DATA) + "/../scenes/tradeoff/" + scene.name + ".yaml", s.sets);
      World w(sc, InitialFill::RandomLattice);
      const PairStability* worst = w.stability().worst();
      ASSERT_NE(worst, nullptr);
      EXPECT_GE(worst->stepsPerCollision, 19) << scene.name << " at " << s.name;
      EXPECT_LE(worst->stepsPerCollision, 30) << scene.name << " at " << s.name;
      for (const ObservableStatistic& st : scene.statistics) EXPECT_GT(st.margin, 0) << st.name;
    }
}

// Every setting's cost is a median over the same mix of scenes: the runs of a scene that leaves a setting
// out (here: 100 times dearer per bead-second) do not count, so they cannot make the settings that run it
// look dearer than the one that does not.
TEST(TradeoffObservables, CostsCountOnlyTheScenesEverySettingRuns) {
  ObservablesPlan p = tinyPlan();
  ObservableScene partial = p.scenes[0];
  partial.name = "continuous";
  partial.statistics[0].name = "q_continuous";
  partial.settingsLeftOut = {"noisy"};
  partial.leftOutReason = "a test";
  p.scenes.push_back(partial);
  std::vector<std::vector<SettingRuns>> runs = tinyRuns();
  runs.push_back({runsOf({69, 70, 71}, 10), runsOf({50, 50.5, 51}, 20), SettingRuns{}, runsOf({49, 50, 51}, 100)});
  const ObservablesResults r = reduceObservables(p, runs);
  EXPECT_DOUBLE_EQ(r.costOf("cheap_wrong"), 1e-4);
  EXPECT_DOUBLE_EQ(r.costOf("noisy"), 3e-4);
  EXPECT_DOUBLE_EQ(r.costOf("ref"), 1e-3);
  // Its statistics are still reduced: mid_right against ref on the continuous scene.
  EXPECT_EQ(r.find("q_continuous", "mid_right")->verdict, Verdict::agrees);
  EXPECT_EQ(r.find("q_continuous", "noisy")->verdict, Verdict::not_measured);
}

// A scene without its reference has no difference to report: the plan may leave out any setting but it.
TEST(TradeoffObservables, ASceneLeavesOutOnlySettingsOfThePlanAndNeverTheReference) {
  const ObservablesPlan& plan = observablesPlan();
  for (const ObservableScene& scene : plan.scenes) {
    EXPECT_TRUE(scene.runsAt(plan.reference().name)) << scene.name;
    EXPECT_EQ(scene.settingsLeftOut.empty(), scene.leftOutReason.empty()) << scene.name;
    for (const std::string& name : scene.settingsLeftOut) {
      bool known = false;
      for (const NumericalSetting& s : plan.settings) known = known || s.name == name;
      EXPECT_TRUE(known) << scene.name << " leaves out '" << name << "', which is not a setting of the plan";
    }
  }
}

TEST(TradeoffObservables, TheCommandRecordsReportsAndCheckReadsItsEvidence) {
  const fs::path d = fs::temp_directory_path() / "sawtooth_test_tradeoff_observables";
  fs::remove_all(d);
  const fs::path err = d.string() + ".err";
  ASSERT_EQ(test::sawtoothWithStderr("tradeoff observables --quick --run --jobs 1 --settings fast --scenes horizontal "
                                     "--out '" + d.string() + "'",
                                     err),
            0)
      << test::slurp(err);
  EXPECT_TRUE(fs::exists(d / "records/horizontal/fast/seed1.json"));
  const std::string md = test::slurp(d / "observables.md");
  EXPECT_NE(md.find("| fast |"), std::string::npos) << md;
  EXPECT_NE(md.find("horizontal at real: 0 of 1 runs"), std::string::npos) << md;  // what is still to run
  // A setting the plan leaves out of a scene is neither run nor listed as still to run; the report says why.
  EXPECT_FALSE(fs::exists(d / "records/continuous/gear_real"));
  EXPECT_EQ(md.find("continuous at gear_real"), std::string::npos) << md;
  EXPECT_NE(md.find("Not run on `continuous`: gear_production, gear_real."), std::string::npos) << md;
  const std::string scene = std::string(SAWTOOTH_TEST_DATA) + "/../scenes/fig2_horizontal.yaml";
  const std::string evidence = (d / "records/evidence.json").string();
  // Without a reference run nothing can be shown within any tolerance, and check says so.
  const fs::path out = d.string() + ".out";
  const std::string check = std::string("'") + SAWTOOTH_BINARY + "' check '" + scene + "' --tolerance q=5 --evidence '" +
                            evidence + "' >'" + out.string() + "' 2>&1";
  ASSERT_EQ(std::system(check.c_str()), 0) << test::slurp(out);
  EXPECT_NE(test::slurp(out).find("⟨q⟩_t, horizontal drive within 5 points: no setting is shown"), std::string::npos)
      << test::slurp(out);
  // The figure scenes run at the plan's production setting (paper_common.yaml), and check names it.
  EXPECT_NE(test::slurp(out).find("this scene runs at: the study's 'production'"), std::string::npos) << test::slurp(out);
  // A statistic the study does not measure for the scene, and a tolerance that is not a number: exit 2,
  // naming what was asked and what is there.
  EXPECT_EQ(test::sawtoothWithStderr("check '" + scene + "' --tolerance exit_rate=1 --evidence '" + evidence + "'", err), 2);
  EXPECT_NE(test::slurp(err).find("no 'exit_rate' for a horizontal scene (it measures q, t90, dx)"), std::string::npos)
      << test::slurp(err);
  EXPECT_EQ(test::sawtoothWithStderr("check '" + scene + "' --tolerance q=two --evidence '" + evidence + "'", err), 2);
  EXPECT_NE(test::slurp(err).find("found 'q=two'"), std::string::npos) << test::slurp(err);
  fs::remove_all(d);
  fs::remove(err);
  fs::remove(out);
}

}  // namespace
}  // namespace saw
