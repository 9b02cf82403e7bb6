#include "app/provenance.h"
#include "app/sweep_aggregate.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/json_file.h"
#include "app/sweep_runner.h"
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
  char b[40];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}

}  // namespace

double windowMean(const std::vector<double>& t, const std::vector<double>& y, double averageFrom) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size() && i < y.size(); ++i) {
    if (t[i] >= averageFrom - 1e-9 && std::isfinite(y[i])) {
      sum += y[i];
      ++n;
    }
  }
  return n ? sum / n : kNaN;
}

RunSummary summarizeRun(const std::string& dir, double averageFrom) {
  RunSummary s;
  s.qMean = s.qFinal = s.dxFinal = s.qExitFinal = s.dxMean = s.runtime = s.tEnd = kNaN;
  const nlohmann::json json = readJsonFileOrNull(dir + "/run.json");
  s.status = json.is_null() ? "incomplete" : jsonString(json, {"status"});
  s.runtime = jsonNumber(json, {"wall_time_s"});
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
  }
  if (idx >= 0) {
    s.dxMean = windowMean(t, tab.values[idx], averageFrom);
    s.dxFinal = lastFinite(tab.values[idx]);
  }
  if (iqe >= 0) s.qExitFinal = lastFinite(tab.values[iqe]);
  return s;
}

std::vector<RunSummary> aggregateSweep(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                       const std::string& sweepDir) {
  std::vector<RunSummary> out;
  for (const SweepRun& r : runs) {
    RunSummary s = summarizeRun(sweepDir + "/" + r.folder, spec.averageFrom);
    s.axisValues = r.axisValues;
    s.seed = r.seed;
    s.folder = r.folder;
    out.push_back(std::move(s));
  }
  return out;
}

std::string aggregateCsv(const SweepSpec& spec, const std::vector<RunSummary>& rows) {
  std::string o;
  for (const SweepAxis& a : spec.axes) o += a.name + ",";
  o += "seed,q_mean,q_final,dx_cm_final,q_exit_final,runtime_s,status\n";
  for (const RunSummary& r : rows) {
    for (const std::string& v : r.axisValues) {
      const bool quote = v.find_first_of(",\"") != std::string::npos;
      if (!quote) o += v + ",";
      else {
        std::string e = "\"";
        for (char c : v) e += c == '"' ? std::string("\"\"") : std::string(1, c);
        o += e + "\",";
      }
    }
    o += std::to_string(r.seed) + "," + num(r.qMean) + "," + num(r.qFinal) + "," + num(r.dxFinal) + "," +
         num(r.qExitFinal) + "," + num(r.runtime) + "," + r.status + "\n";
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

}  // namespace saw
