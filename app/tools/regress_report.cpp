#include "app/tools/regress_report.h"
#include "app/cli/text_format.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/run/output_files.h"
#include "render/plots.h"
#include "render/series_table.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

std::string esc(const std::string& s) {
  std::string o;
  for (char ch : s) {
    if (ch == '<') o += "&lt;";
    else if (ch == '>') o += "&gt;";
    else if (ch == '&') o += "&amp;";
    else if (ch == '"') o += "&quot;";
    else o += ch;
  }
  return o;
}

std::string num(double v, const char* fmt = "%.4g") {
  if (std::isinf(v)) return "inf";
  return printfNumber(fmt, v);
}

std::string rel(const std::string& path, const std::string& outDir) {
  return fs::path(path).lexically_relative(outDir).generic_string();
}

const char* kStyle =
    "body{font-family:sans-serif;margin:24px;color:#222;max-width:1400px}"
    "h1{margin-bottom:4px}.meta{color:#555;font-size:13px}"
    ".verdict{font-size:18px;font-weight:bold;padding:8px 12px;border-radius:4px;display:inline-block}"
    ".verdict.fail{background:#fde2e1;color:#a40000}.verdict.pass{background:#dff5e1;color:#14632a}"
    ".stale{background:#fff4d6;border:1px solid #d9a400;padding:8px 12px}"
    "table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px;"
    "text-align:left}th{background:#f2f2f2}td.fail{color:#a40000;font-weight:bold}td.pass{color:#14632a}"
    "section.case{border:1px solid #ccc;border-radius:6px;margin:18px 0;padding:8px 16px}"
    "section.case.fail{border-left:8px solid #c00}section.case.pass{border-left:8px solid #2a2}"
    ".triple{display:flex;gap:8px}.triple figure{flex:1 1 0;min-width:160px;max-width:420px}figure{margin:0}"
    "figure img{width:100%;border:1px solid #bbb}"
    "figcaption{font-size:12px;color:#555}.curves img{width:420px;margin-right:8px}code{font-size:12px}";

// The curves of a case: the failing columns (at most three), else the first compared one.
std::vector<std::string> curveColumns(const CaseCheck& c) {
  std::vector<std::string> cols;
  for (const ColumnCheck& k : c.columns)
    if (!k.pass && cols.size() < 3) cols.push_back(k.column);
  if (cols.empty() && !c.columns.empty()) cols.push_back(c.columns.front().column);
  return cols;
}

// Baseline and new overlaid, one PNG per column; a column that cannot be drawn becomes a note.
std::string curvesHtml(const CaseCheck& c, const std::string& outDir) {
  std::string h;
  for (const std::string& col : curveColumns(c)) {
    const std::string png = outDir + "/images/" + c.name + "/curve_" + col + ".png";
    try {
      SeriesPlotRequest req;
      req.tables = {readSeriesCsv(c.baselineSeries), readSeriesCsv(c.newSeries)};
      req.labels = {"baseline", "new"};
      req.yColumn = col;
      req.title = c.name + ": " + col;
      plotSeries(req, png);
      h += "<img src=\"" + esc(rel(png, outDir)) + "\" alt=\"" + esc(col) + ", baseline and new\">";
    } catch (const std::exception& e) {
      h += "<p class=\"note\">" + esc(col) + ": no curve: " + esc(e.what()) + "</p>";
    }
  }
  return h.empty() ? h : "<div class=\"curves\">" + h + "</div>\n";
}

std::string imageHtml(const ImageCheck& i, const std::string& outDir) {
  std::string h = "<h3>" + esc(i.name) + ": ";
  if (!i.problem.empty()) {
    h += "<span class=\"fail\">" + esc(i.problem) + "</span></h3>\n";
  } else {
    const CompareResult& r = i.result;
    h += std::string(i.pass ? "match" : "<span class=\"fail\">differs</span>") + ", " + std::to_string(r.badPixels) +
         " bad pixels (limit " + std::to_string(i.limit) + ")";
    if (r.badPixels > 0)
      h += " in x " + std::to_string(r.badX0) + "&ndash;" + std::to_string(r.badX1) + ", y " + std::to_string(r.badY0) +
           "&ndash;" + std::to_string(r.badY1);
    h += "; " + std::to_string(r.rawDifferent) + " raw, max diff " + std::to_string(r.maxDifference) + ", mean " +
         num(r.meanAbsDifference, "%.3f") + ", PSNR " + num(r.psnr, "%.1f") + " dB</h3>\n";
  }
  h += "<div class=\"triple\">";
  const std::pair<const std::string*, const char*> panes[] = {
      {&i.baselinePng, "baseline"}, {&i.newPng, "new"}, {&i.diffPng, "difference (magenta: bad, orange: forgiven)"}};
  for (const auto& [path, label] : panes) {
    if (path->empty()) continue;
    h += "<figure><img src=\"" + esc(rel(*path, outDir)) + "\" alt=\"" + label + "\"><figcaption>" + label +
         "</figcaption></figure>";
  }
  return h + "</div>\n";
}

