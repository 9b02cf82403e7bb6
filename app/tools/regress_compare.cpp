#include "app/tools/regress_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "render/png_io.h"
#include "render/series_table.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

// A copy for the report, written atomically like every output.
std::string copyInto(const std::string& src, const std::string& dst) {
  if (!fs::is_regular_file(src)) return {};
  writeFileAtomic(dst, readFileOrEmpty(src));
  return dst;
}

ImageCheck compareImage(const std::string& name, const std::string& baseDir, const std::string& newDir,
                        const RegressTolerances& tol, const std::string& imageDir) {
  ImageCheck ic;
  ic.name = name;
  ic.baselinePng = copyInto(baseDir + "/" + name, imageDir + "/baseline_" + name);
  ic.newPng = copyInto(newDir + "/" + name, imageDir + "/new_" + name);
  if (ic.baselinePng.empty()) ic.problem = "missing in the baseline";
  if (ic.newPng.empty()) ic.problem = "missing in the new run";
  if (!ic.problem.empty()) return ic;
  const PngFile a = readPng(ic.baselinePng), b = readPng(ic.newPng);
  if (a.image.width != b.image.width || a.image.height != b.image.height) {
    ic.problem = "sizes differ: " + std::to_string(a.image.width) + "x" + std::to_string(a.image.height) + " and " +
                 std::to_string(b.image.width) + "x" + std::to_string(b.image.height);
    return ic;
  }
  CompareOptions o;
  o.maxBadPixels = tol.badPixels;
  o.channelThreshold = tol.threshold;
  ic.limit = tol.badPixels;
  Image diff;
  ic.result = compareImages(a.image, b.image, o, &diff);
  ic.pass = ic.result.match;
  ic.diffPng = imageDir + "/diff_" + name;
  writePng(ic.diffPng, diff, {{"Title", "sawtooth regress diff"}});
  return ic;
}

// The largest deviation of one column over the rows both tables have.
ColumnCheck compareColumn(const std::string& column, double tolerance, const SeriesTable& base,
                          const SeriesTable& now) {
  ColumnCheck cc;
  cc.column = column;
  cc.tolerance = tolerance;
  const int ib = base.column(column), in = now.column(column), it = base.column("t");
  if (ib < 0) cc.problem = "missing in the baseline";
  if (in < 0) cc.problem = "missing in the new run";
  if (!cc.problem.empty()) return cc;
  const std::size_t rows = std::min(base.rows(), now.rows());
  for (std::size_t r = 0; r < rows; ++r) {
    const double a = base.values[ib][r], b = now.values[in][r];
    double d = std::fabs(b - a);
    if (std::isnan(a) && std::isnan(b)) d = 0;
    else if (std::isnan(a) || std::isnan(b)) d = std::numeric_limits<double>::infinity();
    if (d > cc.maxDeviation) {
      cc.maxDeviation = d;
      cc.atTime = it >= 0 ? base.values[it][r] : static_cast<double>(r);
    }
  }
  if (base.rows() != now.rows())
    cc.problem = "the baseline has " + std::to_string(base.rows()) + " rows, the new run " + std::to_string(now.rows());
  cc.pass = cc.problem.empty() && cc.maxDeviation <= tolerance;
  return cc;
}

// One field column over the nodes of both grids, which must be the same grid (x, y columns equal).
FieldCheck compareField(const std::string& file, const std::string& column, double tolerance, const SeriesTable* base,
                        const SeriesTable* now) {
  FieldCheck fc;
  fc.file = file;
  fc.column = column;
  fc.tolerance = tolerance;
  if (!base) fc.problem = "fields/" + file + " missing in the baseline";
  else if (!now) fc.problem = "fields/" + file + " missing in the new run";
  else if (base->column(column) < 0) fc.problem = "missing in the baseline";
  else if (now->column(column) < 0) fc.problem = "missing in the new run";
  if (!fc.problem.empty()) return fc;
  const int bx = base->column("x"), by = base->column("y"), nx = now->column("x"), ny = now->column("y");
  if (bx < 0 || by < 0 || nx < 0 || ny < 0 || base->rows() != now->rows()) {
    fc.problem = "the grids differ: " + std::to_string(base->rows()) + " and " + std::to_string(now->rows()) + " nodes";
    return fc;
  }
  const std::vector<double>&a = base->values[static_cast<std::size_t>(base->column(column))],
                        &b = now->values[static_cast<std::size_t>(now->column(column))];
  for (std::size_t r = 0; r < base->rows(); ++r) {
    if (base->values[bx][r] != now->values[nx][r] || base->values[by][r] != now->values[ny][r]) {
      fc.problem = "the grids differ (other node positions)";
      return fc;
    }
    double d = std::fabs(b[r] - a[r]);
    if (std::isnan(a[r]) && std::isnan(b[r])) d = 0;
    else if (std::isnan(a[r]) || std::isnan(b[r])) d = std::numeric_limits<double>::infinity();
    if (d > fc.maxDeviation) {
      fc.maxDeviation = d;
      fc.atX = base->values[bx][r];
      fc.atY = base->values[by][r];
    }
  }
  fc.pass = fc.maxDeviation <= tolerance;
  return fc;
}

