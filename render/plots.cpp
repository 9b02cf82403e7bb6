#include "render/plots.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "render/plot_backend.h"

namespace saw {

namespace {

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v);
  for (double& x : out) x *= factor;
  return out;
}

const std::vector<double>& columnOf(const SeriesTable& t, const std::string& name) {
  const int c = t.column(name);
  if (c < 0) {
    std::string have;
    for (const std::string& s : t.columns) have += (have.empty() ? "" : ", ") + s;
    throw std::runtime_error(t.source + ": no column '" + name + "' (columns: " + have + ")");
  }
  return t.values[static_cast<std::size_t>(c)];
}

std::string general(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Rows the plot cannot show: a note for those with a non-finite x or y (left out), an error for a
// finite value beyond kMaxPlotMagnitude (PLplot's axis arithmetic overflows near 1e308).
std::string screenRows(const SeriesTable& t, const SeriesPlotRequest& r) {
  const std::vector<double>& x = columnOf(t, r.xColumn);
  const std::vector<double>& y = columnOf(t, r.yColumn);
  std::size_t dropped = 0, first = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    for (const auto& [name, v] : {std::pair{r.xColumn, x[i]}, std::pair{r.yColumn, y[i]}})
      if (std::isfinite(v) && std::abs(v) > kMaxPlotMagnitude)
        throw std::runtime_error(t.source + ": data row " + std::to_string(i + 1) + ": " + name + " = " +
                                 general(v) + " is beyond +-" + general(kMaxPlotMagnitude) +
                                 ", which a plot axis cannot span");
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      if (dropped++ == 0) first = i;
    }
  }
  if (dropped == 0) return {};
  return t.source + ": " + std::to_string(dropped) + " of " + std::to_string(t.rows()) + " rows left out of the plot: " +
         r.xColumn + " or " + r.yColumn + " is not a finite number (inf, nan or empty; first at data row " +
         std::to_string(first + 1) + ": " + r.xColumn + " = " + general(x[first]) + ", " + r.yColumn + " = " +
         general(y[first]) + ")";
}

// A percentage's axis runs from 0 to 100 %, its error bars clipped there.
void showWholeRange(PlotSpec& spec, const AxisUnit& y) {
  if (!y.percentage) return;
  spec.yMin = 0;
  spec.yMax = 100;
}

}  // namespace

SeriesPlot plotSeries(const SeriesPlotRequest& r, const std::string& outPath) {
  SeriesPlot out;
  for (const SeriesTable& t : r.tables)
    if (std::string n = screenRows(t, r); !n.empty()) out.notes.push_back(std::move(n));
  const AxisUnit xu = axisUnitFor(r.xColumn), yu = axisUnitFor(r.yColumn);
  PlotSpec spec;
  spec.title = r.title;
  spec.sceneHash = r.sceneHash;
  spec.xLabel = xu.label;
  spec.yLabel = yu.label;
  spec.zeroLine = true;
  showWholeRange(spec, yu);
  for (std::size_t i = 0; i < r.tables.size(); ++i) {
    const SeriesTable& t = r.tables[i];
    PlotCurve c;
    c.x = scaled(columnOf(t, r.xColumn), xu.scale);
    c.y = scaled(columnOf(t, r.yColumn), yu.scale);
    if (!r.errColumn.empty()) {
      c.yErr = scaled(columnOf(t, r.errColumn), yu.scale);
      c.markers = true;
    }
    // A legend only when there is something to tell apart.
    if (i < r.labels.size())
      c.label = r.labels[i];
    else if (r.tables.size() > 1)
      c.label = std::filesystem::path(t.source).parent_path().filename().string().empty()
                    ? t.source
                    : std::filesystem::path(t.source).parent_path().filename().string();
    spec.curves.push_back(std::move(c));
  }
  out.layout = PlotBackend::draw(spec, outPath);
  return out;
}

// The page every sweep and band plot starts from: title, provenance, axis labels, the y column's range.
static PlotSpec specFor(const std::string& title, const std::string& sceneHash, const std::string& xLabel, const AxisUnit& yu) {
  PlotSpec spec;
  spec.title = title;
  spec.sceneHash = sceneHash;
  spec.xLabel = xLabel;
  spec.yLabel = yu.label;
  showWholeRange(spec, yu);
  return spec;
}

