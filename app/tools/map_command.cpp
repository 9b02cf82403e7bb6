#include "app/tools/map_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/report/number_format.h"
#include "app/report/statistics.h"
#include "app/report/table.h"
#include "app/run/output_files.h"
#include "app/scene/units.h"
#include "app/studies/sweep_aggregate.h"
#include "app/tools/phase_classes.h"
#include "render/phase_map.h"
#include "render/plot_backend.h"
#include "render/series_table.h"

namespace saw {
namespace {

constexpr double kStandardGravity = 9.80665;  // [m/s^2], the g of Gamma

// One file's cells: the value of every completed run, by (x, y) in SI.
struct Cells {
  std::map<std::pair<double, double>, std::vector<double>> values;
};

// The quantity of an SI column by its unit suffix ("drive.frequency_Hz": Frequency), for a display unit.
Quantity quantityOfColumn(const std::string& column) {
  const auto ends = [&](const std::string& s) {
    return column.size() > s.size() && column.compare(column.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_Hz")) return Quantity::Frequency;
  if (ends("_m")) return Quantity::Length;
  if (ends("_s")) return Quantity::Time;
  if (ends("_Pa")) return Quantity::Pressure;
  throw UsageError("a display unit needs a column in SI units (drive.frequency_Hz, drive.amplitude_m, ..._s, ..._Pa); '" +
                   column + "' is none");
}

// The factor from a column's SI values to the display unit ("cm" for a _m column: 100).
double displayFactor(const std::string& column, const std::string& unit) {
  if (unit.empty()) return 1;
  try {
    return 1 / parseQuantity("1 " + unit, quantityOfColumn(column));
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    throw UsageError("unit '" + unit + "' for column '" + column + "': " + e.what());
  }
}

double numberOption(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v == 0)
    throw UsageError(option + " expects a finite, nonzero number, found '" + text + "'");
  return v;
}

// The cells of each of `values`, read in one pass over the file.
std::vector<Cells> readCells(const std::string& file, const std::string& x, const std::string& y,
                             const std::vector<std::string>& values) {
  const SeriesTable t = readCsvTable(file);
  if (!isAggregateTable(t)) throw UsageError(file + ": not a sweep's aggregate.csv (no seed and status columns)");
  std::vector<std::string> needed{x, y};
  needed.insert(needed.end(), values.begin(), values.end());
  for (const std::string& c : needed)
    if (t.column(c) < 0) throw UsageError(file + ": no column '" + c + "'");
  const int ix = t.column(x), iy = t.column(y), is = t.column("status");
  std::vector<Cells> cells(values.size());
  const std::size_t rows = t.values.empty() ? 0 : t.values[0].size();
  for (std::size_t r = 0; r < rows; ++r) {
    if (t.text[is][r] != "completed") continue;
    const double xv = t.values[ix][r], yv = t.values[iy][r];
    if (!std::isfinite(xv) || !std::isfinite(yv))
      throw UsageError(file + ": row " + std::to_string(r + 2) + " has no number in '" + x + "' or '" + y +
                       "' (map the SI columns of the axes, e.g. drive.frequency_Hz)");
    for (std::size_t v = 0; v < values.size(); ++v) cells[v].values[{xv, yv}].push_back(t.values[t.column(values[v])][r]);
  }
  if (cells.empty() || cells[0].values.empty()) throw UsageError(file + ": no completed run");
  return cells;
}

// An axis label: the column, or, shown in a unit, the column without its SI suffix and the unit
// ("drive.amplitude_m" in cm: "drive.amplitude [cm]").
std::string withUnit(const std::string& column, const std::string& unit) {
  if (unit.empty()) return column;
  std::string out = column.substr(0, column.rfind('_'));
  out.append(" [").append(unit).append("]");
  return out;
}

std::vector<double> sortedUnique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// A cell's text: the mean to two significant digits below 10 in magnitude, else to the unit.
std::string cellText(double mean) {
  if (!std::isfinite(mean)) return {};
  return formatNumber(mean, std::abs(mean) >= 10 ? fixedDigits(0) : significantDigits(2));
}

// "15 Hz,0.5 cm,Figs. 2-4": a marked point in SI and its label.
PhaseMapMark parseMark(const std::string& text, double fx, double fy) {
  const std::vector<std::string> parts = splitCommaList(text);
  double x = 0, y = 0;
  std::string ux, uy;
  if (parts.size() < 2 || !sweptValueSi(parts[0], x, ux) || !sweptValueSi(parts[1], y, uy))
    throw UsageError("--mark expects X,Y[,LABEL] with X and Y as the sweep writes them (15 Hz,0.5 cm,Fig. 2), found '" +
                     text + "'");
  PhaseMapMark m{x * fx, y * fy, {}};
  for (std::size_t k = 2; k < parts.size(); ++k) m.label += (k > 2 ? "," : "") + parts[k];
  return m;
}

// A grid's table: a row per y, a column per x, headed in the display units.
Table gridTable(const std::vector<double>& xs, double fx, const std::string& xLabel, const std::string& yLabel) {
  Table table;
  table.columns.push_back({"y", yLabel + " \\ " + xLabel, {}});
  for (std::size_t i = 0; i < xs.size(); ++i)
    table.columns.push_back({std::string("x").append(std::to_string(i + 1)), formatNumber(xs[i] * fx, significantDigits(3)), {}});
  return table;
}

// A cell's values (one per completed run), times `scale`; none where the cell has no run.
std::vector<double> cellValues(const Cells& cells, double x, double y, double scale) {
  std::vector<double> v;
  if (auto it = cells.values.find({x, y}); it != cells.values.end())
    for (double e : it->second) v.push_back(e * scale);
  return v;
}

// The states of every cell (app/tools/phase_classes.h) as one grid table per file, from the runs' ⟨q⟩_t,
// ⟨Δx_cm⟩_t and ⟨Δy_cm⟩_t whatever --value maps.
std::string classesTables(const std::vector<std::string>& files, const std::vector<std::string>& labels,
                          const std::string& xc, const std::string& yc, const std::vector<double>& xs,
                          const std::vector<double>& ys, double fx, double fy, const std::string& xLabel,
                          const std::string& yLabel) {
  std::string out =
      "The state of each cell from its seeds' means and their 95 % Student-t intervals: **separates** where "
      "⟨q⟩_t lies above " + formatNumber(kSeparatesQ, fixedDigits(0)) + " % and |⟨Δx_cm⟩_t| above " +
      formatNumber(kSeparatesDxMm, fixedDigits(0)) + " mm, **layered** where ⟨Δy_cm⟩_t lies above " +
      formatNumber(kLayeredDyMm, fixedDigits(0)) + " mm, **neither** where every interval lies short of its "
      "threshold; \"undecided\" names the class whose interval straddles its threshold, \"one seed\" gives the "
      "state by the values alone, without an interval.\n\n";
  for (std::size_t p = 0; p < files.size(); ++p) {
    const std::vector<Cells> c = readCells(files[p], xc, yc, {"q_mean", "dx_cm_mean", "dy_cm_mean"});
    const Cells &q = c[0], &dx = c[1], &dy = c[2];
    Table table = gridTable(xs, fx, xLabel, yLabel);
    for (double y : ys) {
      std::vector<TableCell> row{numberCell(y * fy)};
      for (double x : xs) {
        const PhaseCell cell{cellValues(q, x, y, 1), cellValues(dx, x, y, 1000), cellValues(dy, x, y, 1000)};
        row.push_back(textCell(phaseStateText(cell, classifyCell(cell))));
      }
      table.addRow(std::move(row));
    }
    out += (files.size() > 1 ? "**" + labels[p] + "** (" + files[p] + ")\n\n" : std::string()) + markdownTable(table) + "\n";
  }
  return out;
}

}  // namespace

int runMapCommand(const std::vector<std::string>& rawArgs) {
  CliArgs a;
  try {
    a = parseCliArgs(rawArgs,
                     {"--x", "--y", "--value", "--out", "--labels", "--title", "--x-unit", "--y-unit", "--value-scale",
                      "--value-label", "--gamma", "--speed", "--mark", "--table", "--classes"},
                     {});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (a.positional.empty()) throw UsageError("expected at least one aggregate.csv");
  for (const char* o : {"--x", "--y", "--value", "--out"})
    if (!a.options.count(o)) throw UsageError(std::string("--x, --y, --value and --out are required; ") + o + " is missing");
  const std::string xc = a.value("--x", ""), yc = a.value("--y", ""), vc = a.value("--value", "");
  const std::string xUnit = a.value("--x-unit", ""), yUnit = a.value("--y-unit", "");
  const double fx = displayFactor(xc, xUnit), fy = displayFactor(yc, yUnit);
  const double fv = a.options.count("--value-scale") ? numberOption("--value-scale", a.value("--value-scale", "")) : 1;
  std::vector<std::string> labels = a.options.count("--labels") ? splitCommaList(a.value("--labels", "")) : a.positional;
  if (labels.size() != a.positional.size())
    throw UsageError(std::string("--labels has ").append(std::to_string(labels.size())) + " entries for " +
                     std::to_string(a.positional.size()) + " files");

  std::vector<Cells> files;
  std::vector<double> xs, ys;
  for (const std::string& f : a.positional) {
    files.push_back(readCells(f, xc, yc, std::vector<std::string>{vc})[0]);
    for (const auto& [key, v] : files.back().values) xs.push_back(key.first), ys.push_back(key.second);
  }
  xs = sortedUnique(xs);
  ys = sortedUnique(ys);

  PhaseMapSpec spec;
  spec.title = a.value("--title", vc + " over " + xc + " and " + yc);
  spec.xLabel = withUnit(xc, xUnit);
  spec.yLabel = withUnit(yc, yUnit);
  spec.colourLabel = a.value("--value-label", vc);
  std::string tables;
  bool negative = false, positive = false;
  for (std::size_t p = 0; p < files.size(); ++p) {
    PhaseMapPanel panel;
    panel.title = labels[p];
    for (double x : xs) panel.x.push_back(x * fx);
    for (double y : ys) panel.y.push_back(y * fy);
    Table table = gridTable(xs, fx, spec.xLabel, spec.yLabel);
    for (double y : ys) {
      std::vector<TableCell> row{numberCell(y * fy)};
      for (double x : xs) {
        const stats::SampleSummary s = stats::summarize(cellValues(files[p], x, y, fv));
        panel.value.push_back(s.mean);
        panel.cellText.push_back(cellText(s.mean));
        negative = negative || s.mean < 0;
        positive = positive || s.mean > 0;
        row.push_back(textCell(s.n == 0   ? std::string("(no run)")
                               : s.n == 1 ? formatNumber(s.mean, significantDigits(3)) + " (n = 1)"
                                          : formatNumber(s.mean, significantDigits(3)) + " ± " +
                                                formatNumber(s.sd, significantDigits(2)) + " (n = " +
                                                std::to_string(s.n) + ")"));
      }
      table.addRow(std::move(row));
    }
    spec.panels.push_back(std::move(panel));
    tables += (files.size() > 1 ? "**" + labels[p] + "** (" + a.positional[p] + "): " : "") + spec.colourLabel +
              ", mean ± SD over seeds (n runs)\n\n" + markdownTable(table) + "\n";
  }
  spec.diverging = negative && positive;

  // Over a frequency-amplitude grid: Gamma = A (2 pi f)^2 / g, so A = Gamma g / (2 pi f)^2, and the peak
  // drive speed V = 2 pi f A, so A = V / (2 pi f); each over the frequency axis, in the display units.
  const auto addCurves = [&](const char* option, const std::string& symbol, const std::string& unit, auto amplitudeOf) {
    for (const std::string& text : splitCommaList(a.value(option, ""))) {
      if (quantityOfColumn(xc) != Quantity::Frequency || quantityOfColumn(yc) != Quantity::Length)
        throw UsageError(std::string(option) + " needs --x a frequency column (_Hz) and --y an amplitude column (_m)");
      const double v = numberOption(option, text);
      PhaseMapCurve c;
      c.label = symbol + " = " + text + unit;
      const double f0 = 0.5 * xs.front(), f1 = 1.5 * xs.back();
      for (int k = 0; k <= 400; ++k) {
        const double f = f0 + (f1 - f0) * k / 400.0;
        c.x.push_back(f * fx);
        c.y.push_back(amplitudeOf(v, 2 * std::numbers::pi * f) * fy);
      }
      spec.curves.push_back(std::move(c));
    }
  };
  addCurves("--gamma", "#gG", "", [](double gamma, double w) { return gamma * kStandardGravity / (w * w); });
  addCurves("--speed", "2#gpfA", " m/s", [](double speed, double w) { return speed / w; });
  for (const std::string& m : a.all("--mark")) spec.marks.push_back(parseMark(m, fx, fy));

  const std::string out = a.value("--out", "");
  drawPhaseMap(spec, out);
  if (const std::string twin = PlotBackend::vectorTwin(out); !twin.empty()) drawPhaseMap(spec, twin);
  if (a.options.count("--table")) writeFileAtomic(a.value("--table", ""), tables);
  if (a.options.count("--classes"))
    writeFileAtomic(a.value("--classes", ""),
                    classesTables(a.positional, labels, xc, yc, xs, ys, fx, fy, spec.xLabel, spec.yLabel));
  if (const std::string twin = PlotBackend::vectorTwin(out); !twin.empty())
    std::printf("wrote %s and %s\n", out.c_str(), twin.c_str());
  else
    std::printf("wrote %s\n", out.c_str());
  if (a.options.count("--table")) std::printf("wrote %s\n", a.value("--table", "").c_str());
  if (a.options.count("--classes")) std::printf("wrote %s\n", a.value("--classes", "").c_str());
  return kExitOk;
}

}  // namespace saw
