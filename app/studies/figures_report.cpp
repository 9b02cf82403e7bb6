#include "app/run/provenance.h"
#include "app/studies/figures_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "app/scene/enum_names.h"
#include "app/run/json_file.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_job_files.h"
#include "app/studies/sweep_runner.h"
#include "sim/contact_params.h"

namespace saw {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
std::string pm(const Spread& s, const char* f = "%.3g") {
  if (s.n == 0) return "n/a";
  return fmt(f, s.mean) + " ± " + fmt(f, s.stdDev) + " (std, n = " + std::to_string(s.n) + ")";
}

// Per run: q near t = 0 (mean over [0, 0.2 s]), the time at which the 0.5 s running mean of q first
// reaches 90 % of the way from there to the stationary <q>_t.
struct Growth {
  double q0 = kNaN, tSat = kNaN;
};
Growth growthOf(const SeriesTable& t, double qStat) {
  Growth g;
  const int it = t.column("t"), iq = t.column("q");
  if (it < 0 || iq < 0 || t.rows() == 0) return g;
  const auto& ts = t.values[it];
  const auto& q = t.values[iq];
  g.q0 = windowMean(ts, q, 0);
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < ts.size() && ts[i] <= 0.2; ++i)
    if (std::isfinite(q[i])) s += q[i], ++n;
  if (n) g.q0 = s / n;
  const double target = g.q0 + 0.9 * (qStat - g.q0);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    double sum = 0;
    int m = 0;
    for (std::size_t j = i; j < ts.size() && ts[j] < ts[i] + 0.5; ++j)
      if (std::isfinite(q[j])) sum += q[j], ++m;
    if (m && ts[i] + 0.5 <= ts.back() + 1e-9 && sum / m >= target) {
      g.tSat = ts[i] + 0.25;
      break;
    }
  }
  return g;
}

std::vector<std::size_t> completed(const FigureSweep& s, const std::vector<std::size_t>& idx) {
  std::vector<std::size_t> out;
  for (std::size_t i : idx)
    if (s.rows[i].status == "completed") out.push_back(i);
  return out;
}
std::vector<std::size_t> allRuns(const FigureSweep& s) {
  std::vector<std::size_t> v(s.plan.runs.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
  return completed(s, v);
}

}  // namespace

std::string verdictTwoSe(double d, double se, int n) {
  if (n < 2 || !std::isfinite(d) || !std::isfinite(se)) return "inconclusive";
  if (d > 2 * se) return "agrees";
  if (d < -2 * se) return "disagrees";
  return "inconclusive";
}

Fit linearFit(const std::vector<double>& x, const std::vector<double>& y) {
  Fit f;
  double sx = 0, sy = 0;
  std::vector<std::pair<double, double>> p;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) p.emplace_back(x[i], y[i]), sx += x[i], sy += y[i];
  f.n = static_cast<int>(p.size());
  if (f.n < 3) {
    f.slope = f.slopeErr = f.intercept = kNaN;
    return f;
  }
  const double mx = sx / f.n, my = sy / f.n;
  double sxx = 0, sxy = 0;
  for (auto [a, b] : p) sxx += (a - mx) * (a - mx), sxy += (a - mx) * (b - my);
  f.slope = sxx > 0 ? sxy / sxx : kNaN;
  f.intercept = my - f.slope * mx;
  double rss = 0;
  for (auto [a, b] : p) rss += std::pow(b - f.intercept - f.slope * a, 2);
  f.slopeErr = sxx > 0 ? std::sqrt(rss / (f.n - 2) / sxx) : kNaN;
  return f;
}

