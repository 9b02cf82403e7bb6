#include "app/studies/validate_report.h"
#include "app/cli/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/interchange/liggghts_export_command.h"
#include "app/run/json_file.h"
#include "app/scene/enum_names.h"
#include "app/run/particle_csv.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/tradeoff_measure.h"
#include "app/studies/validate_agreement.h"
#include "app/run/provenance.h"
#include "render/plots.h"
#include "render/series_table.h"
#include "sim/threading.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

std::string f(const char* fmt, double v) {
  if (!std::isfinite(v)) return "–";
  std::string t = printfNumber(fmt, v);
  // A value that rounds to zero is written without a sign.
  if (t[0] == '-' && t.find_first_not_of("-0.", 0) == std::string::npos) t.erase(0, 1);
  return t;
}

// "0.701 ± 0.004 (3)"
std::string est(const Estimate& e, const char* fmt, double scale = 1) {
  if (e.n == 0) return "–";
  if (e.deterministic) return f(fmt, e.mean * scale);
  if (e.n == 1) return f(fmt, e.mean * scale) + " (1)";
  return f(fmt, e.mean * scale) + " ± " + f(fmt, e.se * scale) + " (" + std::to_string(e.n) + ")";
}

// The verdicts of one report, counted for its summary.
struct VerdictTally {
  int agrees = 0, differs = 0, inconclusive = 0;
};

std::string verdictCell(const Agreement& g, const char* fmt, VerdictTally& tally, double scale = 1) {
  (g.verdict == "agrees" ? tally.agrees : g.verdict == "differs" ? tally.differs : tally.inconclusive) += 1;
  return f(fmt, g.difference * scale) + " | " + f(fmt, g.bound * scale) + " | **" + g.verdict + "**";
}

void bedHeights(std::vector<std::pair<double, double>> yr, RunValues& v) {
  if (yr.empty()) return;
  double s = 0;
  std::vector<double> tops;
  for (const auto& [y, r] : yr) s += y, tops.push_back(y + r);
  std::sort(tops.begin(), tops.end());
  v.yMean = s / static_cast<double>(yr.size());
  v.top = tops[static_cast<std::size_t>(0.95 * static_cast<double>(tops.size() - 1))];
}

// Mean over seeds of one column, row by row (the runs share the sample times); the table t, y.
SeriesTable meanCurve(const std::vector<std::string>& files, const std::string& column, double scale,
                      const std::string& label) {
  SeriesTable out;
  out.source = label;
  out.columns = {"t", column};
  out.values.assign(2, {});
  std::vector<SeriesTable> tables;
  for (const std::string& p : files)
    if (!p.empty()) tables.push_back(readCsvTable(p));
  if (tables.empty()) return out;
  std::size_t rows = tables.front().rows();
  for (const SeriesTable& t : tables) rows = std::min(rows, t.rows());
  for (std::size_t i = 0; i < rows; ++i) {
    double s = 0;
    for (const SeriesTable& t : tables) s += t.values[t.column(column)][i];
    out.values[0].push_back(tables.front().values[tables.front().column("t")][i]);
    out.values[1].push_back(scale * s / static_cast<double>(tables.size()));
  }
  return out;
}

}  // namespace

// The tolerances, each the size of a difference the two implementations are known to have on matched
// physics (never fitted to the results):
//  - restitution 0.005: both codes integrate the same law with velocity Verlet and half-step damping at
//    >= 26 steps per collision at the impacts' 0.5 m/s (>= 21 at 1.71 m/s, `sawtooth check`), where the
//    time-step error of e is ~0.5 % (docs/MODEL.md §2.4, 20 steps);
//    contact onset and the clamp can fall one step apart.
//  - oblique impact: LIGGGHTS applies Coulomb's limit to the spring alone and adds the tangential damping
//    on top while sticking (docs/MODEL.md §1.11); that damping is ~10 % of the tangential force at these
//    restitutions (damping ratio |beta| ~ 0.1), so the tangential impulse may differ by 0.1 mu dv_n, and
//    R omega by 2.5 times that (a solid sphere): tolerances 0.1 mu (1 + e) and 0.25 mu (1 + e) in units of
//    the incoming normal speed.
//  - <q>_t 5 percentage points: a change of integrator details of this size (the fast against the stiff
//    numerical setting, docs/REPRODUCING.md) moves <q>_t by up to 4 points in the same cell.
//  - <dx_cm>_t 5 % of half the cell length: dx_cm = L/2 is complete separation, so this is the same 5 %
//    as for q.
//  - bed height 0.1 d: a tenth of a bead in a bed of ~7 layers, the height change of a ~1.5 % change of
//    packing fraction, e.g. from friction applied a little differently while the beads come to rest.
const Tolerances& validationTolerances() {
  static const Tolerances t{0.005, 0.1, 0.25, 5.0, 0.05, 0.1};
  return t;
}

