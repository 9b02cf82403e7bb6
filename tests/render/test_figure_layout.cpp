// Layout of the printed figures: a plot's text stays on the page and its legend off the data (checked
// with the layout PlotBackend reports, which states where the legend box and every data point went),
// panel letters and labels cover no image, and one reference image for each figure kind (a plot with
// a legend and error bars, a panel of rendered frames, a composed multi-panel paper figure) rendered
// from fixed inputs, compared under the frame metric (render/image_compare.h, default tolerance).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "app/studies/figures_compose.h"
#include "render/frame_annotations.h"
#include "render/panel.h"
#include "render/plot_backend.h"
#include "render/plots.h"
#include "render/text_overlay.h"
#include "render_fixtures.h"

namespace saw {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sawtooth_test_layout_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Every data point and every pixel-step along the lines and error bars, in page pixels.
std::vector<std::pair<double, double>> dataPixels(const PlotSpec& spec, const PlotLayout& L) {
  std::vector<std::pair<double, double>> out;
  auto along = [&](double ax, double ay, double bx, double by) {
    const int steps = std::max(1, static_cast<int>(std::hypot(bx - ax, by - ay)));
    for (int k = 0; k <= steps; ++k) out.emplace_back(ax + (bx - ax) * k / steps, ay + (by - ay) * k / steps);
  };
  for (const PlotCurve& c : spec.curves)
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      if (!std::isfinite(c.y[i])) continue;
      const double x = L.px(c.x[i]), y = L.py(c.y[i]);
      if (i > 0 && std::isfinite(c.y[i - 1])) along(L.px(c.x[i - 1]), L.py(c.y[i - 1]), x, y);
      else out.emplace_back(x, y);
      if (i < c.yErr.size()) along(x, L.py(c.y[i] - c.yErr[i]), x, L.py(c.y[i] + c.yErr[i]));
    }
  return out;
}

void expectLegendOffData(const PlotSpec& spec, const PlotLayout& L) {
  ASSERT_TRUE(L.hasLegend);
  int covered = 0;
  for (const auto& [x, y] : dataPixels(spec, L)) covered += L.legend.contains(x, y);
  EXPECT_EQ(covered, 0) << "data pixels under the legend box [" << L.legend.x0 << ", " << L.legend.x1 << "] x ["
                        << L.legend.y0 << ", " << L.legend.y1 << "]";
  EXPECT_GE(L.legend.x0, 0);
  EXPECT_GE(L.legend.y0, 0);
  EXPECT_LE(L.legend.x1, L.pageWidth);
  EXPECT_LE(L.legend.y1, L.pageHeight);
}

// The layout rules every plot keeps: each text (title lines, tick labels, axis labels) inside the
// page and clear of every other text and of the legend; the legend on the page and, when it is
// inside the axes, within the data frame; the y tick labels left of the frame, the x ones below it.
void expectTextsClear(const PlotLayout& L) {
  ASSERT_FALSE(L.texts.empty());
  for (std::size_t i = 0; i < L.texts.size(); ++i) {
    const PlotBox& b = L.texts[i].box;
    SCOPED_TRACE("text '" + L.texts[i].text + "'");
    EXPECT_GT(b.x1, b.x0);
    EXPECT_GE(b.x0, 0);
    EXPECT_GE(b.y0, 0);
    EXPECT_LE(b.x1, L.pageWidth);
    EXPECT_LE(b.y1, L.pageHeight);
    for (std::size_t j = i + 1; j < L.texts.size(); ++j)
      EXPECT_FALSE(b.overlaps(L.texts[j].box)) << "overlaps '" << L.texts[j].text << "'";
    if (L.hasLegend) {
      EXPECT_FALSE(b.overlaps(L.legend)) << "overlaps the legend";
    }
    EXPECT_FALSE(b.overlaps(L.data)) << "inside the axes";
  }
  if (!L.hasLegend) return;
  EXPECT_GE(L.legend.x0, 0);
  EXPECT_GE(L.legend.y0, 0);
  EXPECT_LE(L.legend.x1, L.pageWidth);
  EXPECT_LE(L.legend.y1, L.pageHeight);
  if (!L.legendOutside) {
    EXPECT_GE(L.legend.x0, L.data.x0);
    EXPECT_LE(L.legend.x1, L.data.x1);
    EXPECT_GE(L.legend.y0, L.data.y0);
    EXPECT_LE(L.legend.y1, L.data.y1);
  }
}

