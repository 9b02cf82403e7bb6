// Plots and panels: series.csv read with NaN cells, PNG/SVG/PDF written (atomically) and non-empty, a
// sweep plot with error bars, a reference image for one q(t) plot, and the panel layout with letters.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <fstream>

#include "render/panel.h"
#include "render/plot_backend.h"
#include "render/plots.h"
#include "render/text_overlay.h"
#include "render_fixtures.h"

namespace saw {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sawtooth_test_plots_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A series.csv like the solver's: q rises, dx_cm in metres, NaN before the first sample with beads.
std::string writeSeries(const std::string& dir, const std::string& name, double qMax) {
  const std::string path = dir + "/" + name;
  std::ofstream f(path);
  f << "t,q,dx_cm,n_beads\n0,nan,nan,500\n";
  for (int i = 1; i <= 50; ++i) f << 0.1 * i << "," << qMax * (1 - std::exp(-0.1 * i)) << "," << 1e-3 * i << ",500\n";
  return path;
}

TEST(SeriesTable, ReadsHeaderAndNaN) {
  const std::string dir = tempDir("csv");
  const SeriesTable t = readSeriesCsv(writeSeries(dir, "series.csv", 50));
  ASSERT_EQ(t.columns.size(), 4u);
  EXPECT_EQ(t.column("dx_cm"), 2);
  EXPECT_EQ(t.rows(), 51u);
  EXPECT_TRUE(std::isnan(t.values[1][0]));
  EXPECT_NEAR(t.values[0][50], 5.0, 1e-12);
}

TEST(SeriesTable, MalformedRowNamesFileAndLine) {
  const std::string dir = tempDir("bad");
  const std::string path = dir + "/series.csv";
  std::ofstream(path) << "t,q\n0,1\n0.1,abc\n";
  try {
    readSeriesCsv(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
}

TEST(Plots, OverlaidRunsInEveryFormat) {
  const std::string dir = tempDir("formats");
  SeriesPlotRequest r;
  r.tables = {readSeriesCsv(writeSeries(dir, "a.csv", 50)), readSeriesCsv(writeSeries(dir, "b.csv", 30))};
  r.labels = {"horizontal", "vertical"};
  r.yColumn = "q";
  for (const char* ext : {".png", ".svg", ".pdf"}) {
    const std::string out = dir + "/q" + ext;
    plotSeries(r, out);
    ASSERT_TRUE(std::filesystem::exists(out)) << out;
    EXPECT_GT(std::filesystem::file_size(out), 2000u) << out;
    EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  }
  const PngFile png = readPng(dir + "/q.png");
  EXPECT_EQ(png.image.width, 1200);
  EXPECT_EQ(png.image.height, 800);
}

TEST(Plots, MissingColumnAndBadExtensionAreErrors) {
  const std::string dir = tempDir("errors");
  SeriesPlotRequest r;
  r.tables = {readSeriesCsv(writeSeries(dir, "a.csv", 50))};
  r.yColumn = "no_such_column";
  EXPECT_THROW(plotSeries(r, dir + "/x.png"), std::runtime_error);
  r.yColumn = "q";
  EXPECT_THROW(plotSeries(r, dir + "/x.jpg"), std::runtime_error);
}

TEST(Plots, SweepWithErrorBars) {
  const std::string dir = tempDir("sweep");
  const std::vector<SweepPoint> points = {{0, 40, 3}, {0.1, 42, 2.5}, {0.2, 45, 4}, {0.3, 47, 3}, {0.4, 48, 2}, {0.5, 2, 5}};
  plotSweep(points, "kappa", "q_mean", "⟨q⟩ against κ", dir + "/sweep.png");
  EXPECT_GT(std::filesystem::file_size(dir + "/sweep.png"), 2000u);
}

// A categorical axis spans every category, measured or not, half a slot from each side of the frame, and
// a point sits at its category's slot.
TEST(Plots, SweepAgainstNamedValues) {
  const std::string dir = tempDir("categories");
  const std::vector<SweepPoint> points = {{0, -21, 3.5}, {1, -19, 3.1}, {2, -4.6, 2.6}};
  const std::vector<std::string> names = {"2 g/s", "20 g/s", "200 g/s", "mindlin"};
  const PlotLayout L = plotSweepCategories(points, names, "tangential", "q_mean", "Δ against the law", dir + "/c.png");
  EXPECT_DOUBLE_EQ(L.xLo, -0.5);
  EXPECT_DOUBLE_EQ(L.xHi, 3.5);
  EXPECT_DOUBLE_EQ(L.xFactor, 1);  // no power of ten on a categorical axis
  EXPECT_NEAR(L.px(1.5), 0.5 * (L.data.x0 + L.data.x1), 1e-9);
  EXPECT_GT(std::filesystem::file_size(dir + "/c.png"), 2000u);
}

TEST(Plots, RunPlotsFromSamples) {
  const std::string dir = tempDir("run");
  std::vector<Sample> series(40);
  for (int i = 0; i < 40; ++i) {
    series[i].t = 0.1 * i;
    series[i].q = i;
    series[i].dxCm = 2e-4 * i;
  }
  const auto files = writeRunPlots(series, dir, "quickstart", "0123456789abcdef");
  EXPECT_EQ(files.size(), 4u);
  for (const std::string& f : files) EXPECT_GT(std::filesystem::file_size(f), 1000u) << f;
  // Every PNG carries its provenance: the build, the version and the run's scene hash.
  for (const char* png : {"q.png", "dx_cm.png"}) {
    std::map<std::string, std::string> text;
    for (const auto& [k, v] : readPng(dir + "/" + png).text) text[k] = v;
    EXPECT_EQ(text["sawtooth:scene-hash"], "0123456789abcdef") << png;
    EXPECT_FALSE(text["sawtooth:commit"].empty()) << png;
    EXPECT_EQ(text["sawtooth:version"], SAWTOOTH_VERSION) << png;
  }
}

// The q(t) plot against its reference (same metric and tolerance as the frames).
TEST(PlotRegression, QOfTMatchesReference) {
  const std::string dir = tempDir("regression");
  PlotSpec spec;
  spec.title = "q(t)";
  spec.xLabel = "t [s]";
  spec.yLabel = "q [%]";
  spec.widthPx = 600;
  spec.heightPx = 400;
  spec.zeroLine = true;
  PlotCurve c;
  for (int i = 0; i <= 100; ++i) {
    c.x.push_back(0.1 * i);
    c.y.push_back(60 * (1 - std::exp(-0.1 * i / 2)) - 10);
  }
  c.label = "horizontal";
  spec.curves.push_back(c);
  PlotBackend::draw(spec, dir + "/q.png");
  test::expectMatchesReference(readPng(dir + "/q.png").image, "plot_q.png");
}

TEST(Panel, GridWithLettersInABandAboveEachImage) {
  std::vector<Image> images;
  for (int i = 0; i < 5; ++i) images.emplace_back(100, 60, Rgb8{static_cast<std::uint8_t>(40 * i), 120, 200});
  TextOverlay text;
  PanelOptions o;
  o.columns = 3;
  o.gap = 4;
  PanelLayout layout;
  const Image p = composePanel(images, o, text, &layout);
  const int band = text.lineHeight(10) + 10 / 4;  // the letter size is at least 10 px
  EXPECT_EQ(p.width, 3 * 100 + 4 * 4);
  EXPECT_EQ(p.height, 2 * (60 + band) + 3 * 4);
  // The sixth cell stays white; the first image starts below its band, whose letter has dark pixels.
  EXPECT_EQ(p.pixel(p.width - 20, p.height - 20)[0], 255);
  EXPECT_EQ(layout.images[0].y0, 4 + band);
  int dark = 0;
  for (int y = 4; y < 4 + band; ++y)
    for (int x = 4; x < 40; ++x) dark += p.pixel(x, y)[0] < 100;
  EXPECT_GT(dark, 10);
  // Without letters or labels there is no band.
  o.letters = false;
  EXPECT_EQ(composePanel(images, o, text).height, 2 * 60 + 3 * 4);
  EXPECT_THROW(composePanel({}, o, text), std::invalid_argument);
}

}  // namespace
}  // namespace saw