PlotLayout plotSweep(std::span<const SweepPoint> points, const std::string& xColumn, const std::string& yColumn,
                     const std::string& title, const std::string& outPath, const std::string& sceneHash) {
  const SweepCurve c{"", std::vector<SweepPoint>(points.begin(), points.end())};
  return plotSweepCurves(std::span<const SweepCurve>(&c, 1), xColumn, yColumn, title, outPath, sceneHash);
}

PlotLayout plotSweepCurves(std::span<const SweepCurve> curves, const std::string& xColumn, const std::string& yColumn,
                           const std::string& title, const std::string& outPath, const std::string& sceneHash) {
  const AxisUnit xu = axisUnitFor(xColumn), yu = axisUnitFor(yColumn);
  PlotSpec spec = specFor(title, sceneHash, xu.label, yu);
  for (const SweepCurve& sc : curves) {
    PlotCurve c;
    c.markers = true;
    c.label = sc.label;
    for (const SweepPoint& p : sc.points) {
      c.x.push_back(p.parameter * xu.scale);
      c.y.push_back(p.mean * yu.scale);
      c.yErr.push_back(p.stdDev * yu.scale);
    }
    spec.curves.push_back(std::move(c));
  }
  return PlotBackend::draw(spec, outPath);
}

PlotLayout plotSweepCategories(std::span<const SweepPoint> points, const std::vector<std::string>& categories,
                               const std::string& xLabel, const std::string& yColumn, const std::string& title,
                               const std::string& outPath, const std::string& sceneHash) {
  const AxisUnit yu = axisUnitFor(yColumn);
  PlotSpec spec = specFor(title, sceneHash, xLabel, yu);
  spec.xCategories = categories;
  PlotCurve c;
  c.markers = true;
  for (const SweepPoint& p : points) {
    c.x.push_back(p.parameter);
    c.y.push_back(p.mean * yu.scale);
    c.yErr.push_back(p.stdDev * yu.scale);
  }
  spec.curves.push_back(std::move(c));
  return PlotBackend::draw(spec, outPath);
}

PlotLayout plotMeanBands(std::span<const MeanBand> bands, const std::string& xColumn, const std::string& yColumn,
                         const std::string& title, const std::string& outPath, const std::string& sceneHash) {
  const AxisUnit xu = axisUnitFor(xColumn), yu = axisUnitFor(yColumn);
  PlotSpec spec = specFor(title, sceneHash, xu.label, yu);
  spec.zeroLine = true;
  for (const MeanBand& b : bands) {
    PlotCurve c;
    c.label = b.label;
    c.x = scaled(b.x, xu.scale);
    c.y = scaled(b.mean, yu.scale);
    for (std::size_t i = 0; i < b.mean.size() && i < b.stdErr.size(); ++i) {
      const double e = std::isfinite(b.stdErr[i]) ? b.stdErr[i] : 0;
      c.bandLo.push_back((b.mean[i] - e) * yu.scale);
      c.bandHi.push_back((b.mean[i] + e) * yu.scale);
    }
    spec.curves.push_back(std::move(c));
  }
  return PlotBackend::draw(spec, outPath);
}

std::vector<std::string> writeRunPlots(std::span<const Sample> series, const std::string& outDir,
                                       const std::string& sceneName, const std::string& sceneHash) {
  SeriesPlotRequest r;
  r.tables.push_back(tableFromSamples(series));
  r.title = sceneName;
  r.sceneHash = sceneHash;
  std::vector<std::string> written;
  const std::filesystem::path dir(outDir);
  for (const char* column : {"q", "dx_cm"}) {
    r.yColumn = column;
    const std::string png = (dir / (std::string(column) + ".png")).string();
    plotSeries(r, png);  // and its .svg twin
    written.push_back(png);
    written.push_back(PlotBackend::vectorTwin(png));
  }
  return written;
}

}  // namespace saw