bool RunValues::completed() const { return status == nameOf(RunStatus::Completed); }

RunValues sawtoothRunValues(const std::string& dir, const ValidationCase& c, double duration) {
  RunValues v;
  const RunSummary s = summarizeRun(dir, duration / 2);
  v.status = s.status;
  if (!v.completed()) return v;
  v.seconds = s.runtime;
  v.series = dir + "/series.csv";
  v.commit = s.commit;
  if (!c.bed) {
    v.q = s.qMean;
    v.dx = s.dxMean;
    return v;
  }
  std::vector<std::pair<double, double>> yr;
  for (const ParticleRow& r : readParticleCsv(dir + "/particles_final.csv").rows) yr.emplace_back(r.pos[1], r.radius);
  bedHeights(yr, v);
  return v;
}

RunValues liggghtsRunValues(const std::string& dir, const ValidationCase& c, double duration) {
  RunValues v = sawtoothRunValues(dir, ValidationCase{c.name, c.label, c.sets, false}, duration);
  if (!v.completed()) return v;
  const std::string log = readFileOrEmpty(dir + "/log.liggghts");
  double loop = NAN;
  for (std::size_t at = log.find("Loop time of "); at != std::string::npos; at = log.find("Loop time of ", at + 1)) {
    double t = 0;
    if (std::sscanf(log.c_str() + at, "Loop time of %lf", &t) == 1) loop = (std::isfinite(loop) ? loop : 0) + t;
  }
  v.seconds = loop;
  if (!c.bed) return v;
  const nlohmann::json j = readJsonFileOrNull(dir + "/" + kLiggghtsExportJson);
  const long steps = j.is_object() ? j.value("steps", -1L) : -1L;
  const std::vector<DumpFrame> frames = readDumpFrames({dir + "/dump." + std::to_string(steps) + ".liggghts"});
  const nlohmann::json scene = j["scene"];
  std::vector<double> radius;
  for (const auto& sp : scene["species"]) radius.push_back(sp.value("diameter", 0.0) / 2);
  std::vector<std::pair<double, double>> yr;
  for (const DumpAtom& a : frames.back().atoms)
    yr.emplace_back(a.pos.y(), a.type >= 1 && a.type <= static_cast<int>(radius.size()) ? radius[a.type - 1] : 0);
  bedHeights(yr, v);
  return v;
}

