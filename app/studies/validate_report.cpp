#include "app/studies/validate_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/text_format.h"
#include "app/interchange/liggghts_export_command.h"
#include "app/report/json_table.h"
#include "app/run/json_file.h"
#include "app/run/particle_csv.h"
#include "app/run/provenance.h"
#include "app/scene/enum_names.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/validate_tables.h"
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

// The title and where the numbers come from.
std::string headerText(const ValidationData& d) {
  std::string r = "# Sawtooth against LIGGGHTS on matched physics\n\n";
  r += "Written by `" + d.command + "`" +
       (d.fromRecords ? " from the committed records, without rerunning" : "") +
       ". The impacts and the rolling bead are measured by the composing build; the bed and shaking runs by the "
       "commits below (their run.json), on the same machine; the speed table says its own. Runs are in `" +
       d.outDisplay + "` (not committed); every value the verdicts use, seed by seed, is in "
       "`validation/records/validation.json` beside this report (committed), so that it can be judged again, "
       "under these rules or changed ones, with `--from-records`.\n\n";
  r += provenanceMarkdown(d.provenance) + "\n";
  return r;
}

std::string summaryText(const ValidationData& d, const ValidationTables& t) {
  const ComparisonTally& c = t.tally;
  std::string r = "## Summary\n\n";
  r += "- " + std::to_string(c.agrees + c.disagrees + c.inconclusive + c.notMeasured) +
       " comparisons that discriminate, by the rules below (T = " + f("%g", d.duration) + " s of shaking, " +
       std::to_string(d.seeds) + (d.seeds == 1 ? " seed" : " seeds") + "): " + std::to_string(c.agrees) + " agree, " +
       std::to_string(c.disagrees) + " disagree, " + std::to_string(c.inconclusive) + " inconclusive, " +
       std::to_string(c.notMeasured) + " not measured.\n";
  r += "- " + std::to_string(c.identities) + " identity checks (one closed-form result compared with itself), " +
       std::to_string(c.identitiesHeld) + " of them identical; they are not counted as agreements.\n";
  r += "- " + std::to_string(c.marginAboveSignal) +
       " comparisons whose margin is not smaller than their signal (the values are within the margin of zero), "
       "not counted as agreements.\n";
  if (t.spreadNotes.empty())
    r += "- Seed-to-seed spreads: no case where the two codes' spreads differ by the F test (5 %).\n";
  else {
    r += "- Seed-to-seed spreads that differ between the codes (F test, 5 %): ";
    for (std::size_t i = 0; i < t.spreadNotes.size(); ++i) r += (i ? "; " : "") + t.spreadNotes[i];
    r += ".\n";
  }
  r += "- What the paper's Haff–Werner/Kondic laws change against Mindlin: the section of that name.\n\n";
  return r;
}

// The rules, each margin with its reason.
std::string rulesText(const ValidationTables& t) {
  std::string r = "## The rules (fixed before the results)\n\n";
  r += "Every margin is the smallest difference between the two codes that would matter for its observable, stated "
       "with its reason below (`app/studies/validate_rules.cpp`), never the size of a difference the codes are known "
       "to have and never fitted to the results. Over seeds, a comparison **agrees** when the 90 % Student-t interval "
       "of the Welch difference Sawtooth − LIGGGHTS lies inside (−margin, margin) (equivalence by two one-sided tests "
       "at 5 %), **disagrees** when it lies wholly outside, and is **inconclusive** when it straddles a bound "
       "(`app/report/statistics.h`); with one seed in a code it is not measured. A deterministic value (one impact, "
       "the rolling bead) is its own interval. An **identity check** compares one closed-form result with itself: "
       "it can expose a coding slip, not a modelling difference, so it is reported and not counted as an agreement "
       "(a failed one would count as a disagreement). A comparison whose margin is not smaller than its signal (the "
       "smaller of the two codes' |value|) cannot tell a code that gets the observable from one that gives zero: its "
       "agreement is not counted either. The seed-to-seed spreads are compared by the two-sided F test of equal "
       "variances at 5 %.\n\n";
  return r + markdownTable(t.rules) + "\n";
}

// A plot's Markdown link when the file exists.
std::string plotLink(const std::string& alt, const std::string& plotDir, const std::string& plotPrefix,
                     const std::string& name) {
  return fs::exists(plotDir + "/" + name) ? "![" + alt + "](" + plotPrefix + name + ")\n" : "";
}