namespace {

// Figs. 3, 4: q grows from the random-mixture level and saturates, under both drives.
Claim growthClaim(const FigureSweep& h, const FigureSweep& v) {
  Claim c{"q grows from its random-mixture value and saturates within seconds", "Figs. 3, 4", "", "", ""};
  c.rule = "growth g = <q>_t - q(t < 0.2 s) per seed; t90 = first time the 0.5 s running mean of q reaches "
           "q0 + 0.9 g. Agrees if g > 2 SE for both drives and mean t90 < 5 s; disagrees if g > 2 SE but "
           "t90 >= 5 s, or g < -2 SE; else inconclusive (always with < 2 seeds).";
  std::string verdict = "agrees";
  for (const auto* s : {&h, &v}) {
    std::vector<double> g, ts;
    for (std::size_t i : allRuns(*s)) {
      const Growth gr = growthOf(loadSeries(*s, i), s->rows[i].qMean);
      g.push_back(s->rows[i].qMean - gr.q0);
      ts.push_back(gr.tSat);
    }
    const Spread sg = spreadOf(g), st = spreadOf(ts);
    c.measured += std::string(s == &h ? "horizontal" : "vertical") + ": growth " + pm(sg, "%.1f") +
                  " percentage points, t90 = " + pm(st, "%.2f") + " s. ";
    std::string vd = verdictTwoSe(sg.mean, sg.stdErr, sg.n);
    if (vd == "agrees" && !(st.mean < 5)) vd = "disagrees";
    if (vd != "agrees") verdict = (verdict == "disagrees" || vd == "disagrees") ? "disagrees" : "inconclusive";
  }
  c.verdict = verdict;
  return c;
}

// Fig. 3: the sign of Δx_cm flips with the drive direction.
Claim dxSignClaim(const FigureSweep& h, const FigureSweep& v) {
  Claim c{"Δx_cm has opposite signs for horizontal and vertical shaking", "Fig. 3", "", "", ""};
  c.rule = "<Δx_cm>_t over the averaging window per seed. Agrees if the two means have opposite signs and "
           "each differs from 0 by > 2 SE; disagrees if same sign and both > 2 SE from 0; else inconclusive.";
  std::vector<double> dh, dv;
  for (std::size_t i : allRuns(h)) dh.push_back(h.rows[i].dxMean * 1000);
  for (std::size_t i : allRuns(v)) dv.push_back(v.rows[i].dxMean * 1000);
  const Spread sh = spreadOf(dh), sv = spreadOf(dv);
  c.measured = "horizontal " + pm(sh, "%.1f") + " mm; vertical " + pm(sv, "%.1f") + " mm";
  const bool sigH = verdictTwoSe(std::fabs(sh.mean), sh.stdErr, sh.n) == "agrees";
  const bool sigV = verdictTwoSe(std::fabs(sv.mean), sv.stdErr, sv.n) == "agrees";
  if (sigH && sigV) c.verdict = (sh.mean * sv.mean < 0) ? "agrees" : "disagrees";
  else c.verdict = "inconclusive";
  return c;
}

// Fig. 4: horizontal shaking separates slightly more than vertical shaking.
Claim horizontalAboveVerticalClaim(const FigureSweep& h, const FigureSweep& v) {
  Claim c{"horizontal shaking gives a slightly higher stationary q than vertical shaking", "Fig. 4", "", "", ""};
  c.rule = "d = <q>_t(horizontal) - <q>_t(vertical), SE = sqrt(SE_h² + SE_v²) over seeds; agrees if d > 2 SE, "
           "disagrees if d < -2 SE, else inconclusive.";
  std::vector<double> qh, qv;
  for (std::size_t i : allRuns(h)) qh.push_back(h.rows[i].qMean);
  for (std::size_t i : allRuns(v)) qv.push_back(v.rows[i].qMean);
  const Spread sh = spreadOf(qh), sv = spreadOf(qv);
  const double d = sh.mean - sv.mean, se = std::hypot(sh.stdErr, sv.stdErr);
  c.measured = "<q>_t horizontal " + pm(sh, "%.1f") + " %, vertical " + pm(sv, "%.1f") + " %; d = " +
               fmt("%.1f", d) + " ± " + fmt("%.1f", se) + " (SE)";
  c.verdict = verdictTwoSe(d, se, std::min(sh.n, sv.n));
  return c;
}

// What the κ sweep measured per seed: <q>_t against κ up to 0.4, and the excess over the random-mixture
// level below 0.4 and at the symmetric 0.5.
struct KappaRuns {
  std::vector<double> k, q, excBelow, exc05;
  std::string perPoint;  // "κ = 0.1: mean ± std (...); " for each point
};

KappaRuns kappaRuns(const FigureSweep& s) {
  KappaRuns r;
  for (const auto& g : runsByPoint(s)) {
    std::vector<double> qs;
    for (std::size_t i : completed(s, g)) {
      const double kap = std::atof(s.plan.runs[i].axisValues[0].c_str());
      const double q0 = growthOf(loadSeries(s, i), s.rows[i].qMean).q0;
      qs.push_back(s.rows[i].qMean);
      if (kap <= 0.4 + 1e-9)
        r.k.push_back(kap), r.q.push_back(s.rows[i].qMean), r.excBelow.push_back(s.rows[i].qMean - q0);
      else if (std::fabs(kap - 0.5) < 1e-9) r.exc05.push_back(s.rows[i].qMean - q0);
    }
    r.perPoint += "κ = " + s.plan.runs[g[0]].axisValues[0] + ": " + pm(spreadOf(qs), "%.1f") + "; ";
  }
  return r;
}

// Fig. 6: <q>_t rises with κ up to 0.4.
Claim kappaSlopeClaim(const FigureSweep& s, const KappaRuns& r) {
  Claim c{"<q>_t increases slightly with κ up to κ = 0.4", "Fig. 6", "", "", ""};
  const Fit f = linearFit(r.k, r.q);
  c.rule = "least-squares slope of per-seed <q>_t on κ over κ ≤ 0.4; agrees if slope > 2 SE, disagrees if "
           "slope < -2 SE, else inconclusive.";
  c.measured = r.perPoint + "slope (κ ≤ 0.4) = " + fmt("%.1f", f.slope) + " ± " + fmt("%.1f", f.slopeErr) +
               " (SE) %/unit κ";
  const int seeds = static_cast<int>(s.plan.spec.seeds.size());
  c.verdict = verdictTwoSe(f.slope, f.slopeErr, seeds >= 2 ? f.n : 1);
  return c;
}

// Figs. 5, 6: symmetric teeth do not separate.
Claim symmetricTeethClaim(const KappaRuns& r) {
  Claim c{"separation vanishes for the symmetric teeth, κ = 0.5", "Figs. 5, 6", "", "", ""};
  const Spread sb = spreadOf(r.excBelow), s5 = spreadOf(r.exc05);
  const double excessBelow = sb.mean, excess05 = s5.mean;
  c.rule = "excess e = <q>_t - q(t < 0.2 s) (the random-mixture level). Agrees if e(κ = 0.5) < 25 % of the "
           "mean e over κ ≤ 0.4 (itself > 2 SE above 0); disagrees if > 50 %; else inconclusive.";
  c.measured = "excess at κ = 0.5: " + pm(s5, "%.1f") + " points; over κ ≤ 0.4: " + pm(sb, "%.1f") + " points";
  if (sb.n < 2 || s5.n < 1 || verdictTwoSe(sb.mean, sb.stdErr, sb.n) != "agrees") c.verdict = "inconclusive";
  else if (excess05 < 0.25 * excessBelow) c.verdict = "agrees";
  else if (excess05 > 0.5 * excessBelow) c.verdict = "disagrees";
  else c.verdict = "inconclusive";
  return c;
}

// Fig. 7: the plate friction hardly changes q.
Claim plateFrictionClaim(const FigureSweep& s) {
  Claim c{"q is nearly independent of the bead–side-wall (plate) friction coefficient", "Fig. 7", "", "", ""};
  std::vector<double> mu, q;
  std::string perPoint;
  double lo = 1e300, hi = -1e300;
  for (const auto& g : runsByPoint(s)) {
    std::vector<double> qs;
    for (std::size_t i : completed(s, g)) {
      const double m = std::atof(s.plan.runs[i].axisValues[0].c_str());
      mu.push_back(m), q.push_back(s.rows[i].qMean), qs.push_back(s.rows[i].qMean);
      lo = std::min(lo, m), hi = std::max(hi, m);
    }
    perPoint += "μ = " + s.plan.runs[g[0]].axisValues[0] + ": " + pm(spreadOf(qs), "%.1f") + "; ";
  }
  const Fit f = linearFit(mu, q);
  const Spread all = spreadOf(q);
  const double change = f.slope * (hi - lo), changeErr = f.slopeErr * (hi - lo);
  c.rule = "change Δ = slope × (μ_max - μ_min) of a least-squares line through the per-seed <q>_t; agrees if "
           "|Δ| < 20 % of the mean <q>_t; disagrees if |Δ| ≥ 20 % and |Δ| > 2 SE; else inconclusive.";
  c.measured = perPoint + "Δ over the range = " + fmt("%.1f", change) + " ± " + fmt("%.1f", changeErr) +
               " (SE), mean <q>_t = " + fmt("%.1f", all.mean) + " %";
  if (!std::isfinite(change)) c.verdict = "inconclusive";
  else if (std::fabs(change) < 0.2 * std::fabs(all.mean)) c.verdict = "agrees";
  else if (std::fabs(change) > 2 * changeErr) c.verdict = "disagrees";
  else c.verdict = "inconclusive";
  return c;
}

// One continuous run's two halves of [average_from, end]: exit rates and the change of q_exit_window.
struct ContinuousHalves {
  bool valid = false;
  double r1 = 0, r2 = 0, rate = 0;
  bool haveDq = false;
  double dq = 0;
};

ContinuousHalves continuousHalves(const SeriesTable& t, double t0) {
  ContinuousHalves h;
  const int it = t.column("t");
  if (it < 0 || t.rows() < 4) return h;
  auto exited = [&](std::size_t r) {
    double n = 0;
    for (const char* col : {"exited_left_heavy", "exited_left_light", "exited_right_heavy", "exited_right_light"})
      if (t.column(col) >= 0) n += t.values[t.column(col)][r];
    return n;
  };
  const auto& ts = t.values[it];
  std::size_t a = 0;
  while (a < ts.size() && ts[a] < t0) ++a;
  const std::size_t e = ts.size() - 1;
  if (a >= e) return h;
  const std::size_t m = (a + e) / 2;
  const double tA = ts[a], tM = ts[m], tE = ts[e];
  h.valid = true;
  h.r1 = (exited(m) - exited(a)) / std::max(tM - tA, 1e-9);
  h.r2 = (exited(e) - exited(m)) / std::max(tE - tM, 1e-9);
  h.rate = (exited(e) - exited(a)) / std::max(tE - tA, 1e-9);
  const int iw = t.column("q_exit_window");
  if (iw >= 0) {
    std::vector<double> w1(t.values[iw].begin() + a, t.values[iw].begin() + m);
    std::vector<double> w2(t.values[iw].begin() + m, t.values[iw].end());
    h.haveDq = true;
    h.dq = spreadOf(w2).mean - spreadOf(w1).mean;
  }
  return h;
}

// Fig. 8: with open gates, a steady exit rate and a steady q.
Claim continuousClaim(const FigureSweep& s) {
  Claim c{"with the gates open the system reaches a steady state: constant exit rate and steady q", "Fig. 8", "",
          "", ""};
  std::vector<double> dr, dq, rate, qEnd;
  for (std::size_t i : allRuns(s)) {
    const ContinuousHalves h = continuousHalves(loadSeries(s, i), s.plan.spec.averageFrom);
    if (!h.valid) continue;
    dr.push_back(h.r2 - h.r1);
    rate.push_back(h.rate);
    if (h.haveDq) dq.push_back(h.dq);
    qEnd.push_back(s.rows[i].qExitFinal);
  }
  const Spread sr = spreadOf(rate), sdr = spreadOf(dr), sdq = spreadOf(dq), sq = spreadOf(qEnd);
  c.rule = "over [average_from, end] split in two halves per seed: exit rates r1, r2 and the mean of "
           "q_exit_window in each half. Agrees if the mean rate > 2 SE above 0, |r2 - r1| ≤ 2 SE and "
           "|Δq_exit_window| ≤ 2 SE; disagrees if no beads exit or either change exceeds 2 SE; "
           "inconclusive with < 2 seeds.";
  c.measured = "exit rate " + pm(sr, "%.2f") + " beads/s; r2 - r1 = " + pm(sdr, "%.2f") + " beads/s; Δq_exit_window = " +
               pm(sdq, "%.1f") + " points; final q_exit = " + pm(sq, "%.1f") + " %";
  if (sr.n < 2) c.verdict = "inconclusive";
  else if (!(sr.mean > 2 * sr.stdErr)) c.verdict = "disagrees";
  else if (std::fabs(sdr.mean) > 2 * sdr.stdErr || (sdq.n >= 2 && std::fabs(sdq.mean) > 2 * sdq.stdErr))
    c.verdict = "disagrees";
  else c.verdict = "agrees";
  return c;
}

}  // namespace

