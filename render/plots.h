// The figures of a run and of the plot command, built on PlotBackend: any series.csv column against t
// (or another column) with several runs overlaid and a legend (Figs. 3, 4, 6b, 8), and a value against
// a swept parameter with mean +- standard deviation error bars (Figs. 6a, 7).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "render/plot_backend.h"
#include "render/series_table.h"
#include "sim/sample.h"

namespace saw {

struct SeriesPlotRequest {
  std::vector<SeriesTable> tables;  // one curve per table
  std::vector<std::string> labels;  // legend entries (default: each table's source); one per table
  std::string xColumn = "t";
  std::string yColumn = "q";
  std::string errColumn;            // optional column of +- error bar sizes (sweep tables)
  std::string title;
  std::string sceneHash;            // provenance of the PNG (PlotSpec::sceneHash); empty: unknown
};

// Values beyond +-kMaxPlotMagnitude (as stored in the table) are refused: a linear axis
// spanning them overflows in PLplot's tick arithmetic and draws nothing.
inline constexpr double kMaxPlotMagnitude = 1e100;

// What plotSeries drew: the layout, and per table a note on the rows it left out (no notes: every
// row was drawn).
struct SeriesPlot {
  PlotLayout layout;
  std::vector<std::string> notes;
};

// Throws std::runtime_error naming the table and column when a column is missing, and naming the table,
// row and value when a value is beyond kMaxPlotMagnitude. Rows with a non-finite x or y are left out
// and said so in the notes (how many and the first of them).
SeriesPlot plotSeries(const SeriesPlotRequest& request, const std::string& outPath);

// One point per parameter value: mean and standard deviation over repeats.
struct SweepPoint {
  double parameter = 0, mean = 0, stdDev = 0;
};
// sceneHash: provenance of the PNG (PlotSpec::sceneHash). Every plot writes a .png's .svg twin.
PlotLayout plotSweep(std::span<const SweepPoint> points, const std::string& xColumn, const std::string& yColumn,
                     const std::string& title, const std::string& outPath, const std::string& sceneHash = {});
// The same against named values: point parameters are positions 0 … n-1 in categories.
PlotLayout plotSweepCategories(std::span<const SweepPoint> points, const std::vector<std::string>& categories,
                               const std::string& xLabel, const std::string& yColumn, const std::string& title,
                               const std::string& outPath, const std::string& sceneHash = {});
// Several such curves, each with a legend entry (empty label: none).
struct SweepCurve {
  std::string label;
  std::vector<SweepPoint> points;
};
PlotLayout plotSweepCurves(std::span<const SweepCurve> curves, const std::string& xColumn, const std::string& yColumn,
                           const std::string& title, const std::string& outPath, const std::string& sceneHash = {});

// A mean over repeats against x with a shaded band of +- its standard error (Figs. 3, 4): one curve
// and one band per entry, the label in the legend.
struct MeanBand {
  std::string label;
  std::vector<double> x, mean, stdErr;  // SI units of the columns (scaled to the axis units here)
};
PlotLayout plotMeanBands(std::span<const MeanBand> bands, const std::string& xColumn, const std::string& yColumn,
                         const std::string& title, const std::string& outPath, const std::string& sceneHash = {});

// q.png, q.svg, dx_cm.png, dx_cm.svg of a run into outDir, the PNGs with the run's scene hash; returns
// the paths written.
std::vector<std::string> writeRunPlots(std::span<const Sample> series, const std::string& outDir,
                                       const std::string& sceneName, const std::string& sceneHash = {});

}  // namespace saw
