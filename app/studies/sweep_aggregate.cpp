#include "app/studies/sweep_aggregate.h"
#include "app/cli/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "app/run/run_record.h"
#include "app/scene/enum_names.h"
#include "app/run/provenance.h"
#include "app/studies/figures_claims.h"
#include "app/studies/sweep_runner.h"
#include "app/scene/units.h"
#include "render/series_table.h"

namespace saw {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double lastFinite(const std::vector<double>& y) {
  for (std::size_t i = y.size(); i-- > 0;)
    if (std::isfinite(y[i])) return y[i];
  return kNaN;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "nan";
  return printfNumber("%.8g", v);
}

}  // namespace

double windowMean(const std::vector<double>& t, const std::vector<double>& y, double averageFrom, double averageTo) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size() && i < y.size(); ++i) {
    if (t[i] >= averageFrom - 1e-9 && t[i] <= averageTo + 1e-9 && std::isfinite(y[i])) {
      sum += y[i];
      ++n;
    }
  }
  return n ? sum / n : kNaN;
}

const std::vector<std::string>& aggregatedBedColumns() {
  // The real-valued series columns from dy_cm on: the bed's state, appended after the paper's.
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    bool bed = false;
    for (const SeriesColumn& c : seriesColumns()) {
      bed = bed || std::string(c.name) == "dy_cm";
      if (bed && c.real && std::string(c.name) != "lacey_beads_per_cell") n.push_back(c.name);
    }
    return n;
  }();
  return names;
}
bool RunSummary::completed() const { return status == nameOf(RunStatus::Completed); }

RunSummary summarizeRun(const std::string& dir, double averageFrom) {
  RunSummary s;
  s.qMean = s.qFinal = s.dxFinal = s.qExitFinal = s.dxMean = s.runtime = s.cpuSeconds = s.tEnd = s.t90 = s.q0 = kNaN;
  s.bedMeans.assign(aggregatedBedColumns().size(), kNaN);
  const std::optional<RunRecord> record = readRunRecord(dir);
  s.status = record ? nameOf(record->status) : "incomplete";
  if (record) {
    s.runtime = record->wallSeconds();
    s.cpuSeconds = record->cpuSeconds();
    s.commit = record->commit;
  }
  if (!std::filesystem::exists(dir + "/series.csv")) {
    s.status = "missing";
    return s;
  }
  SeriesTable tab;
  try {
    tab = readSeriesCsv(dir + "/series.csv");
  } catch (const std::exception&) {
    s.status = "unreadable";
    return s;
  }
  const int it = tab.column("t"), iq = tab.column("q"), idx = tab.column("dx_cm"), iqe = tab.column("q_exit");
  if (it < 0 || tab.rows() == 0) return s;
  const auto& t = tab.values[it];
  s.tEnd = t.back();
  if (iq >= 0) {
    s.qMean = windowMean(t, tab.values[iq], averageFrom);
    s.qFinal = lastFinite(tab.values[iq]);
    // t90 as the figures' saturation claim measures it: towards this run's own window mean.
    const Growth g = growthOf(t, tab.values[iq], s.qMean);
    s.t90 = g.tSat;
    s.q0 = g.q0;
  }
  if (idx >= 0) {
    s.dxMean = windowMean(t, tab.values[idx], averageFrom);
    s.dxFinal = lastFinite(tab.values[idx]);
  }
  if (iqe >= 0) s.qExitFinal = lastFinite(tab.values[iqe]);
  for (std::size_t k = 0; k < s.bedMeans.size(); ++k) {
    const int c = tab.column(aggregatedBedColumns()[k]);
    if (c >= 0) s.bedMeans[k] = windowMean(t, tab.values[c], averageFrom);
  }
  return s;
}