std::vector<Claim> evaluateClaims(const FiguresContext& ctx) {
  std::vector<Claim> claims;
  if (ctx.sweeps.count("fig2_horizontal") && ctx.sweeps.count("fig2_vertical")) {
    const FigureSweep& h = ctx.sweeps.at("fig2_horizontal");
    const FigureSweep& v = ctx.sweeps.at("fig2_vertical");
    claims.push_back(growthClaim(h, v));
    claims.push_back(dxSignClaim(h, v));
    claims.push_back(horizontalAboveVerticalClaim(h, v));
  }
  if (ctx.sweeps.count("fig5_kappa")) {
    const FigureSweep& s = ctx.sweeps.at("fig5_kappa");
    const KappaRuns r = kappaRuns(s);
    claims.push_back(kappaSlopeClaim(s, r));
    claims.push_back(symmetricTeethClaim(r));
  }
  if (ctx.sweeps.count("fig7_plate_friction")) claims.push_back(plateFrictionClaim(ctx.sweeps.at("fig7_plate_friction")));
  if (ctx.sweeps.count("fig8_continuous")) claims.push_back(continuousClaim(ctx.sweeps.at("fig8_continuous")));
  return claims;
}

namespace {

const char* integratorLabel(Integrator i) { return i == Integrator::Verlet ? "velocity Verlet" : "Gear 5"; }

void writeIntroduction(std::ostringstream& o, const FiguresContext& ctx) {
  o << "# Reproduction of the paper with Sawtooth\n\n";
  o << "Generated by `sawtooth figures" << (ctx.quick ? " --quick" : "") << "` from the measured outputs in `"
    << ctx.outDir << "`; do not edit by hand.\n";
  if (ctx.quick)
    o << "\n**This is the --quick smoke test** (short runs, one or two seeds): the verdicts below are not "
         "evidence about the paper. Run `sawtooth figures --jobs 2` for the full version.\n";
  o << "\nPaper: *Segregation of a binary granular mixture in a vibrating sawtooth base container* (steel/plastic beads in a shaken sawtooth Hele-Shaw "
       "cell). `outputs/` is not committed: regenerate everything with\n\n"
       "```\ncmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2\n"
       "./build/sawtooth figures --jobs 2            # full (this report), reuses finished runs\n"
       "./build/sawtooth figures --quick             # smoke test, outputs/paper-quick\n```\n\n";
}

void writeClaims(std::ostringstream& o, const std::vector<Claim>& claims) {
  o << "## Claims\n\n| claim | figure | Sawtooth measured | verdict | rule |\n|---|---|---|---|---|\n";
  for (const Claim& c : claims)
    o << "| " << c.claim << " | " << c.figure << " | " << c.measured << " | **" << c.verdict << "** | " << c.rule
      << " |\n";
  if (claims.empty()) o << "| (no figure runs present) | | | | |\n";
  o << "\nSE is the standard error of the mean over seeds (std/√n). q is eq. (4) in per cent (0: perfectly "
       "mixed halves, 100: fully separated); a random mixture of 500 beads already shows q of a few per cent "
       "by chance, which is why growth is measured from q(t < 0.2 s). The thresholds (2 SE, 20 %, 25 %/50 %, "
       "5 s) were fixed before looking at the results; no parameter was tuned towards the paper.\n";
}

void writeFigures(std::ostringstream& o, const FiguresContext& ctx, const std::vector<FigureOutput>& figures,
                  const FigureLinks& links) {
  o << "\n## Figures\n\n";
  if (!ctx.docsFiguresDir.empty())
    o << "The images below are compact copies (at most " << kDocsFigureWidth << " pixels wide) that the same command "
      << "writes to `" << ctx.docsFiguresDir << "`, so that they can be committed; the full-size figures and the "
      << "movies are in `" << ctx.outDir << "`, which is not.\n\n";
  for (const FigureOutput& f : figures) {
    for (const std::string& file : f.files) {
      if (file.size() > 4 && file.substr(file.size() - 4) == ".png")
        o << "![" << f.figure << "](" << links.images << file << ")\n\n";
      else o << "Movie: [" << file << "](" << links.movies << file << ")\n\n";
    }
    for (const std::string& p : f.problems) o << "- " << f.figure << ": not drawn: " << p << "\n";
  }
}

// One row of the settings table: the scene's solver, drive, run length and gates, then its sweep axes.
std::string settingsRow(const std::string& stem, const FigureSweep& s) {
  const Scene sc = readSceneFromString(s.plan.frozenText, s.plan.frozenPath);
  int beads = 0;
  for (const Species& sp : sc.species) beads += sp.count;
  char b[512];
  std::snprintf(b, sizeof b,
                "%s, dt = %.3g s, E' cap %s, %d beads, %s %.3g Hz, x0 = %.3g cm, %.3g s (+%.2g s settling), gates %s",
                integratorLabel(sc.solver.integrator), sc.solver.dt,
                sc.solver.stiffnessCap > 0 ? fmt("%.3g Pa", sc.solver.stiffnessCap).c_str() : "none", beads,
                nameOf(sc.drive.direction), sc.drive.frequency, sc.drive.amplitude * 100, sc.solver.duration,
                sc.solver.settleTime,
                sc.container.left.enabled && sc.container.left.openTime < 1e30
                    ? ("open at " + fmt("%.3g s", sc.container.left.openTime)).c_str()
                    : "closed");
  std::string axes;
  for (const SweepAxis& a : s.plan.spec.axes) {
    axes += "; " + a.name + " ∈ {";
    for (std::size_t i = 0; i < a.values.size(); ++i) axes += (i ? ", " : "") + a.values[i];
    axes += "}";
  }
  int stopped = 0;
  for (const RunSummary& r : s.rows) stopped += r.status != "completed";
  std::ostringstream o;
  o << "| `scenes/" << stem << ".yaml` | " << s.plan.runs.size()
    << (stopped ? " (**" + std::to_string(stopped) + " not completed**, excluded)" : std::string()) << " | " << s.plan.spec.seeds.size() << " | ["
    << fmt("%.3g", s.plan.spec.averageFrom) << " s, end] | " << b << axes << " |\n";
  return o.str();
}

void writeSettings(std::ostringstream& o, const FiguresContext& ctx) {
  o << "\n## Settings\n\n";
  o << "Shared by all figure scenes: `scenes/paper_common.yaml` (every choice the paper leaves open, with the "
       "reasoning of docs/MODEL.md §1.10). Per figure:\n\n| scene | runs | seeds | averaging window | settings |\n"
       "|---|---|---|---|---|\n";
  for (const auto& [stem, s] : ctx.sweeps) o << settingsRow(stem, s);
}

// The numerical setting as it ran (the first scene; paper_common.yaml gives all of them the same) and
// what the runs' own monitors measured over every run.
struct NumericsAsRun {
  double worstOverlap = 0, fewestSteps = std::numeric_limits<double>::infinity(), stiffening = 1;
  std::string setting = "(no runs)";
};

NumericsAsRun numericsAsRun(const FiguresContext& ctx) {
  NumericsAsRun n;
  for (const auto& [stem, s] : ctx.sweeps) {
    for (const RunSummary& r : s.rows) {
      const nlohmann::json j = readJsonFileOrNull(s.plan.outDir + "/" + r.folder + "/run.json");
      const double ov = jsonNumber(j, {"diagnostics", "max_overlap_over_d"});
      const double st = jsonNumber(j, {"diagnostics", "min_steps_per_collision"});
      if (!std::isnan(ov)) n.worstOverlap = std::max(n.worstOverlap, ov);
      if (!std::isnan(st)) n.fewestSteps = std::min(n.fewestSteps, st);
    }
    if (n.setting != "(no runs)") continue;
    const Scene sc = readSceneFromString(s.plan.frozenText, s.plan.frozenPath);
    n.setting = std::string(integratorLabel(sc.solver.integrator)) + " at dt = " + fmt("%.3g s", sc.solver.dt) +
                (sc.solver.stiffnessCap > 0 ? " with every pair's E' capped at " + fmt("%.3g Pa", sc.solver.stiffnessCap)
                                            : std::string(" at the real moduli"));
    // Hertz contact time ~ E'^(-2/5): how much longer the stiffest capped contact lasts than at the real E'.
    const ContactTable table = buildContactTable(sc);
    for (const auto* list : {&table.pair, &table.wall, &table.plate})
      for (const ContactParams& cp : *list)
        n.stiffening = std::max(n.stiffening, std::pow(cp.trueModulus / cp.effModulus, 0.4));
  }
  return n;
}

void writeDeviations(std::ostringstream& o, const FiguresContext& ctx) {
  const NumericsAsRun n = numericsAsRun(ctx);
  o << "\n## Deviations from the paper and why\n\n"
       "- **Contact stiffness and time step.** The paper's dt = 1e-5 s does not resolve steel contacts at the "
       "real modulus (docs/MODEL.md §2.4: ~1.6 steps per steel–steel collision; docs/TRADEOFF.md: such a collision "
       "creates energy). These runs use "
    << n.setting
    << " (docs/MODEL.md §2.6; scenes/paper_common.yaml, chosen by the accuracy study of docs/TRADEOFF.md). "
       "Measured over all runs by the runtime monitor: the fewest steps per collision was "
    << (std::isfinite(n.fewestSteps) ? fmt("%.1f", n.fewestSteps) : std::string("n/a")) << " and the largest overlap "
    << fmt("%.2g", 100 * n.worstOverlap)
    << " % of d. Restitution is calibrated and does not change with the cap; the stiffest contacts last "
    << fmt("%.2g", n.stiffening)
    << "× longer than at the real moduli ((E'/E'_cap)^(2/5)) and their static overlaps are larger by "
       "(E'/E'_cap)^(2/3). Dense, slowly sheared packings (the separated state, the flow through the "
       "gates) are where such softening could matter most; docs/REPRODUCING.md (\"Sensitivity to the numerical setting\") compares these "
       "verdicts with a run at a 60× softer setting.\n"
       "- **Run lengths and seeds** are set by the 2-hour budget on 2 cores (see the table above), not by "
       "the paper, which does not state them. <q>_t is averaged over the second part of each run.\n"
       "- **Fig. 7** varies the bead–plate (front/back side wall) friction, static = dynamic, both species "
       "together; the paper's drive for Fig. 7 is not stated and the Fig. 2–4 drive is used.\n"
       "- **Fig. 2(a)** is the settled state at t = 0 of the horizontal run, not a separate scene.\n"
       "- Unspecified choices (bead count, cell height, gap, wall material, Table 2 friction, gate reading): "
       "`scenes/paper_common.yaml`.\n";
}

void writeProvenance(std::ostringstream& o, const FiguresContext& ctx, double totalWall) {
  o << "\n## Provenance and run time\n\n";
  const std::string commit = shellOutput("git rev-parse HEAD 2>/dev/null");
  // What this command writes (the report, its compact figures) is not a change of the tree it describes.
  std::string outputs = " " + shellQuote(":(exclude)" + ctx.reportPath);
  if (!ctx.docsFiguresDir.empty()) outputs += " " + shellQuote(":(exclude)" + ctx.docsFiguresDir);
  const std::string dirty = shellOutput("git status --porcelain -- ." + outputs + " 2>/dev/null | head -1");
  o << "- report composed at commit: " << (commit.empty() ? "unknown (no git)" : commit) << (dirty.empty() ? "" : " (working tree has changes)")
    << "\n";
  // The runs' own commits: a report composed later (or on a changed tree) describes runs of another build.
  o << "- runs made by:";
  if (ctx.runCommits.empty()) o << " unknown (no run.json names a commit)";
  for (auto it = ctx.runCommits.begin(); it != ctx.runCommits.end(); ++it)
    o << (it == ctx.runCommits.begin() ? " " : ", ") << "commit " << it->first << " (" << it->second
      << (it->second == 1 ? " run)" : " runs)");
  o << "\n";
  o << "- machine: " << std::thread::hardware_concurrency() << " cores (nproc), " << cpuModel() << "\n";
  o << "- jobs: " << ctx.jobs << " runs at once, one thread each\n";
  o << "- this invocation: " << formatDuration(totalWall) << " wall (run phase " << formatDuration(ctx.runWallSeconds)
    << "); the runs' own wall times add up to " << formatDuration(ctx.totalRunSeconds)
    << " (reused runs included)\n";
  if (!ctx.lastRunPhase.empty()) o << "- last invocation that simulated runs: " << ctx.lastRunPhase << "\n";
  if (ctx.failedRuns) o << "- **" << ctx.failedRuns << " runs failed**: see their log.txt\n";
}

}  // namespace

std::string reproductionReport(const FiguresContext& ctx, const std::vector<FigureOutput>& figures,
                               const std::vector<Claim>& claims, const FigureLinks& links, double totalWall) {
  std::ostringstream o;
  writeIntroduction(o, ctx);
  writeClaims(o, claims);
  writeFigures(o, ctx, figures, links);
  writeSettings(o, ctx);
  writeDeviations(o, ctx);
  writeProvenance(o, ctx, totalWall);
  return o.str();
}

}  // namespace saw