namespace {

// The validation units of a case (one per seed).
std::vector<const UnitResult*> unitsOf(const ValidationData& d, const ValidationCase& c) {
  std::vector<const UnitResult*> us;
  for (const UnitResult& u : d.units)
    if (u.unit->vcase->name == c.name) us.push_back(&u);
  return us;
}

// Mean and SE over the completed seeds of one code's value.
Estimate estimates(const std::vector<const UnitResult*>& us, double RunValues::*field, RunValues UnitResult::*code) {
  std::vector<double> v;
  for (const UnitResult* u : us)
    if ((u->*code).completed()) v.push_back((u->*code).*field);
  return estimateOf(v);
}

// The title and where the numbers come from.
std::string headerText(const ValidationData& d) {
  std::string r;
  r += "# Sawtooth against LIGGGHTS on matched physics\n\n";
  std::set<std::string> commits;
  for (const UnitResult& u : d.units)
    for (const RunValues* v : {&u.sawtooth, &u.liggghts, &u.paper})
      if (!v->commit.empty()) commits.insert(v->commit);
  std::string runCommits;
  for (const std::string& c : commits) runCommits += (runCommits.empty() ? "" : ", ") + c;
  r += "Written by `" + d.command + "` (commit " + d.commit + ", " + d.date + ") on " + d.machine +
       ". The impacts are measured by that build; the bed and shaking runs were made by commit " +
       (runCommits.empty() ? std::string("–") : runCommits) +
       " (their run.json) on the same machine, the speed table says its own. Runs are in `" + d.outDisplay +
       "` (not committed); rerunning the command reuses every finished run and measures only what is missing.\n\n";
  return r;
}

// What both codes run, and what still differs by construction.
std::string matchedPhysicsText(const ValidationData& d) {
  std::string r;
  r += "## Matched physics\n\n";
  r += "Both codes run `" + d.scenePath + "`: the paper's cell (10 teeth, 43 cm, gap 6.6 mm, 250 steel + 250 plastic "
       "beads of 6 mm, Table 1 densities and restitutions, 15 Hz, 5 mm) with the laws both codes have: Hertz normal "
       "force with LIGGGHTS' damping (`model.damping: liggghts`), Mindlin's tangential spring between beads and at "
       "every wall and plate (`model.tangential: mindlin`, `model.wall_tangential: mindlin` = LIGGGHTS `tangential "
       "history`), constant-torque rolling resistance μ_r = 0.02 (`cdt`), velocity Verlet, dt = 1e-5 s, the same "
       "friction table. Deliberate choices, the same in both codes:\n\n";
  r += "- **Softened contacts.** Every contact's E* is capped at 2e7 Pa (`solver.stiffness_cap`), below every real E*, "
       "so LIGGGHTS' per-type moduli reproduce each contact's E* exactly. That allows the paper's dt = 1e-5 s with ≥ 21 "
       "steps per collision at the largest expected impact speed, 1.71 m/s (`sawtooth check`; ≥ 26 at the impacts' "
       "0.5 m/s). At the real moduli 20 steps per steel–steel collision need dt ≈ 8e-7 s, 12× the steps; a "
       "comparison of two implementations of the same law does not need the real modulus, only the same one.\n";
  r += "- **One Poisson ratio, 0.30, for beads and walls.** LIGGGHTS builds G* from per-type E and ν, Sawtooth caps "
       "each contact's G* in the ratio of its E'; with one ν both give G*/E* = (1 − ν)/(2(2 − ν)) for every contact, "
       "so the tangential stiffness matches too (with Table 1's ν it would differ by 1–4 % per pair).\n";
  r += "- **The same initial state.** Sawtooth settles the seeded lattice (0.3 s, drive off) and exports it "
       "(`sawtooth export liggghts`); both codes shake those beads (Sawtooth reads the exported data file, "
       "`initial_state.skip_settling`). The bed-height case exports the unsettled lattice and lets both codes settle "
       "it.\n\n";
  r += "What still differs, by construction: LIGGGHTS tests Coulomb's limit on the tangential spring alone and adds "
       "the damping while sticking (docs/MODEL.md §1.11); its walls are STL meshes (ours are exact planes and teeth); "
       "it moves the walls with their velocity each step (off by ~x0 ω dt from x0(1 − cos ωt), docs/LIGGGHTS.md); "
       "its dumps carry 10 significant digits. Shaken beds are chaotic: two codes, or one code on two builds, "
       "diverge bead by bead within a fraction of a second, so shaking is compared statistically, over seeds.\n\n";
  return r;
}

// The rule and its tolerances, each with its reason.
std::string agreementRuleText(const ValidationData& d) {
  std::string r;
  const Tolerances& tol = validationTolerances();
  r += "## The agreement rule (fixed before the results)\n\n";
  r += "A quantity agrees when |m_Sawtooth − m_LIGGGHTS| ≤ 2 √(SE_S² + SE_L²) + tol, with mean ± standard error over "
       "seeds (SE 0 for one deterministic impact). The tolerances are the sizes of the differences the two "
       "implementations are known to have, not fitted to the results (`app/studies/validate_report.cpp`):\n\n";
  r += "| quantity | tol | why |\n|---|---|---|\n";
  r += "| restitution e | " + f("%.3f", tol.restitution) + " | same law, same integrator, ≥ 26 steps per collision: "
       "the time-step error of e is ~0.5 %; contact onset and the force clamp can fall one step apart |\n";
  r += "| tangential rebound v_t'/v_n | " + f("%.2f", tol.tangentialPerMu) + " μ(1 + e) | LIGGGHTS' Coulomb limit "
       "leaves out the tangential damping, ~10 % of the tangential force (damping ratio −β ≈ 0.1) |\n";
  r += "| spin Rω'/v_n | " + f("%.2f", tol.spinPerMu) + " μ(1 + e) | the same impulse, × 5/2 for a solid sphere |\n";
  r += "| ⟨q⟩_t | " + f("%.0f", tol.q) + " percentage points | changing integrator details (fast against stiff "
       "setting, docs/REPRODUCING.md) moves ⟨q⟩_t by up to 4 points |\n";
  r += "| ⟨Δx_cm⟩_t | " + f("%.0f", 100 * tol.dxPerHalfLength) + " % of L/2 = " +
       f("%.1f", 100 * tol.dxPerHalfLength * d.cellLength / 2) + " cm | L/2 is complete separation: the same 5 % |\n";
  r += "| bed height | " + f("%.1f", tol.bedPerD) + " d = " + f("%.1f", 1e3 * tol.bedPerD * d.diameter) +
       " mm | a tenth of a bead in ~7 layers, ~1.5 % of packing fraction |\n\n";
  return r;
}

// The head-on and oblique impacts, with their plots.
std::string impactsText(const ValidationData& d, VerdictTally& tally, const std::string& plotDir,
                        const std::string& plotPrefix) {
  std::string r;
  const Tolerances& tol = validationTolerances();
  // Impacts.
  r += "## Head-on impacts: restitution\n\n";
  if (!d.impactNote.empty()) r += d.impactNote + "\n\n";
  r += "Normal speed 0.5 m/s (the peak wall speed at 15 Hz is 0.47 m/s); pairs in their centre-of-mass frame, walls "
       "the plane x = 0; no gravity.\n\n";
  r += "| pair | table e | Sawtooth | LIGGGHTS | difference | bound | verdict |\n|---|---|---|---|---|---|---|\n";
  for (const ImpactRow& row : d.impacts) {
    if (row.c.angleDeg != 0) continue;
    const Agreement g = agreementOf(exactValue(row.sawtooth.restitution), exactValue(row.liggghts.restitution),
                                    tol.restitution);
    r += "| " + row.c.label + " | " + f("%.4f", row.tableE) + " | " + f("%.4f", row.sawtooth.restitution) + " | " +
         f("%.4f", row.liggghts.restitution) + " | " + verdictCell(g, "%.4f", tally) + " |\n";
  }
  r += "\n(\"table e\" is the scene's restitution of the pair, which LIGGGHTS' damping formula is built from; with the "
       "force clamp both codes give a slightly higher e, the same in both.)\n\n";

  r += "## Oblique impact on a flat wall\n\n";
  r += "A bead hits the wall at 0.5 m/s normal speed with a tangential speed v_n tan θ and no spin. v_t' and Rω' after "
       "the rebound in units of v_n; the rebound angle from the normal. \"Kondic\" is Sawtooth with the paper's wall "
       "law (`model.wall_tangential: kondic`), for comparison only.\n\n";
  r += "| incidence θ | rebound: Sawtooth / LIGGGHTS / Kondic | v_t'/v_n: Sawtooth | LIGGGHTS | diff | bound | verdict "
       "| Rω'/v_n: Sawtooth | LIGGGHTS | diff | bound | verdict |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<SweepCurve> curves(3), spins(3);
  curves[0].label = spins[0].label = "Sawtooth (Mindlin)";
  curves[1].label = spins[1].label = "LIGGGHTS";
  curves[2].label = spins[2].label = "Sawtooth (Kondic)";
  // e of the oblique species on the wall, head-on, for the tolerances' (1 + e).
  double eWall = NAN;
  for (const ImpactRow& row : d.impacts)
    if (row.c.angleDeg == 0 && row.c.b < 0 && row.c.a == d.impacts.back().c.a) eWall = row.sawtooth.restitution;
  for (const ImpactRow& row : d.impacts) {
    if (row.c.angleDeg == 0) continue;
    const double scale = row.mu * (1 + (std::isfinite(eWall) ? eWall : 0.7));
    const Agreement gt = agreementOf(exactValue(row.sawtooth.tangential), exactValue(row.liggghts.tangential),
                                     tol.tangentialPerMu * scale);
    const Agreement gs =
        agreementOf(exactValue(row.sawtooth.spin), exactValue(row.liggghts.spin), tol.spinPerMu * scale);
    r += "| " + f("%g°", row.c.angleDeg) + " | " + f("%.1f°", row.sawtooth.reboundDeg) + " / " +
         f("%.1f°", row.liggghts.reboundDeg) + " / " + f("%.1f°", row.kondic.reboundDeg) + " | " +
         f("%.3f", row.sawtooth.tangential) + " | " + f("%.3f", row.liggghts.tangential) + " | " +
         verdictCell(gt, "%.3f", tally) + " | " + f("%.3f", row.sawtooth.spin) + " | " + f("%.3f", row.liggghts.spin) +
         " | " + verdictCell(gs, "%.3f", tally) + " |\n";
    curves[0].points.push_back({row.c.angleDeg, row.sawtooth.reboundDeg, 0});
    curves[1].points.push_back({row.c.angleDeg, row.liggghts.reboundDeg, 0});
    curves[2].points.push_back({row.c.angleDeg, row.kondic.reboundDeg, 0});
    spins[0].points.push_back({row.c.angleDeg, row.sawtooth.spin, 0});
    spins[1].points.push_back({row.c.angleDeg, row.liggghts.spin, 0});
    spins[2].points.push_back({row.c.angleDeg, row.kondic.spin, 0});
  }
  const auto noValue = [](const SweepCurve& c) {
    return std::none_of(c.points.begin(), c.points.end(), [](const SweepPoint& p) { return std::isfinite(p.mean); });
  };
  std::erase_if(curves, noValue);
  std::erase_if(spins, noValue);
  if (!curves.empty() && !curves.front().points.empty()) {
    plotSweepCurves(curves, "incidence angle [deg]", "rebound angle [deg]", "Oblique impact: rebound angle",
                    plotDir + "/oblique_rebound.png");
    plotSweepCurves(spins, "incidence angle [deg]", "R omega' / v_n", "Oblique impact: spin after the rebound",
                    plotDir + "/oblique_spin.png");
    r += "\n![rebound angle against incidence](" + plotPrefix + "oblique_rebound.png)\n![spin against incidence](" +
         plotPrefix + "oblique_spin.png)\n";
  }
  r += "\n";
  return r;
}

// The settled bed's heights.
std::string bedText(const ValidationData& d, VerdictTally& tally) {
  std::string r;
  const Tolerances& tol = validationTolerances();
  r += "## Settled bed\n\n";
  r += "The seeded lattice, unsettled, in both codes, 1 s with the drive off; heights in the container frame (from "
       "the lowest point of the base), mean ± SE over seeds.\n\n";
  r += "| height | Sawtooth | LIGGGHTS | difference | bound | verdict |\n|---|---|---|---|---|---|\n";
  for (const ValidationCase& c : d.cases) {
    if (!c.bed) continue;
    const auto us = unitsOf(d, c);
    for (int k = 0; k < 2; ++k) {
      double RunValues::*field = k == 0 ? &RunValues::yMean : &RunValues::top;
      const Estimate s = estimates(us, field, &UnitResult::sawtooth), l = estimates(us, field, &UnitResult::liggghts);
      const Agreement g = agreementOf(s, l, tol.bedPerD * d.diameter);
      r += std::string("| ") + (k == 0 ? "mean centre height [mm]" : "95th percentile of the bead tops [mm]") + " | " +
           est(s, "%.2f", 1e3) + " | " + est(l, "%.2f", 1e3) + " | " + verdictCell(g, "%.2f", tally, 1e3) + " |\n";
    }
  }
  r += "\n";
  return r;
}

// The shaking runs of both codes, with their plots, and what the paper's laws change.
std::string shakingText(const ValidationData& d, VerdictTally& tally, const std::string& plotDir,
                        const std::string& plotPrefix) {
  std::string r;
  const Tolerances& tol = validationTolerances();
  r += "## Shaking: q(t) and Δx_cm(t)\n\n";
  r += "Time averages over [T/2, T] of T = " + f("%g", d.duration) + " s of shaking, " + std::to_string(d.seeds) +
       (d.seeds == 1 ? " seed" : " seeds") + ", mean ± SE (seeds completed in brackets).\n\n";
  r += "| case | ⟨q⟩_t Sawtooth [%] | LIGGGHTS [%] | diff | bound | verdict | ⟨Δx_cm⟩_t Sawtooth [cm] | LIGGGHTS [cm] "
       "| diff | bound | verdict |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string paperTable = "| case | ⟨q⟩_t Mindlin [%] | paper's laws [%] | change | 2 SE | beyond the seeds? | "
                           "⟨Δx_cm⟩_t Mindlin [cm] | paper's laws [cm] | change | 2 SE | beyond the seeds? |\n"
                           "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string plots;
  for (const ValidationCase& c : d.cases) {
    if (c.bed) continue;
    const auto us = unitsOf(d, c);
    const Estimate qs = estimates(us, &RunValues::q, &UnitResult::sawtooth),
                   ql = estimates(us, &RunValues::q, &UnitResult::liggghts),
                   qp = estimates(us, &RunValues::q, &UnitResult::paper);
    const Estimate xs = estimates(us, &RunValues::dx, &UnitResult::sawtooth),
                   xl = estimates(us, &RunValues::dx, &UnitResult::liggghts),
                   xp = estimates(us, &RunValues::dx, &UnitResult::paper);
    const Agreement gq = agreementOf(qs, ql, tol.q), gx = agreementOf(xs, xl, tol.dxPerHalfLength * d.cellLength / 2);
    r += "| " + c.label + " | " + est(qs, "%.1f") + " | " + est(ql, "%.1f") + " | " + verdictCell(gq, "%.1f", tally) + " | " +
         est(xs, "%.2f", 100) + " | " + est(xl, "%.2f", 100) + " | " + verdictCell(gx, "%.2f", tally, 100) + " |\n";
    const Agreement pq = agreementOf(qp, qs, 0), px = agreementOf(xp, xs, 0);
    auto beyond = [](const Agreement& g) {
      return g.verdict == "inconclusive" ? std::string("inconclusive") : g.verdict == "differs" ? "yes" : "no";
    };
    paperTable += "| " + c.label + " | " + est(qs, "%.1f") + " | " + est(qp, "%.1f") + " | " + f("%+.1f", pq.difference) +
                  " | " + f("%.1f", pq.bound) + " | " + beyond(pq) + " | " + est(xs, "%.2f", 100) + " | " +
                  est(xp, "%.2f", 100) + " | " + f("%+.2f", 100 * px.difference) + " | " + f("%.2f", 100 * px.bound) +
                  " | " + beyond(px) + " |\n";
    // Plots: the mean over seeds of each code.
    std::vector<std::string> fs_, fl, fp;
    for (const UnitResult* u : us) {
      if (u->sawtooth.completed()) fs_.push_back(u->sawtooth.series);
      if (u->liggghts.completed()) fl.push_back(u->liggghts.series);
      if (u->paper.completed()) fp.push_back(u->paper.series);
    }
    for (const char* col : {"q", "dx_cm"}) {
      SeriesPlotRequest req;
      const double scale = std::string(col) == "q" ? 1 : 100;
      const std::string yname = std::string(col) == "q" ? "q" : "dx_cm [cm]";
      for (const auto& [files, label] : {std::pair{fs_, std::string("Sawtooth, Mindlin")},
                                         std::pair{fl, std::string("LIGGGHTS")},
                                         std::pair{fp, std::string("Sawtooth, paper's laws")}}) {
        if (files.empty()) continue;
        SeriesTable t = meanCurve(files, col, scale, label);
        t.columns[1] = yname;
        req.tables.push_back(t);
        req.labels.push_back(label + " (" + std::to_string(files.size()) + (files.size() == 1 ? " seed)" : " seeds)"));
      }
      if (req.tables.empty()) continue;
      req.yColumn = yname;
      req.title = c.label + ": mean over seeds";
      // Named without the duration, so that the full study's plots replace the reduced one's.
      const std::string stem = c.name.substr(0, c.name.rfind('_'));
      const std::string name = std::string(col) + "_" + stem + ".png";
      plotSeries(req, plotDir + "/" + name);
      plots += "![" + std::string(col) + ", " + c.label + "](" + plotPrefix + name + ")\n";
    }
  }
  r += "\n" + plots + "\n";

  r += "## What the paper's laws change (Sawtooth only)\n\n";
  r += "The same scenes, seeds and initial states with the paper's tangential laws in place of Mindlin: Haff–Werner "
       "between beads (eq. 2), Kondic at the walls and plates, no rolling resistance (the paper has none); the damping "
       "stays LIGGGHTS'. \"Beyond the seeds\" applies the rule above with tol 0: |change| > 2 SE.\n\n";
  r += paperTable + "\n";
  return r;
}

// The speed table; one and two: the ranges of the ratios on one and two cores.
std::string speedText(const ValidationData& d, std::pair<double, double>& one, std::pair<double, double>& two) {
  std::string r;
  r += "## Speed on the matched scene\n\n";
  if (!d.speedNote.empty()) r += d.speedNote + "\n\n";
  if (!d.speed.empty()) {
    r += "Particle-steps per wall second (millions), median of " + std::to_string(d.speed.front().sawtooth1.size()) +
         " interleaved rounds (each round: LIGGGHTS 1 rank, LIGGGHTS 2 ranks, Sawtooth 1 thread, Sawtooth 2 threads, "
         "for every N), " + std::to_string(d.speedSteps) + " steps from the same exported settled beads (Sawtooth "
         "`World::advanceSteps`; LIGGGHTS' loop time), measured " + d.speedMeasured +
         ". The machine was shared with other work, so read the rounds as well as the medians. Sawtooth on 2 threads "
         "runs `model.wall_tangential: " + d.speed.front().sawtooth2Law + "`" +
         ".\n\n";
    r += "| N | Sawtooth 1 thread | LIGGGHTS 1 rank | ratio (rounds) | Sawtooth 2 threads | LIGGGHTS 2 ranks | ratio "
         "(rounds) |\n|---|---|---|---|---|---|---|\n";
    auto rounds = [](const std::vector<double>& a, const std::vector<double>& b) {
      std::vector<double> q;
      std::string s;
      for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        q.push_back(a[i] / b[i]);
        s += (i ? ", " : "") + f("%.1f", a[i] / b[i]);
      }
      return std::pair{q, s};
    };
    auto med = [](std::vector<double> v) -> double {
      std::erase_if(v, [](double x) { return !std::isfinite(x); });
      return v.empty() ? NAN : median(v);
    };
    for (const SpeedRow& s : d.speed) {
      const auto [q1, s1] = rounds(s.sawtooth1, s.liggghts1);
      const auto [q2, s2] = rounds(s.sawtooth2, s.liggghts2);
      for (const auto& [q, range] : {std::pair{med(q1), &one}, std::pair{med(q2), &two}})
        if (std::isfinite(q)) range->first = std::min(range->first, q), range->second = std::max(range->second, q);
      const std::string serialNote = " (serial below " + std::to_string(kMinBeadsPerThreadedLoop) + " beads)";
      r += "| " + std::to_string(s.n) + " | " + f("%.1f M", med(s.sawtooth1) / 1e6) + " | " +
           f("%.1f M", med(s.liggghts1) / 1e6) + " | " + f("%.1f×", med(q1)) + " (" + s1 + ") | " +
           f("%.1f M", med(s.sawtooth2) / 1e6) + (s.n < kMinBeadsPerThreadedLoop ? serialNote : "") + " | " +
           f("%.1f M", med(s.liggghts2) / 1e6) + " | " + f("%.1f×", med(q2)) + " (" + s2 + ") |\n";
    }
    r += "\n";
  }
  return r;
}

