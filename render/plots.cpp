#include "render/plots.h"

#include <filesystem>
#include <stdexcept>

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

}  // namespace

PlotLayout plotSeries(const SeriesPlotRequest& r, const std::string& outPath) {
  const AxisUnit xu = axisUnitFor(r.xColumn), yu = axisUnitFor(r.yColumn);
  PlotSpec spec;
  spec.title = r.title;
  spec.xLabel = xu.label;
  spec.yLabel = yu.label;
  spec.zeroLine = true;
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
  return PlotBackend::draw(spec, outPath);
}

PlotLayout plotSweep(std::span<const SweepPoint> points, const std::string& xColumn, const std::string& yColumn,
                     const std::string& title, const std::string& outPath) {
  const SweepCurve c{"", std::vector<SweepPoint>(points.begin(), points.end())};
  return plotSweepCurves(std::span<const SweepCurve>(&c, 1), xColumn, yColumn, title, outPath);
}

PlotLayout plotSweepCurves(std::span<const SweepCurve> curves, const std::string& xColumn, const std::string& yColumn,
                           const std::string& title, const std::string& outPath) {
  const AxisUnit xu = axisUnitFor(xColumn), yu = axisUnitFor(yColumn);
  PlotSpec spec;
  spec.title = title;
  spec.xLabel = xu.label;
  spec.yLabel = yu.label;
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

std::vector<std::string> writeRunPlots(std::span<const Sample> series, const std::string& outDir,
                                       const std::string& sceneName) {
  SeriesPlotRequest r;
  r.tables.push_back(tableFromSamples(series));
  std::vector<std::string> written;
  const std::filesystem::path dir(outDir);
  for (const char* column : {"q", "dx_cm"}) {
    r.yColumn = column;
    r.title = sceneName;
    for (const char* ext : {".png", ".svg"}) {
      const std::string path = (dir / (std::string(column) + ext)).string();
      plotSeries(r, path);
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace saw
