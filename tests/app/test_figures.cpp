// The figures command's pure parts: figure names, the verdict rules of the report, and the mean over
// seeds used for Fig. 8's error bars. Composition itself is exercised by `sawtooth figures --quick`.
#include <gtest/gtest.h>

#include <cmath>

#include "app/studies/figures_compose.h"
#include "app/studies/figures_plan.h"
#include "app/studies/figures_report.h"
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

TEST(Figures, TwoStandardErrorRule) {
  EXPECT_EQ(verdictTwoSe(3, 1, 3), "agrees");
  EXPECT_EQ(verdictTwoSe(-3, 1, 3), "disagrees");
  EXPECT_EQ(verdictTwoSe(1.5, 1, 3), "inconclusive");
  EXPECT_EQ(verdictTwoSe(3, 0, 1), "inconclusive");  // one seed: no spread, no verdict
}

TEST(Figures, LinearFitRecoversSlopeAndItsError) {
  const Fit f = linearFit({0, 1, 2, 3}, {1, 3, 5, 7});
  EXPECT_NEAR(f.slope, 2, 1e-12);
  EXPECT_NEAR(f.slopeErr, 0, 1e-12);
  // Scattered points: a finite slope error.
  const Fit g = linearFit({0, 1, 2, 3}, {1, 0, 3, 2});
  EXPECT_TRUE(std::isfinite(g.slopeErr));
  EXPECT_TRUE(std::isnan(linearFit({0, 1}, {0, 1}).slope));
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

}  // namespace
}  // namespace saw