// How many runs completed, how long they took, and which did not.
std::string whatWasRunText(const ValidationData& d) {
  std::string r;
  int missing = 0, total = 0;
  double cpu = 0;
  for (const UnitResult& u : d.units)
    for (const RunValues* v : {&u.sawtooth, &u.liggghts, &u.paper}) {
      if (v == &u.paper && u.unit->vcase->bed) continue;
      ++total;
      if (!v->completed()) ++missing;
      else if (std::isfinite(v->seconds)) cpu += v->seconds;
    }
  r += "## What was run\n\n";
  r += "- Impacts: " + std::to_string(d.impacts.size()) + " cases in each code (one LIGGGHTS run of all of them).\n";
  r += "- Settled bed and shaking: " + std::to_string(total - missing) + " of " + std::to_string(total) +
       " runs completed (Sawtooth with Mindlin, LIGGGHTS, Sawtooth with the paper's laws; " + std::to_string(d.seeds) +
       (d.seeds == 1 ? " seed" : " seeds") + ", T = " + f("%g", d.duration) + " s); " + f("%.1f", cpu / 60) +
       " minutes of run time in all (the runs' own wall times: Sawtooth's run.json, LIGGGHTS' loop time; exports, "
       "imports and start-up not counted; on a shared machine a run's wall time exceeds its CPU time).\n";
  std::string notDone;
  for (const UnitResult& u : d.units)
    for (const auto& [v, code] : {std::pair{&u.sawtooth, "Sawtooth"}, std::pair{&u.liggghts, "LIGGGHTS"},
                                  std::pair{&u.paper, "paper's laws"}}) {
      if (v == &u.paper && u.unit->vcase->bed) continue;
      if (!v->completed())
        notDone += (notDone.empty() ? "" : ", ") + u.unit->vcase->name + " seed " + std::to_string(u.unit->seed) + " (" +
                   code + ": " + v->status + ")";
    }
  if (!notDone.empty()) r += "- Not completed: " + notDone + ".\n";
  if (d.seeds < 3 || d.duration < 20)
    r += "- This is a reduced study. The full size is the command's default, 3 seeds × 20 s of shaking: `sawtooth "
         "validate liggghts` runs it, reusing the settled bed, the impacts and every finished run of the same scene.\n";
  if (!d.liggghtsFound) r += "- `liggghts` was not found on PATH: no LIGGGHTS run was made.\n";
  r += "\n";
  return r;
}

}  // namespace