// Fig. 3's shape: six runs of dx_cm rising from 0 with noise, a long title.
PlotSpec figure3Like() {
  PlotSpec spec;
  spec.title = "Fig. 3: Δx#dcm#u(t), horizontal vs vertical; f = 15 Hz, x#d0#u = 0.5 cm, κ = 0, "
               "three seeds each, the first 20 s of shaking";
  spec.xLabel = "t [s]";
  spec.yLabel = "Δx#dcm#u [mm]";
  spec.zeroLine = true;
  for (int k = 0; k < 6; ++k) {
    PlotCurve c;
    for (int i = 0; i <= 200; ++i) {
      const double t = 0.1 * i;
      c.x.push_back(t);
      c.y.push_back((k < 3 ? 60 : 15) * (1 - std::exp(-t / (3 + k))) + 2 * std::sin(1.7 * t + k));
    }
    c.label = std::string(k < 3 ? "horizontal" : "vertical") + ", seed " + std::to_string(k % 3 + 1);
    spec.curves.push_back(c);
  }
  return spec;
}

TEST(PlotLayout, LongTitleWrapsInsideThePageAndTheLegendAvoidsTheCurves) {
  const std::string dir = tempDir("title");
  const PlotSpec spec = figure3Like();
  const PlotLayout L = PlotBackend::draw(spec, dir + "/fig3.png");
  EXPECT_EQ(L.titleLines.size(), 2u);
  expectLegendOffData(spec, L);
  expectTextsClear(L);
  const Image img = readPng(dir + "/fig3.png").image;
  EXPECT_EQ(test::inkOnBorder(img), 0) << "ink on the outermost two rows or columns";
  // Vector formats get the same layout decisions on their own page.
  const PlotLayout V = PlotBackend::draw(spec, dir + "/fig3.svg");
  EXPECT_EQ(V.titleLines.size(), 2u);
  expectLegendOffData(spec, V);
}

TEST(PlotLayout, LegendGoesOutsideWhenNoPlaceInsideIsFree) {
  const std::string dir = tempDir("outside");
  PlotSpec spec;
  spec.title = "corners";
  spec.xLabel = "t [s]";
  spec.yLabel = "q [%]";
  for (int k = 0; k < 2; ++k) {
    PlotCurve c;
    // Fast oscillations between 0 and 100: no free place for the legend anywhere inside the axes.
    for (int i = 0; i <= 2000; ++i) {
      c.x.push_back(0.002 * i);
      c.y.push_back(k == 0 ? 50 + 50 * std::cos(3.14159 * 0.002 * i * 40) : 50 - 50 * std::cos(3.14159 * 0.002 * i * 40));
    }
    c.label = k == 0 ? "a curve through the upper corners" : "and one through the lower";
    spec.curves.push_back(c);
  }
  const PlotLayout L = PlotBackend::draw(spec, dir + "/out.png");
  EXPECT_TRUE(L.legendOutside);
  EXPECT_FALSE(L.legend.overlaps(L.data));
  expectLegendOffData(spec, L);
  expectTextsClear(L);
  EXPECT_EQ(test::inkOnBorder(readPng(dir + "/out.png").image), 0);
}

TEST(PlotLayout, SmallValuesCarryTheirPowerOfTenInTheLabel) {
  const std::string dir = tempDir("power");
  std::ofstream(dir + "/series.csv") << "t,kinetic_energy\n0,0.031\n0.5,0.024\n1,0.018\n1.5,0.012\n2,0.02\n";
  SeriesPlotRequest r;
  r.tables = {readSeriesCsv(dir + "/series.csv")};
  r.yColumn = "kinetic_energy";
  const PlotLayout L = plotSeries(r, dir + "/ke.png").layout;
  EXPECT_EQ(L.yLabel, "kinetic energy E#dkin#u [10#u−2#d J]");
  EXPECT_DOUBLE_EQ(L.yFactor, 100);
  EXPECT_EQ(test::inkOnBorder(readPng(dir + "/ke.png").image), 0);
  EXPECT_EQ(axisPower(0, 0.5), 0);
  EXPECT_EQ(axisPower(-2e-4, 1e-3), -3);
  EXPECT_EQ(axisPower(0, 25000), 4);
  EXPECT_EQ(labelWithPower("no unit", -3), "no unit [10#u−3#d]");
}