void obliquePlots(const ValidationData& d, const std::string& plotDir) {
  std::vector<SweepCurve> curves(3), spins(3);
  curves[0].label = spins[0].label = "Sawtooth (Mindlin)";
  curves[1].label = spins[1].label = "LIGGGHTS";
  curves[2].label = spins[2].label = "Sawtooth (Kondic)";
  for (const ImpactRow& row : d.impacts) {
    if (row.c.angleDeg == 0) continue;
    const ImpactResult* codes[3] = {&row.sawtooth, &row.liggghts, &row.kondic};
    for (int k = 0; k < 3; ++k) {
      curves[k].points.push_back({row.c.angleDeg, codes[k]->reboundDeg, 0});
      spins[k].points.push_back({row.c.angleDeg, codes[k]->spin, 0});
    }
  }
  const auto noValue = [](const SweepCurve& c) {
    return std::none_of(c.points.begin(), c.points.end(), [](const SweepPoint& p) { return std::isfinite(p.mean); });
  };
  std::erase_if(curves, noValue);
  std::erase_if(spins, noValue);
  if (curves.empty() || curves.front().points.empty()) return;
  plotSweepCurves(curves, "incidence angle [deg]", "rebound angle [deg]", "Oblique impact: rebound angle",
                  plotDir + "/oblique_rebound.png");
  plotSweepCurves(spins, "incidence angle [deg]", "R omega' / v_n", "Oblique impact: spin after the rebound",
                  plotDir + "/oblique_spin.png");
}

std::string impactsText(const ValidationData& d, const ValidationTables& t, const std::string& plotDir,
                        const std::string& plotPrefix) {
  std::string r = "## Head-on impacts: restitution (identity checks)\n\n";
  if (!d.impactNote.empty()) r += d.impactNote + "\n\n";
  r += "Normal speed 0.5 m/s (the peak wall speed at 15 Hz is 0.47 m/s); pairs in their centre-of-mass frame, walls "
       "the plane x = 0; no gravity. Both codes integrate one law, Hertz with LIGGGHTS' damping, whose coefficient "
       "each builds from the same e, with the same velocity Verlet step, nothing else acting: the comparison is an "
       "identity. (\"table e\" is the scene's restitution; with the force clamp both codes give a slightly higher e.)\n\n";
  r += markdownTable(t.restitution) + "\n";
  r += "## Oblique impact on a flat wall\n\n";
  r += "A bead hits the wall at 0.5 m/s normal speed with a tangential speed v_n tan θ and no spin. v_t' and Rω' after "
       "the rebound in units of v_n; the rebound angle from the normal. \"Kondic\" is Sawtooth with the paper's wall "
       "law (`model.wall_tangential: kondic`), for comparison only. Margins: 5 % of the mean of the two codes' "
       "values.\n\n";
  r += markdownTable(t.oblique) + "\n";
  if (!d.fromRecords) obliquePlots(d, plotDir);
  r += plotLink("rebound angle against incidence", plotDir, plotPrefix, "oblique_rebound.png");
  r += plotLink("spin against incidence", plotDir, plotPrefix, "oblique_spin.png");
  return r + "\n";
}

std::string rollingText(const ValidationData& d, const ValidationTables& t) {
  const RollingRow& w = d.rolling;
  std::string r = "## Rolling resistance: the elastic–plastic rolling spring (epsd2)\n\n";
  if (!d.rollingNote.empty()) r += d.rollingNote + "\n\n";
  r += "One steel bead on a flat floor under gravity, with `model.rolling: epsd2` (LIGGGHTS "
       "`rolling_friction epsd2`: the spring torque M ← M + k_t R² ω_r dt, limited by μ_r R |F_n|, no rolling dashpot), "
       "the matched scene's moduli, friction, μ_r = " + f("%g", w.muR) + " and dt; it starts at its equilibrium overlap "
       "rolling without slip at v0 = " + f("%g", w.c.speed) + " m/s, and both codes record x and v_x every step. At the "
       "plastic limit the torque is the constant μ_r R m g, so the stop distance is 7 v0² / (10 μ_r g) in both codes "
       "(an identity check); the rock-back, how far the loaded spring swings the stopped bead back within 10 ms, is "
       "what the elastic part adds, and depends on k_r = k_t R² and on the tangential spring each code builds. "
       "\"cdt\" is Sawtooth with the constant-torque law, for comparison only: it stops at the same distance and "
       "swings back less, as only its tangential spring unloads. Margin of the rock-back: 5 % of the mean of the two codes' values.\n\n";
  return r + markdownTable(t.rolling) + "\n";
}

std::string bedText(const ValidationTables& t) {
  std::string r = "## Settled bed\n\n";
  r += "The seeded lattice, unsettled, in both codes, 1 s with the drive off; heights in the container frame (from "
       "the lowest point of the base), mean ± SE over seeds (seeds in brackets).\n\n";
  return r + markdownTable(t.bed) + "\n";
}

void shakingPlots(const ValidationData& d, const ValidationCase& c, const std::string& plotDir) {
  std::vector<std::string> fs_, fl, fp;
  for (const UnitResult& u : d.units) {
    if (u.unit->vcase->name != c.name) continue;
    if (u.sawtooth.completed()) fs_.push_back(u.sawtooth.series);
    if (u.liggghts.completed()) fl.push_back(u.liggghts.series);
    if (u.paper.completed()) fp.push_back(u.paper.series);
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
    plotSeries(req, plotDir + "/" + col + "_" + c.name.substr(0, c.name.rfind('_')) + ".png");
  }
}

