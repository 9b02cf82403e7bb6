#include "app/studies/figures_compose.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "app/report/number_format.h"
#include "app/scene/scene_reader.h"
#include "render/panel.h"
#include "render/plots.h"
#include "render/png_io.h"
#include "render/text_overlay.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// snapshot_<t>.png files of a run folder, sorted by t.
std::vector<std::pair<double, std::string>> snapshots(const std::string& dir) {
  std::vector<std::pair<double, std::string>> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("snapshot_", 0) == 0 && e.path().extension() == ".png")
      out.emplace_back(std::atof(n.substr(9).c_str()), e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string hashOf(const FiguresContext& ctx, const std::vector<std::string>& stems) {
  std::string all;
  for (const std::string& s : stems)
    if (ctx.sweeps.count(s)) all += ctx.sweeps.at(s).plan.frozenText;
  return fnv1a64Hex(all);
}

const FigureSweep* sweepOf(const FiguresContext& ctx, const std::string& stem, FigureOutput& out) {
  auto it = ctx.sweeps.find(stem);
  if (it == ctx.sweeps.end()) {
    out.problems.push_back("no sweep " + stem);
    return nullptr;
  }
  return &it->second;
}

// What distinguishes run i of a sweep: "κ = 0.2" for the asymmetry, else "key = value" of every axis.
std::string sweptLabel(const FigureSweep& s, std::size_t i) {
  std::string label;
  const auto& axes = s.plan.spec.axes;
  for (std::size_t k = 0; k < axes.size() && k < s.plan.runs[i].axisValues.size(); ++k) {
    const std::string name = axes[k].name == "container.asymmetry" ? "κ" : axes[k].name;
    label += (label.empty() ? "" : ", ") + name + " = " + s.plan.runs[i].axisValues[k];
  }
  return label;
}

// A snapshot's time in a panel label ("%g").
std::string snapshotTime(double t) { return formatNumber(t, significantDigits(6)); }

// labels: what tells each panel apart (empty: letters only).
void writePanel(const FiguresContext& ctx, FigureOutput& out, const std::vector<std::string>& pngs, int cols,
                const std::string& name, const std::string& title, const std::vector<std::string>& stems,
                const std::vector<std::string>& labels = {}) {
  std::vector<Image> imgs;
  for (const std::string& p : pngs) {
    if (!fs::exists(p)) {
      out.problems.push_back("missing " + p);
      return;
    }
    imgs.push_back(readPng(p).image);
  }
  if (imgs.empty()) {
    out.problems.push_back("no images for " + name);
    return;
  }
  TextOverlay text;
  PanelOptions opt;
  opt.columns = cols;
  opt.labels = labels;
  const Image panel = composePanel(imgs, opt, text);
  writePng(ctx.outDir + "/" + name, panel, provenanceChunks(title, hashOf(ctx, stems), kNaN));
  out.files.push_back(name);
}

void copyMovie(const FiguresContext& ctx, FigureOutput& out, const std::string& runDir, const std::string& name) {
  std::error_code ec;
  const std::string src = runDir + "/movie.mp4";
  if (!fs::exists(src)) {
    out.problems.push_back("no movie in " + runDir);
    return;
  }
  fs::copy_file(src, ctx.outDir + "/" + name, fs::copy_options::overwrite_existing, ec);
  if (ec) out.problems.push_back("cannot copy " + src + ": " + ec.message());
  else out.files.push_back(name);
}

// The mean over the seeds of each sweep (one drive each) of a series column, with a band of +- its
// standard error at every sample time the runs share (Figs. 3, 4).
void meanBandFigure(const FiguresContext& ctx, FigureOutput& out, const std::vector<std::string>& stems,
                    const std::vector<std::string>& names, const std::string& column, const std::string& file,
                    const std::string& title) {
  std::vector<MeanBand> bands;
  for (std::size_t k = 0; k < stems.size(); ++k) {
    const FigureSweep* s = sweepOf(ctx, stems[k], out);
    if (!s) continue;
    std::vector<SeriesTable> tables;
    for (std::size_t i = 0; i < s->plan.runs.size(); ++i) {
      SeriesTable t = loadSeries(*s, i);
      if (t.rows() > 0 && t.column(column) >= 0 && t.column("t") >= 0) tables.push_back(std::move(t));
    }
    if (tables.empty()) continue;
    const SeriesTable m = meanOverRuns(tables, column, 1, stems[k], true);
    MeanBand b;
    b.label = names[k] + " (" + std::to_string(tables.size()) + (tables.size() == 1 ? " seed)" : " seeds)");
    b.x = m.values[0];
    b.mean = m.values[1];
    b.stdErr = m.values[2];
    bands.push_back(std::move(b));
  }
  if (bands.empty()) {
    out.problems.push_back(file + ": no series");
    return;
  }
  out.layouts.push_back(plotMeanBands(bands, "t", column, title, ctx.outDir + "/" + file, hashOf(ctx, stems)));
  out.files.push_back(file);
}

void sweepFigure(const FiguresContext& ctx, FigureOutput& out, const std::string& stem, const std::string& xName,
                 const std::string& file, const std::string& title) {
  const FigureSweep* s = sweepOf(ctx, stem, out);
  if (!s || s->plan.spec.axes.empty()) return;
  std::vector<SweepPoint> pts;
  for (const auto& group : runsByPoint(*s)) {
    std::vector<double> q;
    for (std::size_t i : group)
      if (s->rows[i].completed()) q.push_back(s->rows[i].qMean);
    const Spread sp = spreadOf(q);
    if (sp.n == 0) continue;
    double x = 0;
    std::string unit;
    if (!sweptValueSi(s->plan.runs[group[0]].axisValues[0], x, unit)) continue;
    pts.push_back({x, sp.mean, sp.stdDev});
  }
  if (pts.empty()) {
    out.problems.push_back(file + ": no completed runs");
    return;
  }
  out.layouts.push_back(plotSweep(pts, xName, "q_mean", title, ctx.outDir + "/" + file, hashOf(ctx, {stem})));
  out.files.push_back(file);
}

FigureOutput fig2(const FiguresContext& ctx) {
  FigureOutput out{"fig2", {}, {}, {}};
  const FigureSweep* h = sweepOf(ctx, "fig2_horizontal", out);
  const FigureSweep* v = sweepOf(ctx, "fig2_vertical", out);
  if (!h || !v) return out;
  const std::string hd = runFolder(*h, firstSeedRuns(*h)[0]), vd = runFolder(*v, firstSeedRuns(*v)[0]);
  const auto hs = snapshots(hd), vs = snapshots(vd);
  if (hs.size() < 2 || vs.empty()) {
    out.problems.push_back("Fig. 2 needs snapshot_*.png at t = 0 and the end in " + hd + " and " + vd);
  } else {
    writePanel(ctx, out, {hs.front().second, hs.back().second, vs.back().second}, 3, "fig2.png",
               "Fig. 2: (a) initial mixture, (b) horizontal, (c) vertical shaking; f = 15 Hz, x0 = 0.5 cm, kappa = 0",
               {"fig2_horizontal", "fig2_vertical"},
               {"initial mixture, t = " + snapshotTime(hs.front().first) + " s",
                "horizontal shaking, t = " + snapshotTime(hs.back().first) + " s",
                "vertical shaking, t = " + snapshotTime(vs.back().first) + " s"});
  }
  copyMovie(ctx, out, hd, "fig2b.mp4");
  copyMovie(ctx, out, vd, "fig2c.mp4");
  return out;
}

FigureOutput fig5(const FiguresContext& ctx) {
  FigureOutput out{"fig5", {}, {}, {}};
  const FigureSweep* s = sweepOf(ctx, "fig5_kappa", out);
  if (!s) return out;
  std::vector<std::string> pngs, labels;
  for (std::size_t i : firstSeedRuns(*s)) {
    const auto snaps = snapshots(runFolder(*s, i));
    if (snaps.empty()) {
      out.problems.push_back("no snapshot in " + runFolder(*s, i));
      return out;
    }
    pngs.push_back(snaps.back().second);
    labels.push_back(sweptLabel(*s, i) + ", t = " + snapshotTime(snaps.back().first) + " s");
  }
  writePanel(ctx, out, pngs, 3, "fig5.png",
             "Fig. 5: final state for kappa = 0 ... 0.5 (a-f); horizontal, 10 Hz, 1 cm", {"fig5_kappa"}, labels);
  return out;
}

FigureOutput fig6(const FiguresContext& ctx) {
  FigureOutput out{"fig6", {}, {}, {}};
  sweepFigure(ctx, out, "fig5_kappa", "kappa", "fig6a.png",
              "Fig. 6(a): ⟨q⟩#dt#u against κ (mean ± std over seeds)");
  const FigureSweep* s = sweepOf(ctx, "fig5_kappa", out);
  if (s) {
    SeriesPlotRequest req;
    req.yColumn = "q";
    req.title = "Fig. 6(b): q(t) for each κ (seed " + std::to_string(s->plan.spec.seeds.front()) + ")";
    for (std::size_t i : firstSeedRuns(*s)) {
      SeriesTable t = loadSeries(*s, i);
      if (t.rows() == 0) continue;
      req.tables.push_back(std::move(t));
      req.labels.push_back(sweptLabel(*s, i));
    }
    if (!req.tables.empty()) {
      req.sceneHash = hashOf(ctx, {"fig5_kappa"});
      out.layouts.push_back(plotSeries(req, ctx.outDir + "/fig6b.png").layout);
      out.files.push_back("fig6b.png");
    }
  }
  if (out.files.size() == 2)
    writePanel(ctx, out, {ctx.outDir + "/fig6a.png", ctx.outDir + "/fig6b.png"}, 2, "fig6.png",
               "Fig. 6: (a) <q>_t against kappa, (b) q(t) per kappa", {"fig5_kappa"});
  return out;
}

double gateOpenTime(const FigureSweep& s) {
  return readSceneFromString(s.plan.frozenText, s.plan.frozenPath).container.left.openTime;
}

FigureOutput fig8(const FiguresContext& ctx) {
  FigureOutput out{"fig8", {}, {}, {}};
  const FigureSweep* s = sweepOf(ctx, "fig8_continuous", out);
  if (!s) return out;
  // Completed runs only; when fewer than two completed, stopped runs join, truncated to the shortest.
  std::vector<SeriesTable> tabs;
  std::size_t movieRun = firstSeedRuns(*s)[0];
  bool haveMovieRun = false;
  for (std::size_t i = 0; i < s->plan.runs.size(); ++i) {
    if (i >= s->rows.size() || !s->rows[i].completed()) continue;
    SeriesTable t = loadSeries(*s, i);
    if (t.rows() > 0) tabs.push_back(std::move(t));
    if (!haveMovieRun) movieRun = i, haveMovieRun = true;
  }
  if (tabs.size() < 2) {
    tabs.clear();
    for (std::size_t i = 0; i < s->plan.runs.size(); ++i) {
      SeriesTable t = loadSeries(*s, i);
      if (t.rows() > 0) tabs.push_back(std::move(t));
    }
    out.problems.push_back("fewer than 2 completed runs: Fig. 8 averages the stopped runs up to the earliest stop");
  }
  for (std::size_t i = 0; i < s->rows.size(); ++i)
    if (!s->rows[i].completed())
      out.problems.push_back(s->plan.runs[i].folder + " is " + s->rows[i].status + " (see its log.txt)");
  if (tabs.empty()) {
    out.problems.push_back("fig8: no series");
  } else {
    // Error bars every 0.5 s (50 rows at the 10 ms sample interval), as the paper's sparse markers.
    SeriesTable cum = meanOverRuns(tabs, "q_exit", 50, "q_exit (all exited beads)");
    SeriesTable win = meanOverRuns(tabs, "q_exit_window", 50, "q_exit_window (last 2 s)");
    win.columns = cum.columns;  // same column names, so one request plots both
    SeriesPlotRequest req;
    req.tables = {cum, win};
    req.labels = {"exit flows, all so far (mean ± std, " + std::to_string(tabs.size()) + " runs)",
                  "exit flows, last 2 s (mean ± std; bars end at 100 %)"};
    req.yColumn = "q_exit";
    req.errColumn = "q_exit_err";
    req.title = "Fig. 8: q of the exit flows; 5.7 Hz, 1 cm, gates open at " +
                std::to_string(static_cast<int>(std::lround(gateOpenTime(*s)))) + " s";
    req.sceneHash = hashOf(ctx, {"fig8_continuous"});
    out.layouts.push_back(plotSeries(req, ctx.outDir + "/fig8.png").layout);
    out.files.push_back("fig8.png");
  }
  copyMovie(ctx, out, runFolder(*s, movieRun), "fig8.mp4");
  return out;
}

}  // namespace