std::string validationReport(const ValidationData& d, const std::string& plotDir, const std::string& plotPrefix) {
  fs::create_directories(plotDir);
  std::string r = headerText(d);
  const std::size_t summaryAt = r.size();
  VerdictTally tally;
  r += matchedPhysicsText(d) + agreementRuleText(d);
  r += impactsText(d, tally, plotDir, plotPrefix);
  r += bedText(d, tally);
  r += shakingText(d, tally, plotDir, plotPrefix);
  std::pair<double, double> one{INFINITY, -INFINITY}, two{INFINITY, -INFINITY};  // speed ratio ranges
  r += speedText(d, one, two);
  std::string summary = "## Summary\n\n";
  summary += "- " + std::to_string(tally.agrees + tally.differs + tally.inconclusive) + " comparisons of the two codes: " +
             std::to_string(tally.agrees) + " agree, " + std::to_string(tally.differs) + " differ, " +
             std::to_string(tally.inconclusive) + " inconclusive, by the rule below (T = " + f("%g", d.duration) +
             " s of shaking, " + std::to_string(d.seeds) + (d.seeds == 1 ? " seed" : " seeds") + ").\n";
  if (std::isfinite(one.first))
    summary += "- Speed, Sawtooth over LIGGGHTS (medians over rounds, N = 500 … 4000): " + f("%.1f", one.first) + "–" +
               f("%.1f", one.second) + "× on one core, " + f("%.1f", two.first) + "–" + f("%.1f", two.second) +
               "× on two.\n";
  summary += "- What the paper's Haff–Werner/Kondic laws change against Mindlin: the section of that name.\n\n";
  r.insert(summaryAt, summary);
  r += whatWasRunText(d);
  return r;
}

}  // namespace saw