std::string shakingText(const ValidationData& d, const ValidationTables& t, const std::string& plotDir,
                        const std::string& plotPrefix) {
  std::string r = "## Shaking: q(t) and Δx_cm(t)\n\n";
  r += "Time averages over [T/2, T] of T = " + f("%g", d.duration) + " s of shaking, " + std::to_string(d.seeds) +
       (d.seeds == 1 ? " seed" : " seeds") + ", mean ± SE (seeds completed in brackets).\n\n";
  r += markdownTable(t.shaking) + "\n";
  r += "### Seed-to-seed spreads\n\nThe standard deviations over seeds of each code, their ratio and the ratio beyond "
       "which the two-sided F test (5 %) rejects equal variances. Spreads that differ mean one code's runs scatter "
       "more than the other's: their means can then agree while the codes do not behave alike.\n\n";
  r += markdownTable(t.spreads) + "\n";
  std::string plots;
  for (const ValidationCase& c : d.cases) {
    if (c.bed) continue;
    if (!d.fromRecords) shakingPlots(d, c, plotDir);
    const std::string stem = c.name.substr(0, c.name.rfind('_'));
    plots += plotLink("q, " + c.label, plotDir, plotPrefix, "q_" + stem + ".png");
    plots += plotLink("dx_cm, " + c.label, plotDir, plotPrefix, "dx_cm_" + stem + ".png");
  }
  r += plots + "\n";
  r += "## What the paper's laws change (Sawtooth only)\n\n";
  r += "The same scenes, seeds and initial states with the paper's tangential laws in place of Mindlin: Haff–Werner "
       "between beads (eq. 2), Kondic at the walls and plates, no rolling resistance (the paper has none); the damping "
       "stays LIGGGHTS'. \"Beyond the seeds\": the 95 % interval of the change (Welch) excludes 0.\n\n";
  return r + markdownTable(t.paperLaws) + "\n";
}

// The comparisons whose verdict the earlier rule gave otherwise.
std::string ruleChangesText(const ValidationTables& t) {
  std::string r = "## What the margins change against the earlier rule\n\n";
  r += "The earlier rule called a comparison an agreement when |difference| ≤ 2 √(SE_S² + SE_L²) + tol, tol the "
       "size of a difference the two codes were known to have (restitution 0.005; v_t'/v_n 0.1 μ(1 + e); Rω'/v_n "
       "0.25 μ(1 + e); ⟨q⟩_t 5 points; ⟨Δx_cm⟩_t 5 % of L/2; bed heights 0.1 d). Every comparison of these runs whose "
       "verdict or standing differs under the margins above, and the rule that changed it:\n\n";
  return r + markdownTable(t.ruleChanges) + "\n";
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
      return v.empty() ? NAN : stats::median(v);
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
  r += "- Rolling (epsd2): one bead in each code (one LIGGGHTS run), and Sawtooth with cdt.\n";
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

std::string validationReport(const ValidationData& d, const ValidationTables& t, const std::string& plotDir,
                             const std::string& plotPrefix) {
  fs::create_directories(plotDir);
  std::string r = headerText(d) + summaryText(d, t) + matchedPhysicsText(d) + rulesText(t);
  r += impactsText(d, t, plotDir, plotPrefix) + rollingText(d, t) + bedText(t) + shakingText(d, t, plotDir, plotPrefix);
  r += ruleChangesText(t);
  std::pair<double, double> one{INFINITY, -INFINITY}, two{INFINITY, -INFINITY};  // speed ratio ranges
  r += speedText(d, one, two);
  if (std::isfinite(one.first)) {
    const std::string line = "- Speed, Sawtooth over LIGGGHTS (medians over rounds, N = 500 … 4000): " +
                             f("%.1f", one.first) + "–" + f("%.1f", one.second) + "× on one core, " +
                             f("%.1f", two.first) + "–" + f("%.1f", two.second) + "× on two.\n";
    r.insert(r.find("- What the paper's Haff"), line);
  }
  return r + whatWasRunText(d);
}

nlohmann::ordered_json validationJson(const ValidationData& d, const ValidationTables& t) {
  nlohmann::ordered_json j;
  j["command"] = d.command;
  j["provenance"] = provenanceJson(d.provenance);
  j["duration_s"] = d.duration;
  j["seeds"] = d.seeds;
  const ComparisonTally& c = t.tally;
  j["summary"] = {{"agrees", c.agrees}, {"disagrees", c.disagrees}, {"inconclusive", c.inconclusive},
                  {"not_measured", c.notMeasured}, {"identity_checks", c.identities},
                  {"identity_checks_identical", c.identitiesHeld}, {"margin_not_below_signal", c.marginAboveSignal},
                  {"spreads_differ", t.spreadNotes}};
  j["rules"] = jsonTable(t.rules);
  j["comparisons"] = t.comparisons;
  j["restitution"] = jsonTable(t.restitution);
  j["oblique"] = jsonTable(t.oblique);
  j["rolling"] = jsonTable(t.rolling);
  j["bed"] = jsonTable(t.bed);
  j["shaking"] = jsonTable(t.shaking);
  j["spreads"] = jsonTable(t.spreads);
  j["paper_laws"] = jsonTable(t.paperLaws);
  j["rule_changes"] = jsonTable(t.ruleChanges);
  return j;
}

}  // namespace saw