std::string runFolder(const FigureSweep& s, std::size_t i) { return s.plan.outDir + "/" + s.plan.runs[i].folder; }

std::vector<std::vector<std::size_t>> runsByPoint(const FigureSweep& s) {
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < s.plan.runs.size(); ++i) {
    const std::string k = s.plan.runs[i].axisValues.empty() ? "" : s.plan.runs[i].axisValues[0];
    auto it = std::find(keys.begin(), keys.end(), k);
    if (it == keys.end()) {
      keys.push_back(k);
      groups.push_back({i});
    } else {
      groups[static_cast<std::size_t>(it - keys.begin())].push_back(i);
    }
  }
  return groups;
}

std::vector<std::size_t> firstSeedRuns(const FigureSweep& s) {
  std::vector<std::size_t> out;
  for (const auto& g : runsByPoint(s)) out.push_back(g.front());
  return out;
}

SeriesTable loadSeries(const FigureSweep& s, std::size_t i) {
  try {
    return readSeriesCsv(runFolder(s, i) + "/series.csv");
  } catch (const std::exception&) {
    return {};
  }
}

SeriesTable meanOverRuns(const std::vector<SeriesTable>& tables, const std::string& column, int every,
                         const std::string& source, bool standardError) {
  SeriesTable out;
  out.source = source;
  out.columns = {"t", column, column + "_err"};
  out.values.assign(3, {});
  std::size_t rows = std::numeric_limits<std::size_t>::max();
  for (const SeriesTable& t : tables) rows = std::min(rows, t.rows());
  if (tables.empty() || rows == std::numeric_limits<std::size_t>::max()) return out;
  const int it = tables[0].column("t");
  for (std::size_t r = 0; r < rows; r += static_cast<std::size_t>(std::max(every, 1))) {
    std::vector<double> v;
    for (const SeriesTable& t : tables) {
      const int c = t.column(column);
      v.push_back(c >= 0 ? t.values[c][r] : kNaN);
    }
    const Spread sp = spreadOf(v);
    out.values[0].push_back(tables[0].values[it][r]);
    out.values[1].push_back(sp.mean);
    out.values[2].push_back(sp.n > 0 ? (standardError ? sp.stdErr : sp.stdDev) : kNaN);
  }
  return out;
}