std::vector<RunSummary> aggregateSweep(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                       const std::string& sweepDir, const std::vector<std::string>& expectedHashes,
                                       bool includeIncomplete) {
  std::vector<RunSummary> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& r = runs[i];
    const std::string dir = sweepDir + "/" + r.folder;
    RunSummary s = summarizeRun(dir, spec.averageFrom);
    if (i < expectedHashes.size() && !expectedHashes[i].empty() && s.status != "missing") {
      const std::optional<RunRecord> record = readRunRecord(dir);
      if (record && record->sceneHash != expectedHashes[i]) s.status = "other_scene";
    }
    if (!s.completed() && !includeIncomplete) {
      s.qMean = s.qFinal = s.dxFinal = s.qExitFinal = s.dxMean = s.t90 = s.q0 = kNaN;
      s.bedMeans.assign(s.bedMeans.size(), kNaN);
    }
    s.axisValues = r.axisValues;
    s.seed = r.seed;
    s.folder = r.folder;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> describeUnfinished(const std::vector<RunSummary>& rows, const std::string& sweepDir) {
  std::vector<std::string> out;
  for (const RunSummary& r : rows) {
    if (r.completed()) continue;
    std::string d = sweepDir + "/" + r.folder + " (" + (r.status.empty() ? std::string("no status") : r.status);
    if (std::isfinite(r.tEnd) && r.status != "other_scene") d += " at t = " + num(r.tEnd) + " s";
    out.push_back(d + ")");
  }
  return out;
}

bool sweptValueSi(const std::string& written, double& si, std::string& unit) {
  char* end = nullptr;
  const double plain = std::strtod(written.c_str(), &end);
  if (!written.empty() && end != written.c_str() && *end == '\0' && std::isfinite(plain)) {
    si = plain;
    unit.clear();
    return true;
  }
  // A number with a unit parses as exactly one quantity, since every unit has one dimension.
  for (Quantity q : {Quantity::Length, Quantity::Time, Quantity::Frequency, Quantity::Mass, Quantity::Density,
                     Quantity::Pressure, Quantity::Speed, Quantity::Acceleration, Quantity::MassPerTime,
                     Quantity::Dimensionless}) {
    try {
      si = parseQuantity(written, q);
      unit = q == Quantity::Dimensionless ? "1" : siUnitSymbol(q);
      return true;
    } catch (const QuantityError&) {
    }
  }
  return false;
}

std::string sweptSiColumn(const SweepAxis& axis) {
  std::string unit;
  for (const std::string& v : axis.values) {
    double si = 0;
    std::string u;
    if (!sweptValueSi(v, si, u)) return {};
    if (u.empty()) continue;
    if (!unit.empty() && u != unit) return {};
    unit = u;
  }
  return unit.empty() ? std::string() : axis.name + "_" + (unit == "1" ? std::string("SI") : unit);
}

std::string aggregateCsv(const SweepSpec& spec, const std::vector<RunSummary>& rows) {
  auto cell = [](const std::string& v) {
    if (v.find_first_of(",\"") == std::string::npos) return v;
    std::string e = "\"";
    for (char c : v) e += c == '"' ? std::string("\"\"") : std::string(1, c);
    return e + "\"";
  };
  std::vector<bool> siColumn;
  std::string o;
  for (const SweepAxis& a : spec.axes) {
    const std::string si = sweptSiColumn(a);
    o += cell(a.name) + "," + (si.empty() ? "" : cell(si) + ",");
    siColumn.push_back(!si.empty());
  }
  o += "seed,q_mean,q_final,dx_cm_final,q_exit_final,runtime_s,status";
  for (const std::string& c : aggregatedBedColumns()) o.append(",").append(c).append("_mean");
  o += ",dx_cm_mean,t90_s,cpu_s\n";
  for (const RunSummary& r : rows) {
    for (std::size_t k = 0; k < r.axisValues.size(); ++k) {
      o += cell(r.axisValues[k]) + ",";
      if (k < siColumn.size() && siColumn[k]) {
        double si = 0;
        std::string unit;
        o += (sweptValueSi(r.axisValues[k], si, unit) ? num(si) : std::string("nan")) + ",";
      }
    }
    o += std::to_string(r.seed) + "," + num(r.qMean) + "," + num(r.qFinal) + "," + num(r.dxFinal) + "," +
         num(r.qExitFinal) + "," + num(r.runtime) + "," + r.status;
    for (std::size_t k = 0; k < aggregatedBedColumns().size(); ++k)
      o.append(",").append(num(k < r.bedMeans.size() ? r.bedMeans[k] : kNaN));  // append: GCC 12 warns falsely on "," + string
    o.append(",").append(num(r.dxMean)).append(",").append(num(r.t90)).append(",").append(num(r.cpuSeconds)).append("\n");
  }
  return o;
}

Spread spreadOf(const std::vector<double>& v) {
  Spread s;
  double sum = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x, ++s.n;
  if (s.n == 0) {
    s.mean = s.stdDev = s.stdErr = kNaN;
    return s;
  }
  s.mean = sum / s.n;
  double ss = 0;
  for (double x : v)
    if (std::isfinite(x)) ss += (x - s.mean) * (x - s.mean);
  s.stdDev = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0;
  s.stdErr = s.n > 1 ? s.stdDev / std::sqrt(static_cast<double>(s.n)) : 0;
  return s;
}

bool isAggregateTable(const SeriesTable& t) { return t.column("seed") >= 0 && t.column("status") >= 0; }

AggregatePlotData aggregateForPlot(const SeriesTable& t, const std::string& xColumn, const std::string& yColumn) {
  if (!isAggregateTable(t)) throw std::runtime_error(t.source + ": not a sweep aggregate (no seed and status columns)");
  auto need = [&](const std::string& name) {
    const int c = t.column(name);
    if (c < 0) {
      std::string have;
      for (const std::string& s : t.columns) have += (have.empty() ? "" : ", ") + s;
      throw std::runtime_error(t.source + ": no column '" + name + "' (columns: " + have + ")");
    }
    return static_cast<std::size_t>(c);
  };
  auto numeric = [&](std::size_t c) {
    bool any = false;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (std::isfinite(t.values[c][r])) any = true;
      else if (!t.text.empty() && !t.text[c][r].empty() && t.text[c][r] != "nan") return false;
    }
    return any;
  };
  // The swept columns are those before seed.
  const std::size_t seedCol = need("seed"), statusCol = need("status"), y = need(yColumn);
  AggregatePlotData out;
  out.xColumn = xColumn;
  if (out.xColumn.empty())
    for (std::size_t c = 0; c < seedCol && out.xColumn.empty(); ++c)
      if (numeric(c)) out.xColumn = t.columns[c];
  if (out.xColumn.empty()) throw std::runtime_error(t.source + ": no swept column holds numbers; name one with --x");
  const std::size_t x = need(out.xColumn);
  if (!numeric(x)) {
    std::string hint;
    for (std::size_t c = 0; c < seedCol; ++c)
      if (t.columns[c].rfind(out.xColumn + "_", 0) == 0) hint = " (its numbers in SI are column " + t.columns[c] + ")";
    throw std::runtime_error(t.source + ": column " + out.xColumn + " does not hold numbers" + hint);
  }
  // The other swept columns tell curves apart; an axis and its SI twin are one parameter.
  std::vector<std::size_t> others;
  for (std::size_t c = 0; c < seedCol; ++c) {
    const std::string& n = t.columns[c];
    if (c == x || out.xColumn.rfind(n + "_", 0) == 0 || n.rfind(out.xColumn + "_", 0) == 0) continue;
    if (c + 1 < seedCol && t.columns[c + 1].rfind(n + "_", 0) == 0) continue;  // the written twin of an SI column
    others.push_back(c);
  }
  std::vector<std::string> keys;
  std::vector<std::vector<std::pair<double, double>>> points;  // per curve: (x, y) of each completed run
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.text.empty() || t.text[statusCol][r] != nameOf(RunStatus::Completed) || !std::isfinite(t.values[x][r])) continue;
    std::string key;
    for (std::size_t c : others) key += (key.empty() ? "" : ", ") + t.columns[c] + " = " + t.text[c][r];
    auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      points.emplace_back();
      it = keys.end() - 1;
    }
    points[static_cast<std::size_t>(it - keys.begin())].emplace_back(t.values[x][r], t.values[y][r]);
  }
  if (keys.empty()) throw std::runtime_error(t.source + ": no completed run to plot");
  for (std::size_t k = 0; k < keys.size(); ++k) {
    AggregateCurve curve;
    curve.label = keys[k];
    std::vector<double> xs;
    for (const auto& p : points[k]) xs.push_back(p.first);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    for (double xv : xs) {
      std::vector<double> ys;
      for (const auto& p : points[k])
        if (p.first == xv) ys.push_back(p.second);
      const Spread sp = spreadOf(ys);
      curve.x.push_back(xv);
      curve.mean.push_back(sp.mean);
      curve.stdDev.push_back(sp.n > 0 ? sp.stdDev : kNaN);
      curve.n.push_back(sp.n);
    }
    out.curves.push_back(std::move(curve));
  }
  return out;
}

}  // namespace saw