// A sweep plot with two curves, error bars and a legend against its reference.
TEST(FigureRegression, SweepPlotWithLegendMatchesReference) {
  const std::string dir = tempDir("sweep_ref");
  std::vector<SweepCurve> curves(2);
  for (int i = 0; i <= 5; ++i) {
    curves[0].points.push_back({0.1 * i, 75 - 140 * 0.01 * i * i, 3 + 0.5 * i});
    curves[1].points.push_back({0.1 * i, 55 - 100 * 0.01 * i * i, 2 + 0.4 * i});
  }
  curves[0].label = "drive.frequency = 10 Hz";
  curves[1].label = "drive.frequency = 15 Hz";
  const PlotLayout L = plotSweepCurves(curves, "kappa", "q_mean",
                                       "⟨q⟩#dt#u against κ (mean ± std over 3 seeds); horizontal, 1 cm", dir + "/s.png");
  EXPECT_FALSE(L.legendOutside);
  expectTextsClear(L);
  test::expectMatchesReference(readPng(dir + "/s.png").image, "plot_sweep_legend.png");
}

// Three small fixture frames with their captions, panelled with letters and labels.
std::vector<Image> fixtureFrames() {
  std::vector<Image> frames;
  const std::pair<Real, const char*> beds[] = {
      {0.0, "bed_kappa0.csv"}, {0.2, "bed_dense_kappa02.csv"}, {0.5, "bed_kappa05_segregated.csv"}};
  for (const auto& [kappa, bed] : beds) {
    Scene scene = test::fixtureScene(kappa);
    scene.output.width = 320;
    scene.output.height = 180;
    const ContainerOutline outline = test::fixtureOutline(kappa, false);
    const ParticleState state = readParticleState(test::dataPath(bed), scene);
    FrameStyle style = FrameStyle::fromScene(scene);
    style.reserveInset = false;
    FrameRenderer renderer(style);
    const FrameView view = frameViewOf(state, scene, outline, 1.0, {0, 0});
    Image img = renderer.render(view);
    TextOverlay text;
    AnnotationOptions a;
    a.qInset = false;
    a.style = &style;
    annotateFrame(img, view, text, a);
    frames.push_back(std::move(img));
  }
  return frames;
}

TEST(PanelLayout, LettersAndLabelsCoverNoImage) {
  TextOverlay text;
  PanelOptions o;
  o.columns = 2;
  o.labels = {"κ = 0", "κ = 0.2", "κ = 0.5, a label far too long for the width of its cell"};
  PanelLayout layout;
  const Image p = composePanel(fixtureFrames(), o, text, &layout);
  ASSERT_EQ(layout.texts.size(), 3u);
  for (const PanelRect& t : layout.texts) {
    EXPECT_GT(t.x1, t.x0);
    for (const PanelRect& im : layout.images) EXPECT_FALSE(t.x0 < im.x1 && im.x0 < t.x1 && t.y0 < im.y1 && im.y0 < t.y1);
    EXPECT_LE(t.x1, p.width);
  }
  EXPECT_EQ(test::inkOnBorder(p), 0);
  EXPECT_THROW(composePanel(fixtureFrames(), PanelOptions{2, 8, true, {"one label"}, 0}, text), std::invalid_argument);
}

TEST(FigureRegression, PanelOfFramesMatchesReference) {
  TextOverlay text;
  PanelOptions o;
  o.columns = 3;
  o.labels = {"κ = 0", "κ = 0.2", "κ = 0.5"};
  test::expectMatchesReference(composePanel(fixtureFrames(), o, text), "panel_frames_letters.png");
}

