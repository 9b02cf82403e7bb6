#include "app/studies/sensitivity_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/report/json_table.h"
#include "app/report/number_format.h"
#include "app/report/report_provenance.h"
#include "app/scene/enum_names.h"
#include "app/studies/figures_claims.h"
#include "app/studies/sweep_plan.h"
#include "render/plots.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

std::string num(double v) { return formatNumber(v, significantDigits(3)); }

// The statistic the tables and plots show for a claim: its rule's first quantity, or the log ratio of a
// ratio rule, so that it is the same quantity at every point.
std::string statisticName(const PaperClaim& claim) {
  if (claim.rule.kind == RuleKind::ratio_within)
    return "ln(" + claim.quantities.at(0) + " / " + claim.quantities.at(1) + ")";
  return claim.quantities.at(0);
}

std::string statisticHeading(const PaperClaim& claim) {
  const bool unit = !claim.rule.unit.empty() && claim.rule.kind != RuleKind::ratio_within;
  return statisticName(claim) + (unit ? " [" + claim.rule.unit + "]" : "");
}

const stats::Quantity* quantityNamed(const ClaimQuantities& qs, const std::string& name) {
  for (const auto& [n, q] : qs)
    if (n == name) return &q;
  return nullptr;
}

stats::Quantity shownStatistic(const PaperClaim& claim, const ClaimQuantities& qs) {
  const stats::Quantity* a = quantityNamed(qs, claim.quantities.at(0));
  if (claim.rule.kind != RuleKind::ratio_within) return a ? *a : stats::Quantity{};
  const stats::Quantity* b = quantityNamed(qs, claim.quantities.at(1));
  return a && b ? stats::logRatio(*a, *b) : stats::Quantity{};
}


std::string statText(const PointClaim& c) {
  if (!c.stat.ok) return "–";
  return num(c.stat.value) + " ± " + num(c.stat.se);
}

// The table's two first columns for a point.
std::pair<std::string, std::string> pointColumns(const SensitivityPoint& p) {
  if (p.coords.empty()) return {"(baseline)", "paper_common"};
  std::string a, b;
  for (const auto& [name, label] : p.coords) {
    a += (a.empty() ? "" : " × ") + name;
    b += (b.empty() ? "" : ", ") + label;
  }
  return {a, b};
}

std::string pointName(const SensitivityPoint& p) {
  if (p.coords.empty()) return "the baseline (paper_common)";
  std::string s;
  for (const auto& [name, label] : p.coords) s += (s.empty() ? "" : " and ") + name + " = " + label;
  return s;
}

std::string joined(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : "; ") + x;
  return s;
}

const PointResult* baselineOf(const std::vector<PointResult>& results) {
  for (const PointResult& r : results)
    if (r.point->coords.empty() && !r.point->confirm) return &r;
  return nullptr;
}

// The claim at a point; a point without it (or no point) has its runs missing.
PointClaim claimAt(const PointResult* r, const std::string& id) {
  return r && r->claims.count(id) ? r->claims.at(id) : claimWithoutRuns(ClaimRuns::missing, "");
}

bool verdictIs(const PointClaim& c, Verdict v) { return c.runs == ClaimRuns::complete && c.verdict == v; }

// The one-at-a-time points of a parameter, with the baseline at its own value: (label, result).
std::vector<std::pair<std::string, const PointResult*>> parameterLine(const SensitivityParameter& p,
                                                                      const std::vector<PointResult>& results) {
  std::vector<std::pair<std::string, const PointResult*>> line;
  for (const SensitivityValue& v : p.values) {
    const PointResult* at = nullptr;
    for (const PointResult& r : results) {
      const auto& c = r.point->coords;
      if (v.baseline() ? c.empty() : (c.size() == 1 && c[0].first == p.name && c[0].second == v.label)) at = &r;
    }
    if (at) line.emplace_back(v.label, at);
  }
  return line;
}

// How far a point's statistic lies from the baseline's: the change, and the change in units of the
// combined standard error (the raw change where that is zero or unknown).
struct Effect {
  bool ok = false;
  double change = 0, z = 0;
};
Effect effectOf(const PointResult* base, const PointResult& r, const std::string& id) {
  Effect e;
  if (!base || !base->claims.count(id) || !r.claims.count(id)) return e;
  const ClaimStatistic b = base->claims.at(id).stat, s = r.claims.at(id).stat;
  if (!b.ok || !s.ok || !std::isfinite(b.value) || !std::isfinite(s.value)) return e;
  e.change = s.value - b.value;
  const double se = std::hypot(b.se, s.se);
  e.z = std::isfinite(se) && se > 0 ? std::fabs(e.change) / se : std::fabs(e.change);
  e.ok = std::isfinite(e.z);
  return e;
}

