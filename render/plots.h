// The figures of a run and of the plot command, built on PlotBackend: any series.csv column against t
// (or another column) with several runs overlaid and a legend (Figs. 3, 4, 6b, 8), and a value against
// a swept parameter with mean +- standard deviation error bars (Figs. 6a, 7).
#pragma once

#include <span>
#include <string>
#include <vector>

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
};

// Values beyond +-kMaxPlotMagnitude (as stored in the table) are refused: a linear axis
// spanning them overflows in PLplot's tick arithmetic and draws nothing.
inline constexpr double kMaxPlotMagnitude = 1e100;

// Throws std::runtime_error naming the table and column when a column is missing, and naming the table,
// row and value when a value is beyond kMaxPlotMagnitude. Rows with a non-finite x or y are left out;
// the returned notes say, per table, how many and the first of them (empty: every row was drawn).
std::vector<std::string> plotSeries(const SeriesPlotRequest& request, const std::string& outPath);

// One point per parameter value: mean and standard deviation over repeats.
struct SweepPoint {
  double parameter = 0, mean = 0, stdDev = 0;
};
void plotSweep(std::span<const SweepPoint> points, const std::string& xColumn, const std::string& yColumn,
               const std::string& title, const std::string& outPath);

// q.png, q.svg, dx_cm.png, dx_cm.svg of a run into outDir; returns the paths written.
std::vector<std::string> writeRunPlots(std::span<const Sample> series, const std::string& outDir,
                                       const std::string& sceneName);

}  // namespace saw