// A sweep of run folders as a sweep leaves them: for each value of one axis (none: one point) and each
// seed, a series.csv of the columns that row(t, point, seed) gives, and a completed summary row.
using SeriesRow = std::function<std::vector<double>(double t, int point, int seed)>;
void addFixtureSweep(FiguresContext& ctx, const std::string& stem, const std::string& axis,
                     const std::vector<std::string>& values, int seeds, const std::string& header, int rows,
                     double dt, const SeriesRow& row) {
  FigureSweep& s = ctx.sweeps[stem];
  s.stem = stem;
  s.plan.outDir = ctx.outDir + "/runs/" + stem;
  s.plan.frozenText = "name: " + stem + "\n";
  s.plan.frozenPath = stem + ".yaml";
  if (!axis.empty()) s.plan.spec.axes = {{axis, {axis}, values, 1}};
  for (int seed = 1; seed <= seeds; ++seed) s.plan.spec.seeds.push_back(static_cast<std::uint64_t>(seed));
  const std::size_t points = axis.empty() ? 1 : values.size();
  for (std::size_t k = 0; k < points; ++k)
    for (int seed = 1; seed <= seeds; ++seed) {
      SweepRun run;
      if (!axis.empty()) run.axisValues = {values[k]};
      run.seed = static_cast<std::uint64_t>(seed);
      run.folder = (axis.empty() ? std::string("run") : axis + "=" + values[k]) + "_seed" + std::to_string(seed);
      std::filesystem::create_directories(s.plan.outDir + "/" + run.folder);
      std::ofstream(s.plan.outDir + "/" + run.folder + "/movie.mp4") << "a movie";  // copied, not read
      std::ofstream f(s.plan.outDir + "/" + run.folder + "/series.csv");
      f << header << "\n";
      double last = 0;
      for (int i = 0; i <= rows; ++i) {
        const std::vector<double> v = row(dt * i, static_cast<int>(k), seed);
        f << dt * i;
        for (double x : v) f << "," << x;
        f << "\n";
        last = v.front();
      }
      RunSummary summary;
      summary.axisValues = run.axisValues;
      summary.seed = run.seed;
      summary.status = "completed";
      summary.qMean = last;
      s.rows.push_back(summary);
      s.plan.runs.push_back(run);
    }
}

// Figs. 3 and 4 from the same two sweeps: three seeds per drive.
void addFig2Sweeps(FiguresContext& ctx) {
  addFixtureSweep(ctx, "fig2_horizontal", "", {}, 3, "t,q,dx_cm", 200, 0.1, [](double t, int, int seed) {
    const double g = 1 - std::exp(-t / 3);
    return std::vector<double>{75 * g + 2 * std::sin(t + seed), -0.19 * g + 0.004 * std::sin(2 * t + seed)};
  });
  addFixtureSweep(ctx, "fig2_vertical", "", {}, 3, "t,q,dx_cm", 200, 0.1, [](double t, int, int seed) {
    const double g = 1 - std::exp(-t / 5);
    return std::vector<double>{26 * g + 3 * std::sin(t + 2 * seed), 0.075 * g + 0.006 * std::sin(t + seed)};
  });
}

FigureOutput composeOne(const FiguresContext& ctx) {
  const std::vector<FigureOutput> out = composeFigures(ctx);
  EXPECT_EQ(out.size(), 1u);
  if (out.empty()) return {};
  EXPECT_TRUE(out[0].problems.empty()) << out[0].problems.front();
  return out[0];
}

// Figs. 3 and 4: the mean over the seeds with a standard-error band per drive, two legend entries
// inside the axes and off the data, and q on its whole range, 0 to 100 %.
TEST(FigureLayout, Figures3And4ShowTheMeanOverSeedsWithABand) {
  const std::string dir = tempDir("fig34");
  FiguresContext ctx;
  ctx.outDir = dir;
  addFig2Sweeps(ctx);
  for (const char* fig : {"fig3", "fig4"}) {
    SCOPED_TRACE(fig);
    ctx.figures = {fig};
    const FigureOutput o = composeOne(ctx);
    ASSERT_EQ(o.layouts.size(), 1u);
    const PlotLayout& L = o.layouts[0];
    expectTextsClear(L);
    EXPECT_TRUE(L.hasLegend);
    EXPECT_FALSE(L.legendOutside) << "the legend left the axes";
    // A compact legend: two entries, a small part of the data area.
    EXPECT_LT((L.legend.x1 - L.legend.x0) * (L.legend.y1 - L.legend.y0),
              0.2 * (L.data.x1 - L.data.x0) * (L.data.y1 - L.data.y0));
    // The data frame keeps most of the page.
    EXPECT_GT((L.data.x1 - L.data.x0) * (L.data.y1 - L.data.y0), 0.5 * L.pageWidth * L.pageHeight);
    const PngFile png = readPng(dir + "/" + fig + ".png");
    EXPECT_EQ(test::inkOnBorder(png.image), 0);
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + fig + ".svg"));
    bool commit = false;
    for (const auto& [k, v] : png.text) commit |= k == "sawtooth:commit" && !v.empty();
    EXPECT_TRUE(commit) << "no provenance";
    if (std::string(fig) == "fig4") {
      EXPECT_DOUBLE_EQ(L.yLo, 0);
      EXPECT_DOUBLE_EQ(L.yHi, 100);
    }
  }
}