std::string columnsHtml(const CaseCheck& c) {
  if (c.columns.empty()) return "<p>No series.csv columns compared.</p>\n";
  std::string h = "<table class=\"columns\"><tr><th>column</th><th>tolerance</th><th>largest deviation</th>"
                  "<th>at t [s]</th><th>verdict</th></tr>";
  for (const ColumnCheck& k : c.columns) {
    h += "<tr><td>" + esc(k.column) + "</td><td>" + num(k.tolerance) + "</td><td>" + num(k.maxDeviation) + "</td><td>" +
         num(k.atTime, "%.3f") + "</td><td class=\"" + (k.pass ? "pass\">within" : "fail\">exceeded") +
         (k.problem.empty() ? "" : ": " + esc(k.problem)) + "</td></tr>";
  }
  return h + "</table>\n";
}

std::string fieldsHtml(const CaseCheck& c) {
  if (c.fields.empty()) return {};
  std::string h = "<table class=\"columns\"><tr><th>field file</th><th>column</th><th>tolerance</th>"
                  "<th>largest deviation</th><th>at x, y [m]</th><th>verdict</th></tr>";
  for (const FieldCheck& k : c.fields) {
    h += "<tr><td>" + esc(k.file) + "</td><td>" + esc(k.column) + "</td><td>" + num(k.tolerance) + "</td><td>" +
         num(k.maxDeviation) + "</td><td>" + num(k.atX, "%.4f") + ", " + num(k.atY, "%.4f") + "</td><td class=\"" +
         (k.pass ? "pass\">within" : "fail\">exceeded") + (k.problem.empty() ? "" : ": " + esc(k.problem)) +
         "</td></tr>";
  }
  return h + "</table>\n";
}

std::string caseHtml(const CaseCheck& c, const std::string& outDir) {
  const char* v = c.pass() ? "pass" : "fail";
  std::string h = "<section class=\"case " + std::string(v) + "\" id=\"case-" + esc(c.name) + "\" data-verdict=\"" + v +
                  "\">\n<h2>" + (c.pass() ? "ok" : "FAIL") + " &mdash; " + esc(c.name) + " <small><code>" +
                  esc(c.scene) + "</code></small></h2>\n<p class=\"summary\"><code>" + esc(c.summaryLine()) +
                  "</code></p>\n";
  if (c.exitCode != 0) h += "<p class=\"fail\">The run ended with exit code " + std::to_string(c.exitCode) + ".</p>\n";
  for (const ImageCheck& i : c.images) h += imageHtml(i, outDir);
  h += columnsHtml(c) + curvesHtml(c, outDir) + fieldsHtml(c);
  h += "<p>Final state hash: baseline <code>" + esc(c.baselineStateHash) + "</code>, new <code>" +
       esc(c.newStateHash) + "</code> &mdash; " + (c.stateHashMatches() ? "identical" : "differs") +
       (c.stateHashMustMatch ? " (must match)" : "") + ". Scene hash: " +
       (c.baselineSceneHash == c.newSceneHash ? "unchanged" : "changed, <code>" + esc(c.baselineSceneHash) +
                                                                 "</code> &rarr; <code>" + esc(c.newSceneHash) +
                                                                 "</code>") +
       ". Run: " + num(c.wallSeconds, "%.1f") + " s.</p>\n</section>\n";
  return h;
}