std::vector<FigureOutput> composeFigures(const FiguresContext& ctx) {
  std::vector<FigureOutput> all;
  for (const std::string& f : ctx.figures) {
    FigureOutput o{f, {}, {}, {}};
    try {
      if (f == "fig2") o = fig2(ctx);
      else if (f == "fig3")
        meanBandFigure(ctx, o, {"fig2_horizontal", "fig2_vertical"}, {"horizontal", "vertical"}, "dx_cm", "fig3.png",
                       "Fig. 3: Δx#dcm#u(t), horizontal vs vertical (mean ± SE over seeds); f = 15 Hz, "
                       "x#d0#u = 0.5 cm, κ = 0");
      else if (f == "fig4")
        meanBandFigure(ctx, o, {"fig2_horizontal", "fig2_vertical"}, {"horizontal", "vertical"}, "q", "fig4.png",
                       "Fig. 4: q(t), horizontal vs vertical (mean ± SE over seeds); f = 15 Hz, x#d0#u = 0.5 cm, κ = 0");
      else if (f == "fig5") o = fig5(ctx);
      else if (f == "fig6") o = fig6(ctx);
      else if (f == "fig7")
        sweepFigure(ctx, o, "fig7_plate_friction", "plate friction coefficient", "fig7.png",
                    "Fig. 7: ⟨q⟩#dt#u against the bead-plate friction coefficient (mean ± std over seeds)");
      else if (f == "fig8") o = fig8(ctx);
    } catch (const std::exception& e) {
      o.problems.push_back(e.what());
    }
    all.push_back(std::move(o));
  }
  return all;
}

}  // namespace saw
