// Composing the paper's figures from the run folders: snapshot panels (Figs. 2, 5), time series
// (Figs. 3, 4, 6b, 8) and parameter plots with error bars over seeds (Figs. 6a, 7), plus the movies
// fig2b.mp4, fig2c.mp4 and fig8.mp4. Everything is drawn with render/ (plots, panel, png_io).
#pragma once

#include <string>
#include <vector>

#include "app/studies/figures_plan.h"
#include "render/plot_backend.h"
#include "render/series_table.h"

namespace saw {

struct FigureOutput {
  std::string figure;               // "fig5"
  std::vector<std::string> files;   // written, relative to ctx.outDir
  std::vector<std::string> problems;  // what could not be drawn and why
  // The layout of each plot drawn (PlotBackend's: every text box, the legend, the axis windows), in
  // the order of files; the figure tests check them.
  std::vector<PlotLayout> layouts;
};

// Compose the figures in ctx.figures; never throws for missing data (each gap is a problem entry).
std::vector<FigureOutput> composeFigures(const FiguresContext& ctx);

// Helpers shared with the report.
std::string runFolder(const FigureSweep& s, std::size_t i);       // outDir/runs/<stem>/<folder>
// Index of the first run (lowest seed) for each value of the first axis (or the only point).
std::vector<std::size_t> firstSeedRuns(const FigureSweep& s);
// Runs grouped by the value of the first axis, in axis order (one group when there is no axis).
std::vector<std::vector<std::size_t>> runsByPoint(const FigureSweep& s);
// The run's series.csv, or an empty table.
SeriesTable loadSeries(const FigureSweep& s, std::size_t i);
// Mean and standard deviation (standardError: the standard error of the mean) over runs of a column at
// common times, subsampled every `every` rows.
SeriesTable meanOverRuns(const std::vector<SeriesTable>& tables, const std::string& column, int every,
                         const std::string& source, bool standardError = false);

}  // namespace saw