std::string overviewHtml(const std::vector<const CaseCheck*>& order) {
  std::string h = "<table class=\"overview\"><tr><th>case</th><th>verdict</th><th>images</th><th>columns</th>"
                  "<th>state hash</th></tr>";
  for (const CaseCheck* c : order) {
    int badImages = 0, badColumns = 0;
    for (const ImageCheck& i : c->images) badImages += i.pass ? 0 : 1;
    for (const ColumnCheck& k : c->columns) badColumns += k.pass ? 0 : 1;
    for (const FieldCheck& k : c->fields) badColumns += k.pass ? 0 : 1;
    h += "<tr><td><a href=\"#case-" + esc(c->name) + "\">" + esc(c->name) + "</a></td><td class=\"" +
         (c->pass() ? "pass\">ok" : "fail\">FAIL") + "</td><td>" + std::to_string(badImages) + " of " +
         std::to_string(c->images.size()) + " differ</td><td>" + std::to_string(badColumns) + " of " +
         std::to_string(c->columns.size() + c->fields.size()) + " exceeded</td><td>" + (c->stateHashMatches() ? "identical" : "differs") +
         "</td></tr>";
  }
  return h + "</table>\n";
}

const char* kImageCheckScript =
    "<pre id=\"image-check\">images not checked yet</pre>\n<script>\nwindow.addEventListener('load', function () {\n"
    "  var imgs = document.images, ok = 0;\n  for (var i = 0; i < imgs.length; ++i) {\n"
    "    imgs[i].setAttribute('data-natural-width', imgs[i].naturalWidth);\n"
    "    if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;\n  }\n"
    "  var e = document.getElementById('image-check');\n  e.setAttribute('data-loaded', ok);\n"
    "  e.setAttribute('data-total', imgs.length);\n  e.textContent = ok + ' of ' + imgs.length + ' images loaded';\n"
    "});\n</script>\n";

std::string headerHtml(const RegressReport& r, int failed) {
  const RegressManifest& b = *r.baseline;
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>sawtooth regress: " +
                  esc(r.suiteName) + "</title><style>" + kStyle + "</style></head><body>\n<h1>Regression check: " +
                  esc(r.suiteName) + "</h1>\n";
  h += "<p class=\"meta\">Suite <code>" + esc(r.suitePath) + "</code>; baseline <code>" + esc(r.baselineDir) +
       "</code>, recorded " + esc(b.recordedAt) + " by sawtooth " + esc(b.build.version) + " (commit " +
       esc(b.build.commit) + ", " + esc(b.build.compiler) + ", " + esc(b.build.flags) + ") on " + esc(b.cpu) +
       ". This check: sawtooth " + esc(r.now.version) + " (commit " + esc(r.now.commit) + ").</p>\n";
  h += std::string("<p class=\"verdict ") + (failed ? "fail" : "pass") + "\">" +
       (failed ? std::to_string(failed) + " of " + std::to_string(r.cases.size()) + " cases regressed"
               : "all " + std::to_string(r.cases.size()) + " cases within tolerance") +
       "</p>\n";
  if (!r.staleNotes.empty()) {
    h += "<div class=\"stale\"><b>Stale baseline</b> (checked with --allow-stale): differences may come from the "
         "build, not from the change.<ul>";
    for (const std::string& n : r.staleNotes) h += "<li>" + esc(n) + "</li>";
    h += "</ul></div>\n";
  }
  return h;
}

}  // namespace

std::vector<const CaseCheck*> reportOrder(const std::vector<CaseCheck>& cases) {
  std::vector<const CaseCheck*> order;
  for (const CaseCheck& c : cases)
    if (!c.pass()) order.push_back(&c);
  for (const CaseCheck& c : cases)
    if (c.pass()) order.push_back(&c);
  return order;
}

std::string writeRegressReport(const RegressReport& r, const std::string& outDir) {
  const std::vector<const CaseCheck*> order = reportOrder(r.cases);
  int failed = 0;
  for (const CaseCheck& c : r.cases) failed += c.pass() ? 0 : 1;
  std::string h = headerHtml(r, failed) + overviewHtml(order);
  for (const CaseCheck* c : order) h += caseHtml(*c, outDir);
  h += kImageCheckScript;
  h += "</body></html>\n";
  const std::string path = outDir + "/report.html";
  writeFileAtomic(path, h);
  return path;
}

}  // namespace saw