// Fig. 7: q from 0 (no axis starting at 23 %) to 100 %; words with units on both axes.
TEST(FigureLayout, Figure7StartsItsQAxisAtZero) {
  const std::string dir = tempDir("fig7");
  FiguresContext ctx;
  ctx.outDir = dir;
  ctx.figures = {"fig7"};
  addFixtureSweep(ctx, "fig7_plate_friction", "species.plate_friction", {"0", "0.2", "0.4", "0.8"}, 2, "t,q", 10,
                  0.1, [](double, int k, int seed) { return std::vector<double>{45.0 - 5 * k + seed}; });
  const FigureOutput o = composeOne(ctx);
  ASSERT_EQ(o.layouts.size(), 1u);
  const PlotLayout& L = o.layouts[0];
  expectTextsClear(L);
  EXPECT_DOUBLE_EQ(L.yLo, 0);
  EXPECT_DOUBLE_EQ(L.yHi, 100);
  for (const std::string& label : {L.xLabel, L.yLabel}) {
    EXPECT_EQ(label.find('_'), std::string::npos) << label;
    EXPECT_NE(label.find(' '), std::string::npos) << label;
  }
}

// Fig. 8: q of the exit flows near 100 % with error bars, which end at 100 %: the axis stops there.
TEST(FigureLayout, Figure8StopsItsQAxisAt100) {
  const std::string dir = tempDir("fig8");
  FiguresContext ctx;
  ctx.outDir = dir;
  ctx.figures = {"fig8"};
  addFixtureSweep(ctx, "fig8_continuous", "", {}, 3, "t,q_exit,q_exit_window", 400, 0.01,
                  [](double t, int, int seed) {
                    const double q = std::min(100.0, 90 + 10 * t + seed);
                    return std::vector<double>{q, std::min(100.0, q - 2.0 * seed + 3)};
                  });
  const FigureOutput o = composeOne(ctx);
  ASSERT_EQ(o.layouts.size(), 1u);
  const PlotLayout& L = o.layouts[0];
  expectTextsClear(L);
  EXPECT_DOUBLE_EQ(L.yHi, 100);
  EXPECT_DOUBLE_EQ(L.yLo, 0);
}

// Fig. 6 composed by the figures code from a fixed sweep: runs of q(t) for three kappa values and two
// seeds, written as the run folders a sweep leaves.
TEST(FigureRegression, ComposedFigure6MatchesReference) {
  const std::string dir = tempDir("fig6");
  FiguresContext ctx;
  ctx.outDir = dir;
  ctx.figures = {"fig6"};
  addFixtureSweep(ctx, "fig5_kappa", "container.asymmetry", {"0", "0.2", "0.4"}, 2, "t,q", 80, 0.1,
                  [](double t, int k, int seed) {
                    const double qMax = 75 - 60 * k * 0.4 + 2 * seed;
                    return std::vector<double>{qMax * (1 - std::exp(-t / 1.5))};
                  });
  const FigureOutput o = composeOne(ctx);
  ASSERT_EQ(o.layouts.size(), 2u);
  for (const PlotLayout& L : o.layouts) expectTextsClear(L);
  ASSERT_TRUE(std::filesystem::exists(dir + "/fig6.png"));
  const Image fig = readPng(dir + "/fig6.png").image;
  EXPECT_EQ(test::inkOnBorder(fig), 0);
  test::expectMatchesReference(fig, "figure_fig6.png");
}

}  // namespace
}  // namespace saw