// The field checks of a case: each listed file read once from both folders.
std::vector<FieldCheck> compareFields(const RegressTolerances& tol, const std::string& baseDir, const std::string& newDir) {
  std::vector<FieldCheck> checks;
  auto read = [](const std::string& path) -> std::optional<SeriesTable> {
    if (!fs::is_regular_file(path)) return std::nullopt;
    return readSeriesCsv(path);
  };
  for (const FieldTolerance& ft : tol.fields) {
    const std::optional<SeriesTable> a = read(baseDir + "/fields/" + ft.file), b = read(newDir + "/fields/" + ft.file);
    for (const auto& [column, tolerance] : ft.columns)
      checks.push_back(compareField(ft.file, column, tolerance, a ? &*a : nullptr, b ? &*b : nullptr));
  }
  return checks;
}

std::string fieldFailure(const FieldCheck& f) {
  if (!f.problem.empty()) return f.label() + ": " + f.problem;
  char buf[240];
  std::snprintf(buf, sizeof buf, "%s off by %.3g at x = %.4f m, y = %.4f m (tolerance %.3g)", f.label().c_str(),
                f.maxDeviation, f.atX, f.atY, f.tolerance);
  return buf;
}

std::string imageFailure(const ImageCheck& i) {
  if (!i.problem.empty()) return i.name + ": " + i.problem;
  char buf[240];
  std::snprintf(buf, sizeof buf, "%s: %lld bad pixels in x %d..%d, y %d..%d (limit %lld)", i.name.c_str(),
                static_cast<long long>(i.result.badPixels), i.result.badX0, i.result.badX1, i.result.badY0,
                i.result.badY1, static_cast<long long>(i.limit));
  return buf;
}

std::string columnFailure(const ColumnCheck& c) {
  if (!c.problem.empty() && c.maxDeviation <= c.tolerance) return c.column + ": " + c.problem;
  char buf[240];
  std::snprintf(buf, sizeof buf, "%s off by %.3g at t = %.3f s (tolerance %.3g)%s%s", c.column.c_str(), c.maxDeviation,
                c.atTime, c.tolerance, c.problem.empty() ? "" : "; ", c.problem.c_str());
  return buf;
}

}  // namespace

bool CaseCheck::pass() const {
  if (exitCode != 0) return false;
  for (const ImageCheck& i : images)
    if (!i.pass) return false;
  for (const ColumnCheck& c : columns)
    if (!c.pass) return false;
  for (const FieldCheck& f : fields)
    if (!f.pass) return false;
  return !stateHashMustMatch || stateHashMatches();
}

std::string CaseCheck::summaryLine() const {
  std::string failures;
  auto add = [&](const std::string& s) { failures += (failures.empty() ? "" : "; ") + s; };
  if (exitCode != 0) add("the run ended with exit code " + std::to_string(exitCode));
  for (const ImageCheck& i : images)
    if (!i.pass) add(imageFailure(i));
  for (const ColumnCheck& c : columns)
    if (!c.pass) add(columnFailure(c));
  for (const FieldCheck& f : fields)
    if (!f.pass) add(fieldFailure(f));
  if (stateHashMustMatch && !stateHashMatches()) add("state hash differs (must match)");
  const std::string hash = stateHashMatches() ? "state hash identical" : "state hash differs";
  if (!failures.empty()) return "FAIL " + name + ": " + failures + (stateHashMustMatch ? "" : "; " + hash);
  return "ok   " + name + ": " + std::to_string(images.size()) + " images match, " + std::to_string(columns.size()) +
         " columns within tolerance, " +
         (fields.empty() ? "" : std::to_string(fields.size()) + " field columns within tolerance, ") + hash;
}

CaseCheck compareCase(const RegressCase& c, const ManifestCase& base, const std::string& baseDir, const CaseRun& now,
                      const std::string& imageDir) {
  fs::create_directories(imageDir);
  CaseCheck cc;
  cc.name = c.name;
  cc.scene = c.sceneAsWritten;
  cc.exitCode = now.exitCode;
  cc.wallSeconds = now.wallSeconds;
  cc.baselineStateHash = base.stateHash;
  cc.newStateHash = now.stateHash;
  cc.baselineSceneHash = base.sceneHash;
  cc.newSceneHash = now.sceneHash;
  cc.stateHashMustMatch = c.tolerances.stateHashMustMatch;
  // Every image of the baseline, and any the new run adds.
  std::vector<std::string> names = base.images;
  for (const std::string& n : now.images)
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  for (const std::string& n : names) cc.images.push_back(compareImage(n, baseDir, now.dir, c.tolerances, imageDir));
  cc.fields = compareFields(c.tolerances, baseDir, now.dir);
  cc.baselineSeries = baseDir + "/series.csv";
  cc.newSeries = now.dir + "/series.csv";
  if (c.tolerances.series.empty()) return cc;
  const SeriesTable a = readSeriesCsv(cc.baselineSeries);
  SeriesTable b;
  try {
    b = readSeriesCsv(cc.newSeries);
  } catch (const std::runtime_error&) {
    b.source = cc.newSeries;  // no new series (a run that failed to start): every column is missing
  }
  for (const auto& [column, tolerance] : c.tolerances.series)
    cc.columns.push_back(compareColumn(column, tolerance, a, b));
  return cc;
}

}  // namespace saw