// Each parameter's largest one-at-a-time effect on a claim, largest first.
std::vector<std::pair<const SensitivityParameter*, double>> rankedParameters(const SensitivityPlan& plan,
                                                                           const std::string& id,
                                                                           const std::vector<PointResult>& results) {
  const PointResult* base = baselineOf(results);
  std::vector<std::pair<const SensitivityParameter*, double>> ranked;
  for (const SensitivityParameter& p : plan.parameters) {
    double best = -1;
    for (const auto& [label, r] : parameterLine(p, results))
      if (r != base)
        if (const Effect e = effectOf(base, *r, id); e.ok) best = std::max(best, e.z);
    if (best >= 0) ranked.emplace_back(&p, best);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return ranked;
}

// The parameter whose one-at-a-time values move the claim's statistic furthest from the baseline's.
const SensitivityParameter* mostInfluential(const SensitivityPlan& plan, const std::string& id,
                                            const std::vector<PointResult>& results) {
  const auto ranked = rankedParameters(plan, id, results);
  return ranked.empty() ? nullptr : ranked.front().first;
}

// Per claim, the parameters that move it most (one at a time), and whether any changes its verdict: what
// the crossed pairs should combine.
void writeWhatMoves(std::ostringstream& o, const SensitivityPlan& plan, const std::vector<PointResult>& results) {
  o << "## What moves each claim\n\nThe largest change of each claim's statistic from the baseline's over a "
       "parameter's one-at-a-time values, in units of the combined standard error (|Δ| / √(SE₁² + SE₂²)); the "
       "three largest per claim, and the points where the verdict differs from the baseline's.\n\n";
  const PointResult* base = baselineOf(results);
  for (const std::string& id : plan.claims) {
    const auto ranked = rankedParameters(plan, id, results);
    o << "- **" << id << "**: ";
    if (ranked.empty()) {
      o << "not measured yet.\n";
      continue;
    }
    for (std::size_t i = 0; i < ranked.size() && i < 3; ++i)
      o << (i ? ", " : "") << ranked[i].first->name << " " << formatNumber(ranked[i].second, fixedDigits(1)) << " SE";
    const PointClaim atBase = claimAt(base, id);
    std::vector<std::string> flips;
    for (const PointResult& r : results) {
      if (&r == base || !r.claims.count(id)) continue;
      const PointClaim& c = r.claims.at(id);
      if (c.decided() && !c.sameOutcome(atBase)) flips.push_back(pointName(*r.point) + " (" + c.word() + ")");
    }
    o << ". Verdict differs from the baseline's (" << atBase.word() << ") at: " << joined(flips) << ".\n";
  }
  o << "\n";
}

// The claim's statistic against one parameter: against its values where they are all numbers, else
// against their labels in the plan's order; "" on success.
std::string plotClaim(const PaperClaim& claim, const SensitivityParameter& p,
                      const std::vector<PointResult>& results, const std::string& path, std::string& xNote) {
  bool numeric = true;
  std::vector<std::string> labels;
  for (const SensitivityValue& v : p.values) {
    char* end = nullptr;
    std::strtod(v.label.c_str(), &end);
    numeric = numeric && end != v.label.c_str();
    labels.push_back(v.label);
  }
  std::vector<SweepPoint> pts;
  for (const auto& [label, r] : parameterLine(p, results)) {
    const auto it = r->claims.find(claim.id);
    if (it == r->claims.end() || !it->second.stat.ok || !std::isfinite(it->second.stat.value)) continue;
    const double x = numeric ? std::strtod(label.c_str(), nullptr)
                             : static_cast<double>(std::find(labels.begin(), labels.end(), label) - labels.begin());
    pts.push_back({x, it->second.stat.value, std::isfinite(it->second.stat.se) ? it->second.stat.se : 0});
  }
  xNote = p.name;
  if (pts.size() < 2) return "fewer than two points of " + p.name + " measured";
  const std::string y = statisticHeading(claim) + " ± SE";
  try {
    if (numeric) plotSweep(pts, xNote, y, statisticName(claim), path);
    else plotSweepCategories(pts, labels, xNote, y, statisticName(claim), path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string recordedWord(const PointClaim& c) { return c.recordedVerdict ? nameOf(*c.recordedVerdict) : ""; }

// Where the records were made under another rule than the claim's in scenes/claims.yaml: that rule, and
// the points whose verdict it decided otherwise.
void writeRecordedRules(std::ostringstream& o, const PaperClaim& claim, const std::vector<PointResult>& results) {
  const std::string now = ruleText(claim);
  std::map<std::string, std::vector<std::string>> changed;  // recorded rule -> "point (old → new)"
  std::map<std::string, int> under;                          // recorded rule -> points judged under it
  for (const PointResult& r : results) {
    const auto it = r.claims.find(claim.id);
    if (it == r.claims.end() || it->second.recordedRule.empty() || it->second.recordedRule == now) continue;
    const PointClaim& c = it->second;
    ++under[c.recordedRule];
    if (c.recordedVerdict != c.verdict)
      changed[c.recordedRule].push_back(pointName(*r.point) + " (" + recordedWord(c) + " → " + c.word() + ")");
  }
  for (const auto& [rule, n] : under) {
    const auto& list = changed[rule];
    o << "The records of " << n << " points were judged by the rule \"" << rule << "\" when they were made; "
      << "the rule above decides their quantities again, and changes the verdict at " << list.size() << " of them"
      << (list.empty() ? "" : ": " + joined(list)) << ".\n\n";
  }
}

// A record made under another rule: its verdict there, where it differs from the rule's now.
std::string recordedText(const PointClaim& c) {
  if (!c.recordedVerdict || *c.recordedVerdict == c.verdict) return "";
  return "the record's rule: " + recordedWord(c);
}

Table claimTable(const PaperClaim& claim, const std::vector<PointResult>& results) {
  Table t;
  t.columns = {{"parameter", "parameter", {}}, {"value", "value", {}},
               {"statistic", statisticHeading(claim), significantDigits(3)}, {"se", "SE", significantDigits(2)},
               {"interval", "interval", {}}, {"change", "change from baseline", {}}, {"verdict", "verdict", {}},
               {"note", "note", {}}};
  const PointResult* base = baselineOf(results);
  for (const PointResult& r : results) {
    const auto [a, b] = pointColumns(*r.point);
    const auto it = r.claims.find(claim.id);
    if (it == r.claims.end() || it->second.runs == ClaimRuns::missing) continue;  // listed once, under "Missing points"
    const PointClaim& c = it->second;
    const bool decided = verdictIs(c, Verdict::agrees) || verdictIs(c, Verdict::disagrees);
    const Effect e = &r == base ? Effect{} : effectOf(base, r, claim.id);
    const std::string change = e.ok ? formatNumber(e.change, withSign(significantDigits(3))) + " (" +
                                          formatNumber(e.z, fixedDigits(1)) + " SE)"
                                    : "–";
    std::string note = c.note;
    if (const std::string rec = recordedText(c); !rec.empty()) note += (note.empty() ? "" : "; ") + rec;
    t.addRow({textCell(a), textCell(b), numberCell(c.stat.ok ? c.stat.value : kNotANumber),
              numberCell(c.stat.ok ? c.stat.se : kNotANumber), textCell(formatInterval(c.interval, significantDigits(3))),
              textCell(change), textCell(c.word(), decided), textCell(note)});
  }
  return t;
}

// What the study writes beside its report (records, plots, the report and its twin), which is no change of
// the tree the report describes.
std::vector<std::string> writtenByTheStudy(const std::string& recordDir, const std::string& plotDir) {
  const fs::path docs = fs::path(plotDir).parent_path();
  return {recordDir, plotDir, (docs / "SENSITIVITY.md").string(), (docs / "SENSITIVITY.json").string()};
}

std::vector<std::string> pointsWith(const std::vector<PointResult>& results, const std::string& id, Verdict verdict) {
  std::vector<std::string> out;
  for (const PointResult& r : results)
    if (verdictIs(claimAt(&r, id), verdict)) out.push_back(pointName(*r.point));
  return out;
}

// The plain statement, from the tables: where each claim holds, and where all of them hold together.
// The point a confirmation reruns at the study's setting (its folder without "confirm/"), or null.
const PointResult* studyPointOf(const PointResult& confirm, const std::vector<PointResult>& results) {
  const std::string folder = confirm.point->folder.substr(std::string("confirm/").size());
  for (const PointResult& r : results)
    if (r.point->folder == folder) return &r;
  return nullptr;
}

void writeHolds(std::ostringstream& o, const SensitivityPlan& plan, const std::vector<PointResult>& results,
                const std::vector<PointResult>& confirms) {
  o << "## Where each claim holds\n\nComputed from the tables below: a point counts for a claim once the runs that "
       "claim reads are all finished.\n\n";
  const PointResult* base = baselineOf(results);
  for (const std::string& id : plan.claims) {
    const PointClaim atBase = claimAt(base, id);
    const auto agrees = pointsWith(results, id, Verdict::agrees), disagrees = pointsWith(results, id, Verdict::disagrees),
               inconclusive = pointsWith(results, id, Verdict::inconclusive);
    const std::size_t measured = agrees.size() + disagrees.size() + inconclusive.size();
    o << "- **" << id << "** (baseline: " << atBase.word() << "). ";
    if (measured > 1 && (agrees.size() == measured || disagrees.size() == measured)) {
      o << (agrees.empty() ? "Disagrees" : "Agrees") << " at every one of the " << measured << " points measured.";
    } else {
      o << "Agrees at: " << joined(agrees) << ". Disagrees at: " << joined(disagrees) << ".";
      if (!inconclusive.empty()) o << " Inconclusive at: " << joined(inconclusive) << ".";
    }
    int decided = 0, planned = 0;
    const auto claimFigures = plan.claimFigures.find(id);
    for (const PointResult& r : results) {
      if (!r.point->notRun.empty()) continue;
      // A point that runs some figures only (a crossed point, a parameter of some figures) plans the claims
      // whose figure scenes it runs.
      bool runsClaim = true;
      if (!r.point->figures.empty() && claimFigures != plan.claimFigures.end()) {
        std::set<std::string> runs;
        for (const std::string& f : r.point->figures)
          for (const std::string& stem : figureScenes(f)) runs.insert(stem);
        for (const std::string& f : claimFigures->second)
          for (const std::string& stem : figureScenes(f)) runsClaim = runsClaim && runs.count(stem) > 0;
      }
      if (!runsClaim) continue;
      ++planned;
      const auto it = r.claims.find(id);
      decided += it != r.claims.end() && it->second.runs != ClaimRuns::missing;
    }
    // The confirmations' verdicts, which the production setting decides: a verdict they change is named.
    // A point agrees in the end where its confirmation agrees, or where it agrees unconfirmed.
    std::vector<std::string> confirmed;
    std::set<std::string> agreesInTheEnd, overturned;
    for (const PointResult& c : confirms) {
      const PointClaim v = claimAt(&c, id);
      if (v.runs == ClaimRuns::missing) continue;
      const PointClaim study = claimAt(studyPointOf(c, results), id);
      confirmed.push_back(pointName(*c.point) + " " + v.word() +
                          (study.sameOutcome(v) ? "" : " (" + std::string(study.word()) + " at the study's setting)"));
      (verdictIs(v, Verdict::agrees) ? agreesInTheEnd : overturned).insert(pointName(*c.point));
    }
    for (const std::string& a : agrees)
      if (!overturned.count(a)) agreesInTheEnd.insert(a);
    if (!confirmed.empty()) o << " At the production setting (\"Confirmation\" below): " << joined(confirmed) << ".";
    if (verdictIs(atBase, Verdict::disagrees)) {
      const std::set<std::string>& fix = agreesInTheEnd;
      if (!fix.empty())
        o << " If the paper's runs satisfied it, they differed from paper_common as at one of the agreeing points.";
      else if (decided < planned)
        o << " Measured at " << decided << " of " << planned << " points so far; none makes it hold.";
      else
        o << " No setting of the study makes it hold, so the paper's result is not explained by these choices.";
    }
    o << "\n";
  }
  // A crossed point measures only some claims: where all it measured agree, it is listed apart, with the
  // claims it leaves open.
  std::vector<std::string> all, measuredAll;
  for (const PointResult& r : results) {
    bool every = !plan.claims.empty();
    std::string open;
    for (const std::string& id : plan.claims) {
      const auto it = r.claims.find(id);
      const bool absent = it == r.claims.end() || it->second.runs == ClaimRuns::missing;
      if (absent && r.runsTotal > 0 && r.runsDone == r.runsTotal) open += (open.empty() ? "" : ", ") + id;
      else every = every && !absent && verdictIs(it->second, Verdict::agrees);
    }
    if (every && open.empty()) all.push_back(pointName(*r.point));
    else if (every) measuredAll.push_back(pointName(*r.point) + " (not measured there: " + open + ")");
  }
  o << "\nEvery claim agrees at: " << joined(all) << ".\n";
  if (!measuredAll.empty()) o << "Every claim measured agrees at: " << joined(measuredAll) << ".\n";
  o << "\n";
}

// A claim that compares two points of the study (scenes: ["sensitivity: a=x", "sensitivity: a=y"]): the
// difference of <q>_t under horizontal shaking (Fig. 4's runs) between them, judged by the claim's rule.
struct BetweenPoints {
  const PaperClaim* claim = nullptr;
  const PointResult* from = nullptr;
  const PointResult* to = nullptr;
  stats::Quantity qFrom, qTo;  // <q>_t (horizontal) at each; not measured where a point lacks it
  ClaimJudgement judgement;
};

std::vector<BetweenPoints> betweenPoints(const SensitivityPlan& plan, const std::vector<PointResult>& results) {
  std::vector<BetweenPoints> out;
  for (const PaperClaim& claim : plan.claimsFile.claims) {
    std::vector<const PointResult*> at;
    for (const std::string& scene : claim.scenes) {
      if (scene.rfind("sensitivity: ", 0) != 0) continue;
      const std::string folder = scene.substr(std::string("sensitivity: ").size());
      for (const PointResult& r : results)
        if (r.point->folder == folder && !r.point->confirm) at.push_back(&r);
    }
    if (at.size() != 2 || claim.quantities.size() != 1) continue;
    const auto horizontal = [](const PointResult* r) {
      const auto it = r->claims.find("horizontal_above_vertical");
      const stats::Quantity* q = it == r->claims.end() ? nullptr : quantityNamed(it->second.quantities, "q_horizontal");
      return q ? *q : stats::Quantity{};
    };
    BetweenPoints b{&claim, at[0], at[1], horizontal(at[0]), horizontal(at[1]), {}};
    b.judgement = judgeClaim(claim, {{claim.quantities[0], stats::difference(b.qTo, b.qFrom)}});
    out.push_back(b);
  }
  return out;
}

void writeBetweenPoints(std::ostringstream& o, const SensitivityPlan& plan, const std::vector<PointResult>& results) {
  for (const BetweenPoints& b : betweenPoints(plan, results)) {
    const PaperClaim& claim = *b.claim;
    const ClaimJudgement& j = b.judgement;
    o << "## Claim " << claim.id << " (between two points)\n\n\"" << claim.quote << "\" (§" << claim.section
      << ")\n\nRule: " << ruleText(claim) << ". " << claim.rule.reason << ". The statistic: " << claim.statistic
      << ".\n\n<q>_t (horizontal) at " << pointName(*b.from->point) << ": " << formatValueSe(b.qFrom, fixedDigits(1))
      << " %; at " << pointName(*b.to->point) << ": " << formatValueSe(b.qTo, fixedDigits(1)) << " %; "
      << claim.quantities[0] << " = " << formatValueSe(j.statistic, fixedDigits(1)) << " " << claim.rule.unit << ", "
      << formatNumber(100 * j.interval.level, fixedDigits(0)) << " % interval "
      << formatInterval(j.interval, fixedDigits(1)) << ": **" << nameOf(j.verdict) << "**.\n\n";
  }
}

void writeSetting(std::ostringstream& o, const SensitivityPlan& plan) {
  o << "## Setting\n\n" << (plan.settingNote.empty() ? "" : plan.settingNote + "\n\n") << "Every run:";
  for (const std::string& s : plan.setting.sets) o << " `" << s << "`";
  const auto own = [](const std::string& s) { return textCell(s.empty() ? "scene's" : s); };
  Table scenes;
  scenes.columns = {{"scene", "scene", {}}, {"seeds", "seeds", {}}, {"duration", "duration", {}}, {"average_from", "average from", {}}};
  scenes.emptyNote = "every scene's own";
  for (const auto& [stem, s] : plan.setting.scenes)
    scenes.addRow({textCell("`" + stem + "`"), own(s.seeds ? std::to_string(s.seeds) : ""), own(s.duration), own(s.averageFrom)});
  Table parameters;
  parameters.columns = {{"parameter", "parameter", {}}, {"values", "values", {}}, {"reason", "why this range", {}}};
  for (const SensitivityParameter& p : plan.parameters) {
    std::string vs;
    for (const SensitivityValue& v : p.values) vs += (vs.empty() ? "" : ", ") + (v.baseline() ? "**" + v.label + "**" : v.label);
    parameters.addRow({textCell(p.name), textCell(vs), textCell(p.reason)});
  }
  o << ".\n\n" << markdownTable(scenes) << "\n## Parameters\n\n" << markdownTable(parameters);
  o << "\nBold: the paper_common value (the baseline point).";
  if (plan.autoCross)
    o << " Crossed after the one-at-a-time pass: every pair of the " << plan.autoCross << " parameters that move the "
         "claims disagreeing at the baseline most (\"What moves each claim\")"
      << (plan.crosses.empty() ? ", chosen once that pass is complete; their points run only the figures of "
                                 "the claims that disagree at the baseline." : ", their points running only the "
                                 "figures of the claims that disagree at the baseline:");
  else if (!plan.crosses.empty())
    o << " Crossed after the one-at-a-time pass:";
  for (std::size_t i = 0; i < plan.crosses.size(); ++i)
    o << (i ? ", " : " ") << plan.crosses[i].first << " × " << plan.crosses[i].second
      << (i + 1 == plan.crosses.size() ? "." : "");
  o << "\n\n";
}

// Each confirmed claim: its statistic and verdict at the study's setting and at the confirm setting.
void writeConfirmations(std::ostringstream& o, const SensitivityPlan& plan, const std::vector<PointResult>& results,
                        const std::vector<PointResult>& confirms) {
  o << "## Confirmation at the production setting\n\n";
  if (!plan.confirm) {
    o << "The plan has no confirm: setting.\n\n";
    return;
  }
  o << "Where a claim's verdict differs from the baseline's, the point is run again at the confirm setting (";
  if (plan.confirmSets.empty()) o << "the figure scenes' own, i.e. scenes/paper_common.yaml's";
  for (std::size_t i = 0; i < plan.confirmSets.size(); ++i) o << (i ? " " : "") << "`" << plan.confirmSets[i] << "`";
  o << ") with the same seeds, run lengths and averaging windows, for that claim's figures, and the baseline for "
       "the figures of every such claim. This is the check that the fast setting decides the verdict as the production setting does.\n\n";
  if (confirms.empty()) {
    bool gridDone = true;
    for (const PointResult& r : results)
      gridDone = gridDone && (!r.point->notRun.empty() || (r.runsTotal > 0 && r.runsDone == r.runsTotal));
    o << (gridDone ? "Nothing to confirm: no verdict of a finished point differs from the baseline's.\n\n"
                   : "None run yet: confirmations start once the one-at-a-time and crossed points are finished.\n\n");
    return;
  }
  bool anyMissing = false;
  for (const PointResult& c : confirms)
    for (const auto& [id, pc] : c.claims) anyMissing = anyMissing || pc.runs == ClaimRuns::missing;
  if (anyMissing) o << "Rows whose confirm-setting verdict is missing are planned: they run once the grid is complete.\n\n";
  Table t;
  t.columns = {{"point", "point", {}},         {"claim", "claim", {}},
               {"study_setting", "study setting", {}}, {"study_verdict", "verdict", {}},
               {"confirm_setting", "confirm setting", {}}, {"confirm_verdict", "verdict", {}},
               {"same_verdict", "same verdict", {}}};
  t.emptyNote = "no claim of the plan at these points";
  for (const PointResult& c : confirms) {
    const PointResult* fast = studyPointOf(c, results);
    for (const std::string& id : plan.claims) {
      const auto it = c.claims.find(id);
      if (it == c.claims.end()) continue;
      const PointClaim f = claimAt(fast, id);
      const bool both = it->second.runs != ClaimRuns::missing && f.runs != ClaimRuns::missing;
      const bool same = it->second.sameOutcome(f);
      t.addRow({textCell(pointName(*c.point)), textCell(id), textCell(statText(f)), textCell(f.word()),
                textCell(statText(it->second)), textCell(it->second.word()), textCell(both ? (same ? "yes" : "no") : "–", both && !same)});
    }
  }
  o << markdownTable(t) << "\n";
}

void writeMissing(std::ostringstream& o, const std::vector<PointResult>& results) {
  o << "## Missing points\n\n";
  int missing = 0;
  for (const PointResult& r : results) {
    if (!r.point->notRun.empty()) o << "- " << r.point->folder << ": not run: " << r.point->notRun << "\n", ++missing;
    else if (r.runsDone < r.runsTotal)
      o << "- " << r.point->folder << ": " << r.runsDone << " of " << r.runsTotal << " runs finished\n", ++missing;
  }
  if (!missing) o << "None: every planned point has all its runs.\n";
  o << "\n";
}

}  // namespace

std::set<std::string> crossedClaims(const SensitivityPlan& plan, const std::vector<PointResult>& results) {
  const PointResult* base = baselineOf(results);
  std::set<std::string> claims;
  for (const std::string& id : plan.claims)
    if (verdictIs(claimAt(base, id), Verdict::disagrees)) claims.insert(id);
  if (claims.empty()) claims.insert(plan.claims.begin(), plan.claims.end());
  return claims;
}

std::vector<std::pair<std::string, std::string>> chooseCrosses(const SensitivityPlan& plan,
                                                               const std::vector<PointResult>& results) {
  const PointResult* base = baselineOf(results);
  if (!base || plan.autoCross < 2) return {};
  for (const PointResult& r : results)
    if (!r.point->crossed && !r.point->confirm && r.point->notRun.empty() && (r.runsTotal == 0 || r.runsDone < r.runsTotal))
      return {};
  std::map<std::string, double> score;
  for (const std::string& id : crossedClaims(plan, results))
    for (const auto& [p, z] : rankedParameters(plan, id, results)) score[p->name] = std::max(score[p->name], z);
  std::vector<const SensitivityParameter*> order;
  for (const SensitivityParameter& p : plan.parameters)
    if (score.count(p.name) && p.autoCross) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [&](const auto* a, const auto* b) { return score.at(a->name) > score.at(b->name); });
  if (order.size() > static_cast<std::size_t>(plan.autoCross)) order.resize(static_cast<std::size_t>(plan.autoCross));
  // Back into the plan's order, so that the pairs (and their folders) do not depend on the ranking's ties.
  std::vector<std::string> chosen;
  for (const SensitivityParameter& p : plan.parameters)
    if (std::find(order.begin(), order.end(), &p) != order.end()) chosen.push_back(p.name);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i < chosen.size(); ++i)
    for (std::size_t j = i + 1; j < chosen.size(); ++j) pairs.emplace_back(chosen[i], chosen[j]);
  return pairs;
}

const char* PointClaim::word() const { return runs == ClaimRuns::complete ? nameOf(verdict) : nameOf(runs); }

PointClaim claimWithoutRuns(ClaimRuns runs, const std::string& note) {
  PointClaim c;
  c.runs = runs;
  c.note = note;
  return c;
}

PointClaim pointClaimOf(Verdict verdict, const std::string& note, ClaimStatistic stat, const std::string& measured) {
  PointClaim c;
  c.verdict = verdict;
  c.note = note;
  c.stat = stat;
  c.measured = measured;
  return c;
}

PointClaim judgePointClaim(const PaperClaim& claim, const ClaimQuantities& quantities, const std::string& measured) {
  PointClaim c;
  const ClaimJudgement j = judgeClaim(claim, quantities);
  c.verdict = j.verdict;
  c.note = j.why;
  c.measured = measured;
  c.quantities = quantities;
  const stats::Quantity shown = shownStatistic(claim, quantities);
  c.stat = {std::isfinite(shown.value), shown.value, shown.se};
  c.interval = stats::confidenceInterval(shown, claim.rule.kind == RuleKind::within || claim.rule.kind == RuleKind::ratio_within
                                                    ? stats::kEquivalenceLevel
                                                    : stats::kTestLevel);
  return c;
}

PointResult evaluatePoint(SensitivityPoint& point, const SensitivityPlan& plan) {
  PointResult r;
  r.point = &point;
  if (!point.notRun.empty()) {
    for (const std::string& id : plan.claims) r.claims[id] = claimWithoutRuns(ClaimRuns::not_run, point.notRun);
    return r;
  }
  std::map<std::string, std::pair<int, int>> doneByStem;
  for (auto& [stem, s] : point.ctx.sweeps) {
    s.rows = writeAggregate(s.plan);
    for (const RunSummary& row : s.rows) {
      doneByStem[stem].first += row.completed();
      if (!row.completed()) continue;
      ++r.commits[row.commit.empty() ? "unknown" : row.commit];
      if (std::isfinite(row.runtime)) r.runSeconds += row.runtime;
    }
    doneByStem[stem].second = static_cast<int>(s.rows.size());
    r.runsDone += doneByStem[stem].first, r.runsTotal += doneByStem[stem].second;
  }
  const std::map<std::string, ClaimMeasurement> measured = measureClaims(point.ctx);
  for (const std::string& id : plan.claims) {
    const PaperClaim& claim = *plan.claimsFile.find(id);
    int done = 0, total = 0;
    for (const std::string& f : claim.figures)
      for (const std::string& stem : figureScenes(f)) done += doneByStem[stem].first, total += doneByStem[stem].second;
    if (total == 0) continue;  // the point does not run this claim's figures (a crossed point)
    if (done < total) {
      r.claims[id] = claimWithoutRuns(ClaimRuns::missing, std::to_string(done) + " of " + std::to_string(total) + " runs");
      continue;
    }
    const auto it = measured.find(id);
    r.claims[id] = judgePointClaim(claim, it == measured.end() ? ClaimQuantities{} : it->second.quantities,
                                   it == measured.end() ? "" : it->second.measured);
    if (it != measured.end()) r.claims[id].samples = it->second.samples;
    r.rules[id] = ruleText(claim);
  }
  return r;
}

std::string sensitivityReport(const SensitivityPlan& plan, const std::vector<PointResult>& all,
                              const std::string& outDir, const std::string& recordDir, const std::string& plotDir,
                              const std::string& plotLink) {
  std::ostringstream o;
  // The grid's points make the tables; the confirmations have a section of their own.
  std::vector<PointResult> results, confirms;
  for (const PointResult& r : all) (r.point->confirm ? confirms : results).push_back(r);
  int recorded = 0, finished = 0;
  std::map<std::string, int> commits;
  double runSeconds = 0;
  for (const PointResult& r : all) {
    runSeconds += r.runSeconds;
    recorded += r.fromRecord;
    finished += r.point->notRun.empty() && r.runsTotal > 0 && r.runsDone == r.runsTotal;
    for (const auto& [c, n] : r.commits) commits[c] += n;
  }
  o << "# Sensitivity of the paper's claims to what it leaves unstated\n\nGenerated by `sawtooth sensitivity` "
       "from the runs in `" << outDir << "` and the point records in `" << recordDir << "` (plan `" << plan.path
    << "`); do not edit by hand. Each point is the figure runs the claims need, at paper_common with one choice "
       "changed (or two, crossed); verdicts follow the rules of `" << plan.claimsFile.path << "` (the margins and "
       "their reasons are there), applied to each point's quantities. "
    << finished << " of " << all.size() << " points finished, " << recorded << " of them read from their "
       "records (a record keeps a finished point's quantities, so the study continues in a checkout without its "
       "run folders, and a changed rule judges them again without a rerun). The machine-readable twin of this "
       "report, with every table, is SENSITIVITY.json beside it. " << marginsNote(plan.claimsFile.path) << "\n\n" << provenanceMarkdown(currentProvenance(commits, writtenByTheStudy(recordDir, plotDir))) << "- run time of the "
       "finished runs: " << formatNumber(runSeconds / 3600, fixedDigits(2)) << " hours (each run on one thread, so about as "
       "many CPU-hours); `sawtooth sensitivity --dry-run` estimates what is still to run\n\n";
  writeHolds(o, plan, results, confirms);
  writeWhatMoves(o, plan, results);
  writeSetting(o, plan);
  fs::create_directories(plotDir);
  for (const std::string& id : plan.claims) {
    const PaperClaim& claim = *plan.claimsFile.find(id);
    o << "## Claim " << id << "\n\n\"" << claim.quote << "\" (§" << claim.section << ")\n\nRule: " << ruleText(claim)
      << ". " << claim.rule.reason << ". The statistic shown: " << statisticName(claim) << " (" << claim.statistic
      << ").\n\n";
    writeRecordedRules(o, claim, results);
    o << markdownTable(claimTable(claim, results));
    if (const SensitivityParameter* p = mostInfluential(plan, id, results)) {
      std::string xNote;
      const std::string why = plotClaim(claim, *p, results, plotDir + "/" + id + ".png", xNote);
      if (why.empty()) o << "\n![" << id << " against " << p->name << "](" << plotLink << id << ".png)\n\n"
                         << "The statistic against " << xNote << ", the parameter that moves it most.\n\n";
      else o << "\nNo plot against " << p->name << ": " << why << ".\n\n";
    } else {
      o << "\nNo plot: the baseline's statistic is not measured yet.\n\n";
    }
  }
  writeBetweenPoints(o, plan, results);
  writeConfirmations(o, plan, results, confirms);
  writeMissing(o, all);
  return o.str();
}

std::vector<std::pair<std::string, Table>> sensitivityTables(const SensitivityPlan& plan,
                                                              const std::vector<PointResult>& all) {
  std::vector<PointResult> results;
  for (const PointResult& r : all)
    if (!r.point->confirm) results.push_back(r);
  std::vector<std::pair<std::string, Table>> tables;
  for (const std::string& id : plan.claims) tables.emplace_back(id, claimTable(*plan.claimsFile.find(id), results));
  return tables;
}

nlohmann::ordered_json sensitivityJson(const SensitivityPlan& plan, const std::vector<PointResult>& results) {
  nlohmann::ordered_json j;
  j["format"] = "sawtooth sensitivity report 1";
  j["plan"] = plan.path;
  nlohmann::ordered_json claims = nlohmann::ordered_json::array();
  for (const auto& [id, table] : sensitivityTables(plan, results)) {
    const PaperClaim& c = *plan.claimsFile.find(id);
    claims.push_back({{"id", id}, {"rule", ruleText(c)}, {"reason", c.rule.reason}, {"statistic", statisticName(c)},
                      {"points", jsonTable(table)}});
  }
  j["claims"] = claims;
  nlohmann::ordered_json between = nlohmann::ordered_json::array();
  for (const BetweenPoints& b : betweenPoints(plan, results))
    between.push_back({{"id", b.claim->id}, {"rule", ruleText(*b.claim)}, {"from", b.from->point->folder},
                       {"to", b.to->point->folder}, {"q_from", jsonQuantity(b.qFrom)}, {"q_to", jsonQuantity(b.qTo)},
                       {"statistic", jsonQuantity(b.judgement.statistic)}, {"interval", jsonInterval(b.judgement.interval)},
                       {"verdict", nameOf(b.judgement.verdict)}});
  j["between_points"] = between;
  nlohmann::ordered_json confirms = nlohmann::ordered_json::array();
  for (const PointResult& r : results) {
    if (!r.point->confirm) continue;
    nlohmann::ordered_json c = {{"point", r.point->folder}};
    for (const auto& [id, pc] : r.claims) c[id] = pc.word();
    confirms.push_back(c);
  }
  j["confirmations"] = confirms;
  return j;
}

}  // namespace saw
