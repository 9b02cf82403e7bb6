#include "app/studies/figures_claims.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "app/report/number_format.h"
#include "app/studies/figures_compose.h"
#include "app/studies/sweep_aggregate.h"

namespace saw {
namespace {

std::vector<std::size_t> completedRuns(const FigureSweep& s, const std::vector<std::size_t>& idx) {
  std::vector<std::size_t> out;
  for (std::size_t i : idx)
    if (i < s.rows.size() && s.rows[i].completed()) out.push_back(i);
  return out;
}

std::vector<std::size_t> allCompleted(const FigureSweep& s) {
  std::vector<std::size_t> v(s.plan.runs.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
  return completedRuns(s, v);
}

std::vector<double> columnOf(const SeriesTable& t, const char* name) {
  const int c = t.column(name);
  return c < 0 ? std::vector<double>() : t.values[c];
}

// "72.7 ± 4.3 (SD, n = 3)": the mean over seeds, their standard deviation and count.
std::string spreadText(const std::vector<double>& v, int decimals) {
  const stats::SampleSummary s = stats::summarize(v);
  if (s.n == 0) return kNotMeasuredText;
  return formatNumber(s.mean, fixedDigits(decimals)) + " ± " + formatNumber(s.sd, fixedDigits(decimals)) +
         " (SD, n = " + std::to_string(s.n) + ")";
}

void add(ClaimMeasurement& m, const std::string& name, const std::vector<double>& perSeed, const std::string& unit) {
  m.quantities.emplace_back(name, stats::meanOf(perSeed, unit));
  m.samples.emplace_back(name, perSeed);
}

// A run's mean of a series column over the window: the sweep's main window is its aggregate row's mean
// (mainValue), its early window the mean of the series over [early_from, early_to] (ts: its t column).
double overWindow(const FigureSweep& s, ClaimWindow w, const std::vector<double>& ts, const SeriesTable& t,
                  const char* column, double mainValue) {
  if (w == ClaimWindow::main) return mainValue;
  return windowMean(ts, columnOf(t, column), s.plan.spec.earlyFrom, s.plan.spec.earlyTo);
}

// The closed-gate drives of Figs. 2-4, per seed.
struct DriveRuns {
  std::vector<double> t90, growth, dx, q;
};

DriveRuns driveRuns(const FigureSweep& s, ClaimWindow w) {
  DriveRuns d;
  for (std::size_t i : allCompleted(s)) {
    const SeriesTable t = loadSeries(s, i);
    std::vector<double> ts = columnOf(t, "t"), qs = columnOf(t, "q");
    const double q = overWindow(s, w, ts, t, "q", s.rows[i].qMean);
    const double dx = overWindow(s, w, ts, t, "dx_cm", s.rows[i].dxMean);
    // Over the early window, the run as if it had ended there: t90 is timed to that window's level
    // within it, as a run of that length would time it.
    if (w == ClaimWindow::early) {
      std::size_t n = 0;
      while (n < ts.size() && ts[n] <= s.plan.spec.earlyTo + 1e-9) ++n;
      ts.resize(n);
      qs.resize(std::min(n, qs.size()));
    }
    const Growth g = growthOf(ts, qs, q);
    d.t90.push_back(g.tSat);
    d.growth.push_back(q - g.q0);
    d.dx.push_back(dx * 1000);
    d.q.push_back(q);
  }
  return d;
}

// One quantity of both drives: NAME_horizontal and NAME_vertical, and "WHAT horizontal a SHOWN, vertical b SHOWN".
ClaimMeasurement& bothDrives(ClaimMeasurement& m, const std::string& name, const std::vector<double>& h,
                             const std::vector<double>& v, const std::string& unit, const std::string& what,
                             int decimals, const std::string& shown) {
  add(m, name + "_horizontal", h, unit);
  add(m, name + "_vertical", v, unit);
  m.measured = what + " horizontal " + spreadText(h, decimals) + " " + shown + ", vertical " + spreadText(v, decimals) + " " + shown;
  return m;
}

void measureDrives(const FigureSweep& hs, const FigureSweep& vs, ClaimWindow w,
                   std::map<std::string, ClaimMeasurement>& out) {
  const DriveRuns h = driveRuns(hs, w), v = driveRuns(vs, w);
  bothDrives(out["saturation"], "t90", h.t90, v.t90, "s", "t90", 2, "s");
  bothDrives(out["dx_sign"], "dx", h.dx, v.dx, "mm", "<Δx_cm>_t", 1, "mm");
  bothDrives(out["growth_same"], "growth", h.growth, v.growth, "percentage points", "growth", 1, "points");
  ClaimMeasurement& above = bothDrives(out["horizontal_above_vertical"], "q", h.q, v.q, "%", "<q>_t", 1, "%");
  const stats::Quantity d = stats::difference(above.quantities[0].second, above.quantities[1].second);
  above.quantities.emplace(above.quantities.begin(), "q_difference", stats::Quantity{d.value, d.se, d.n, "percentage points", d.dof});
}

// A swept axis's runs: x per run (the axis value), <q>_t and q near t = 0, and one "x: mean ± SD" per point.
struct AxisRuns {
  std::vector<double> x, q, q0;
  std::string perPoint;
};

AxisRuns axisRuns(const FigureSweep& s, const char* symbol, ClaimWindow w) {
  AxisRuns r;
  for (const auto& g : runsByPoint(s)) {
    std::vector<double> qs;
    for (std::size_t i : completedRuns(s, g)) {
      const SeriesTable t = loadSeries(s, i);
      const std::vector<double> ts = columnOf(t, "t");
      const double q = overWindow(s, w, ts, t, "q", s.rows[i].qMean);
      r.x.push_back(std::atof(s.plan.runs[i].axisValues[0].c_str()));
      r.q.push_back(q);
      r.q0.push_back(growthOf(ts, columnOf(t, "q"), q).q0);
      qs.push_back(q);
    }
    if (!g.empty()) r.perPoint += std::string(symbol) + " = " + s.plan.runs[g[0]].axisValues[0] + ": " + spreadText(qs, 1) + "; ";
  }
  return r;
}

// The change of <q>_t over [lo, hi] of a least-squares line through the runs with x in [lo, hi].
stats::Quantity changeOver(const AxisRuns& r, double lo, double hi, std::vector<double>& used) {
  std::vector<double> x, q;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    if (r.x[i] >= lo - 1e-9 && r.x[i] <= hi + 1e-9) x.push_back(r.x[i]), q.push_back(r.q[i]), used.push_back(r.q[i]);
  return stats::scaled(stats::fitLine(x, q, "%").slope, hi - lo, "percentage points");
}

void measureKappa(const FigureSweep& s, ClaimWindow w, std::map<std::string, ClaimMeasurement>& out) {
  const AxisRuns r = axisRuns(s, "κ", w);
  ClaimMeasurement& trend = out["kappa_trend"];
  std::vector<double> used;
  trend.quantities.emplace_back("kappa_rise", changeOver(r, 0, 0.4, used));
  trend.samples.emplace_back("kappa_rise", used);
  trend.measured = r.perPoint + "rise over κ in [0, 0.4] = " + formatValueSe(trend.quantities[0].second, fixedDigits(1)) +
                   " (SE) points";
  std::vector<double> excess;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    if (std::fabs(r.x[i] - 0.5) < 1e-9) excess.push_back(r.q[i] - r.q0[i]);
  ClaimMeasurement& sym = out["symmetric_teeth"];
  add(sym, "excess_symmetric", excess, "percentage points");
  sym.measured = "excess at κ = 0.5: " + spreadText(excess, 1) + " points";
}

void measurePlateFriction(const FigureSweep& s, ClaimWindow w, std::map<std::string, ClaimMeasurement>& out) {
  const AxisRuns r = axisRuns(s, "μ", w);
  ClaimMeasurement& m = out["plate_friction"];
  if (r.x.empty()) return;
  std::vector<double> used;
  const auto [lo, hi] = std::minmax_element(r.x.begin(), r.x.end());
  m.quantities.emplace_back("plate_friction_change", changeOver(r, *lo, *hi, used));
  m.samples.emplace_back("plate_friction_change", used);
  m.measured = r.perPoint + "change over the range = " + formatValueSe(m.quantities[0].second, fixedDigits(1)) +
               " (SE) points, mean <q>_t = " + formatNumber(stats::summarize(r.q).mean, fixedDigits(1)) + " %";
}

void measureContinuous(const FigureSweep& s, std::map<std::string, ClaimMeasurement>& out) {
  std::vector<double> drift, dq, rate;
  for (std::size_t i : allCompleted(s)) {
    const SeriesTable t = loadSeries(s, i);
    std::vector<double> exited(t.rows(), 0.0);
    for (const char* col : {"exited_left_heavy", "exited_left_light", "exited_right_heavy", "exited_right_light"}) {
      const std::vector<double> c = columnOf(t, col);
      for (std::size_t r = 0; r < c.size() && r < exited.size(); ++r) exited[r] += c[r];
    }
    const ExitHalves h = exitHalves(columnOf(t, "t"), exited, columnOf(t, "q_exit_window"), s.plan.spec.averageFrom);
    if (!h.valid) continue;
    drift.push_back(h.rate > 0 ? (h.r2 - h.r1) / h.rate : kNotANumber);
    dq.push_back(h.dq);
    rate.push_back(h.rate);
  }
  ClaimMeasurement& steady = out["steady_state"];
  add(steady, "exit_rate_drift", drift, "share of the rate");
  add(steady, "exit_rate", rate, "beads/s");
  steady.measured = "exit rate " + spreadText(rate, 2) + " beads/s; (r2 - r1) / r = " + spreadText(drift, 3);
  ClaimMeasurement& immediate = out["final_value_immediately"];
  add(immediate, "exit_q_change", dq, "percentage points");
  immediate.measured = "Δq_exit_window = " + spreadText(dq, 1) + " points";
}

}  // namespace

std::string windowText(const FigureSweep& s, ClaimWindow w) {
  const auto t = [](double v) { return formatNumber(v, significantDigits(3)) + " s"; };
  const SweepSpec& spec = s.plan.spec;
  if (w == ClaimWindow::early) return spec.earlyTo > 0 ? "[" + t(spec.earlyFrom) + ", " + t(spec.earlyTo) + "]" : "";
  return "[" + t(spec.averageFrom) + ", end]";
}

double riseOverWindow(const FigureSweep& s) {
  std::vector<double> rises;
  for (std::size_t i = 0; i < s.rows.size() && i < s.plan.runs.size(); ++i) {
    if (!s.rows[i].completed()) continue;
    const SeriesTable t = loadSeries(s, i);
    const int ct = t.column("t"), cq = t.column("q");
    if (ct < 0 || cq < 0) continue;
    std::vector<double> x, y;
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (t.values[ct][r] >= s.plan.spec.averageFrom - 1e-9 && std::isfinite(t.values[cq][r]))
        x.push_back(t.values[ct][r]), y.push_back(t.values[cq][r]);
    if (x.size() < 3) continue;
    rises.push_back(stats::fitLine(x, y, "%/s").slope.value * (x.back() - x.front()));
  }
  return stats::summarize(rises).mean;
}

Growth growthOf(const std::vector<double>& ts, const std::vector<double>& q, double qStat) {
  Growth g;
  if (ts.empty() || q.size() != ts.size()) return g;
  std::vector<double> early;
  for (std::size_t i = 0; i < ts.size() && ts[i] <= 0.2; ++i) early.push_back(q[i]);
  g.q0 = stats::summarize(early).mean;
  const double target = g.q0 + 0.9 * (qStat - g.q0);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    std::vector<double> window;
    for (std::size_t j = i; j < ts.size() && ts[j] < ts[i] + 0.5; ++j) window.push_back(q[j]);
    const double m = stats::summarize(window).mean;
    if (std::isfinite(m) && ts[i] + 0.5 <= ts.back() + 1e-9 && m >= target) {
      g.tSat = ts[i] + 0.25;
      break;
    }
  }
  return g;
}

ExitHalves exitHalves(const std::vector<double>& ts, const std::vector<double>& exited,
                      const std::vector<double>& qWindow, double t0) {
  ExitHalves h;
  if (ts.size() < 4 || exited.size() != ts.size()) return h;
  std::size_t a = 0;
  while (a < ts.size() && ts[a] < t0) ++a;
  const std::size_t e = ts.size() - 1;
  if (a >= e) return h;
  const std::size_t m = (a + e) / 2;
  h.valid = true;
  h.r1 = (exited[m] - exited[a]) / std::max(ts[m] - ts[a], 1e-9);
  h.r2 = (exited[e] - exited[m]) / std::max(ts[e] - ts[m], 1e-9);
  h.rate = (exited[e] - exited[a]) / std::max(ts[e] - ts[a], 1e-9);
  if (qWindow.size() == ts.size()) {
    const std::vector<double> w1(qWindow.begin() + a, qWindow.begin() + m), w2(qWindow.begin() + m, qWindow.end());
    h.dq = stats::summarize(w2).mean - stats::summarize(w1).mean;
  }
  return h;
}

std::map<std::string, ClaimMeasurement> measureClaims(const FiguresContext& ctx, ClaimWindow w) {
  std::map<std::string, ClaimMeasurement> out;
  // A sweep measures over its early window only where it has one.
  const auto sweep = [&](const char* stem) -> const FigureSweep* {
    const auto it = ctx.sweeps.find(stem);
    if (it == ctx.sweeps.end() || (w == ClaimWindow::early && !(it->second.plan.spec.earlyTo > 0))) return nullptr;
    return &it->second;
  };
  // Each new measurement gets the window it was averaged over.
  const auto stamp = [&](const std::string& text) {
    for (auto& [id, m] : out)
      if (m.windowText.empty()) m.window = w, m.windowText = text;
  };
  if (const FigureSweep *h = sweep("fig2_horizontal"), *v = sweep("fig2_vertical"); h && v) {
    measureDrives(*h, *v, w, out);
    const std::string a = windowText(*h, w), b = windowText(*v, w);
    stamp(a == b ? a : a + " horizontal, " + b + " vertical");
  }
  if (const FigureSweep* s = sweep("fig5_kappa")) measureKappa(*s, w, out), stamp(windowText(*s, w));
  if (const FigureSweep* s = sweep("fig7_plate_friction")) measurePlateFriction(*s, w, out), stamp(windowText(*s, w));
  // The exit flow's halves are of its own window; it has no early one.
  if (const FigureSweep* s = sweep("fig8_continuous"); s && w == ClaimWindow::main)
    measureContinuous(*s, out), stamp(windowText(*s, w));
  return out;
}

std::vector<ClaimResult> judgeClaims(const ClaimsFile& file, const std::map<std::string, ClaimMeasurement>& measured,
                                     const std::map<std::string, ClaimMeasurement>& early) {
  std::vector<ClaimResult> out;
  for (const PaperClaim& c : file.claims) {
    ClaimResult r;
    r.claim = &c;
    if (const auto it = early.find(c.id); it != early.end()) {
      r.early = it->second;
      r.earlyJudgement = judgeClaim(c, it->second.quantities);
    }
    if (const auto it = measured.find(c.id); it != measured.end()) {
      r.measurement = it->second;
      r.judgement = judgeClaim(c, r.measurement.quantities);
      r.note = r.judgement.why;
    } else {
      r.note = c.figures.empty() ? "no figure measures it" : "its runs are not part of this report";
      for (const std::string& s : c.scenes)
        if (s.rfind("sensitivity:", 0) == 0) r.note = "measured by the sensitivity study (docs/SENSITIVITY.md)";
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace saw
