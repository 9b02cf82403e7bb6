#include "app/studies/tradeoff_observables_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/report/json_table.h"
#include "app/report/number_format.h"
#include "app/report/table.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/scene/enum_names.h"
#include "render/plot_backend.h"

namespace saw {
namespace {

constexpr int kCellBeads = 500;  // the observable scenes' bead count, for a cost people can read

const ObservableStatistic* statisticNamed(const ObservablesPlan& plan, const std::string& name) {
  for (const ObservableScene& s : plan.scenes)
    for (const ObservableStatistic& st : s.statistics)
      if (st.name == name) return &st;
  return nullptr;
}

// "1 point", "2 points": the ladder's tolerances read as words.
std::string amount(double v, const std::string& unit) {
  return formatNumber(v, significantDigits(2)) + " " + (v == 1 && unit == "points" ? std::string("point") : unit);
}

std::string costText(double perBead) {
  return std::isfinite(perBead) ? formatNumber(perBead * kCellBeads, significantDigits(3)) + " s" : kNotMeasuredText;
}

// The settings in ascending measured cost; unmeasured ones last, in plan order.
std::vector<const NumericalSetting*> byCost(const ObservablesPlan& plan, const ObservablesResults& r) {
  std::vector<const NumericalSetting*> v;
  for (const NumericalSetting& s : plan.settings) v.push_back(&s);
  std::stable_sort(v.begin(), v.end(), [&](const NumericalSetting* a, const NumericalSetting* b) {
    const double ca = r.costOf(a->name), cb = r.costOf(b->name);
    if (std::isfinite(ca) != std::isfinite(cb)) return std::isfinite(ca);
    return std::isfinite(ca) && ca < cb;
  });
  return v;
}

std::string glanceTable(const ObservablesPlan& plan, const ObservablesResults& r) {
  Table t;
  t.columns = {{"observable", "observable"}, {"margin", "smallest difference that matters"}};
  const char* headings[4] = {"within (tightest): use", "within: use", "within: use", "within (loosest): use"};
  for (int k = 0; k < 4; ++k) t.columns.push_back({"tolerance_" + std::to_string(k + 1), headings[k]});
  for (const ObservableScene& scene : plan.scenes)
    for (const ObservableStatistic& st : scene.statistics) {
      std::vector<TableCell> row{textCell(st.label), textCell(formatNumber(st.margin, significantDigits(2)) + " " + st.unit)};
      for (std::size_t k = 0; k < 4; ++k) {
        if (k >= st.ladder.size()) {
          row.push_back(textCell(""));
          continue;
        }
        const std::string best = cheapestWithin(plan, r, st.name, st.ladder[k]);
        row.push_back(textCell(amount(st.ladder[k], st.unit) + ": " + (best.empty() ? "not shown yet" : best)));
      }
      t.addRow(std::move(row));
    }
  return markdownTable(t);
}

Table errorTable(const ObservablesPlan& plan, const ObservablesResults& r) {
  Table t;
  t.columns = {{"statistic", "observable"},
               {"setting", "setting"},
               {"n", "seeds"},
               {"value", "mean ± SE"},
               {"difference", "difference from the reference"},
               {"interval", "90 % interval"},
               {"margin", "margin"},
               {"verdict", "within the margin"}};
  for (const ObservableScene& scene : plan.scenes)
    for (const ObservableStatistic& st : scene.statistics)
      for (const NumericalSetting& s : plan.settings) {
        const StatisticResult* res = r.find(st.name, s.name);
        if (!res || res->value.n == 0) continue;  // no run yet: the list of what is still to run names it
        const NumberFormat f = significantDigits(3);
        t.addRow({textCell(st.label), textCell(s.name), numberCell(res->value.n),
                  textCell(formatValueSe(res->value, f) + " " + st.unit),
                  textCell(s.reference ? "(reference)" : formatValueSe(res->difference, withSign(f))),
                  textCell(s.reference ? "" : formatInterval(res->interval, f)),
                  textCell("±" + formatNumber(st.margin, significantDigits(2))),
                  textCell(s.reference && res->verdict == Verdict::agrees ? "reference" : nameOf(res->verdict),
                           !s.reference)});
      }
  return t;
}

std::string costTable(const ObservablesPlan& plan, const ObservablesResults& r) {
  Table t;
  t.columns = {{"setting", "setting"},
               {"label", "what it is"},
               {"runs", "runs timed"},
               {"cpu_per_sim_s_per_bead", "CPU s per simulated s per bead"},
               {"cpu_per_sim_s_500", "CPU s per simulated s, 500 beads"},
               {"relative", "cost / reference's"}};
  const double ref = r.costOf(plan.reference().name);
  for (const NumericalSetting* s : byCost(plan, r)) {
    const double c = r.costOf(s->name);
    int runs = 0;
    for (const SettingCost& sc : r.costs)
      if (sc.setting == s->name) runs = sc.runs;
    t.addRow({textCell(s->name), textCell(s->label), numberCell(runs),
              textCell(formatNumber(c, significantDigits(3))), textCell(costText(c)),
              textCell(formatNumber(c / ref, significantDigits(2)))});
  }
  return markdownTable(t);
}

std::string claimsTable(const ObservablesPlan& plan, const std::vector<SettingClaim>& claims) {
  Table t;
  t.columns = {{"claim", "claim"}};
  for (const NumericalSetting& s : plan.settings) t.columns.push_back({s.name, s.name});
  std::vector<std::string> ids;
  for (const SettingClaim& c : claims)
    if (std::find(ids.begin(), ids.end(), c.claim) == ids.end()) ids.push_back(c.claim);
  for (const std::string& id : ids) {
    std::vector<TableCell> row{textCell(id)};
    for (const NumericalSetting& s : plan.settings) {
      std::string cell = kNotMeasuredText;
      for (const SettingClaim& c : claims)
        if (c.claim == id && c.setting == s.name) {
          const ClaimJudgement& j = c.judgement;
          cell = nameOf(j.verdict);
          if (j.statistic.measured())
            cell += " (" + formatValueSe(j.statistic, significantDigits(3)) + ")";
        }
      row.push_back(textCell(cell));
    }
    t.addRow(std::move(row));
  }
  std::string rules = "\nThe rules (scenes/claims.yaml):\n\n";
  for (const std::string& id : ids)
    for (const SettingClaim& c : claims)
      if (c.claim == id) {
        rules += "- " + id + ": " + c.rule + ".\n";
        break;
      }
  return markdownTable(t) + rules;
}

// A claim's quantities from one setting's runs of the two drives, as figures_claims measures them.
ClaimQuantities driveQuantities(const std::vector<RunSummary>& h, const std::vector<RunSummary>& v) {
  const auto column = [](const std::vector<RunSummary>& rows, auto get) {
    std::vector<double> out;
    for (const RunSummary& r : rows) out.push_back(get(r));
    return out;
  };
  ClaimQuantities q;
  const auto both = [&](const std::string& name, auto get, const std::string& unit) {
    q.emplace_back(name + "_horizontal", stats::meanOf(column(h, get), unit));
    q.emplace_back(name + "_vertical", stats::meanOf(column(v, get), unit));
  };
  both("t90", [](const RunSummary& r) { return r.t90; }, "s");
  both("dx", [](const RunSummary& r) { return 1000 * r.dxMean; }, "mm");
  both("growth", [](const RunSummary& r) { return r.qMean - r.q0; }, "percentage points");
  both("q", [](const RunSummary& r) { return r.qMean; }, "%");
  const stats::Quantity d = stats::difference(stats::meanOf(column(h, [](const RunSummary& r) { return r.qMean; }), "%"),
                                              stats::meanOf(column(v, [](const RunSummary& r) { return r.qMean; }), "%"));
  q.emplace_back("q_difference", stats::Quantity{d.value, d.se, d.n, "percentage points", d.dof});
  return q;
}

}  // namespace

std::vector<SettingClaim> judgeClaimsPerSetting(const ObservablesPlan& plan,
                                                const std::vector<std::vector<SettingRuns>>& runs,
                                                const ClaimsFile& claims) {
  std::size_t h = plan.scenes.size(), v = plan.scenes.size();
  for (std::size_t s = 0; s < plan.scenes.size(); ++s) {
    if (plan.scenes[s].name == "horizontal") h = s;
    if (plan.scenes[s].name == "vertical") v = s;
  }
  std::vector<SettingClaim> out;
  if (h >= runs.size() || v >= runs.size()) return out;
  for (const char* id : {"saturation", "dx_sign", "growth_same", "horizontal_above_vertical"}) {
    const PaperClaim* claim = claims.find(id);
    if (!claim) continue;
    for (std::size_t k = 0; k < plan.settings.size() && k < runs[h].size() && k < runs[v].size(); ++k)
      out.push_back({id, plan.settings[k].name, judgeClaim(*claim, driveQuantities(runs[h][k].rows, runs[v][k].rows)),
                     ruleText(*claim)});
  }
  return out;
}

SettingStanding standingOf(const ObservablesResults& r, const std::string& setting, const std::vector<std::string>& basis) {
  SettingStanding st;
  for (const std::string& statistic : basis) {
    const StatisticResult* res = r.find(statistic, setting);
    const Verdict v = res ? res->verdict : Verdict::not_measured;
    if (v == Verdict::disagrees) st.disagrees.push_back(statistic);
    if (v == Verdict::inconclusive) st.inconclusive.push_back(statistic);
    if (v == Verdict::not_measured) st.unmeasured.push_back(statistic);
  }
  return st;
}

ObservablesRecommendation recommendSetting(const ObservablesPlan& plan, const ObservablesResults& r) {
  ObservablesRecommendation rec;
  for (const StatisticResult& res : r.statistics)
    if (res.setting == plan.reference().name && res.verdict != Verdict::not_measured) rec.basis.push_back(res.statistic);
  if (rec.basis.empty()) return rec;
  for (const NumericalSetting* s : byCost(plan, r)) {
    if (!std::isfinite(r.costOf(s->name))) continue;
    const SettingStanding st = standingOf(r, s->name, rec.basis);
    if (!st.unmeasured.empty() || !st.disagrees.empty()) continue;
    if (st.inconclusive.empty()) {
      rec.setting = s->name;
      break;  // by cost: nothing cheaper is shown within every margin
    }
    if (rec.unrefuted.empty()) {
      rec.unrefuted = s->name;
      rec.inconclusive = st.inconclusive;
    }
  }
  return rec;
}

std::string observablesMarkdown(const ObservablesPlan& plan, const ObservablesResults& r,
                                const std::vector<SettingClaim>& claims, const ObservablesReportInfo& info) {
  std::string o = "## Speed against accuracy on the paper's observables\n\n";
  o += provenanceMarkdown(info.provenance);
  o += "- regenerate: `" + info.command + "`\n";
  o += "- runs: " + std::to_string(r.runsDone) + " of the " + std::to_string(r.runsPlanned) +
       " the plan holds are recorded";
  if (r.stale) o += " (" + std::to_string(r.stale) + " records of another scene are not counted)";
  o += info.missing.empty() ? ".\n" : "; still to run: " + [&] {
    std::string m;
    for (const std::string& s : info.missing) m += (m.empty() ? "" : "; ") + s;
    return m;
  }() + ".\n";
  if (!info.plotLink.empty())
    o += "\n![Error on the observables against cost, per setting](" + info.plotLink + ")\n";
  o += "\n### In one glance\n\n";
  o += "The cheapest measured setting whose difference from the real-moduli reference lies, with 90 % "
       "confidence, within the tolerance (two one-sided tests on the seeds' means). \"not shown yet\": no "
       "measured setting but the reference can be shown to lie within it with the seeds recorded so far.\n\n";
  o += glanceTable(plan, r);
  const ObservablesRecommendation rec = recommendSetting(plan, r);
  const auto list = [](const std::vector<std::string>& v) {
    std::string o;
    for (const std::string& x : v) o += (o.empty() ? "" : ", ") + x;
    return o;
  };
  o += "\n### Recommendation\n\n";
  if (rec.setting.empty()) {
    o += "None yet: the reference is not measured on any observable with two seeds or more.\n";
  } else {
    o += "Over the observables the reference is measured on (" + list(rec.basis) + "):\n\n";
    o += "- **" + rec.setting + "** is the cheapest setting shown within every margin" +
         (rec.setting == plan.reference().name ? " (the reference itself: no cheaper setting is)" : "") + ".\n";
    if (!rec.unrefuted.empty())
      o += "- **" + rec.unrefuted + "** is the cheapest setting shown outside none; the seeds cannot place it "
           "within the margin on " + list(rec.inconclusive) + ".\n";
    const SettingStanding d = standingOf(r, info.defaultSetting, rec.basis);
    o += "- The figure scenes run **" + info.defaultSetting + "**";
    if (info.defaultSetting == rec.setting) o += ", the setting this study recommends.\n";
    else if (!d.disagrees.empty())
      o += ", which differs from the reference by more than the margin on " + list(d.disagrees) +
           (d.inconclusive.empty() ? "" : " and is not placed on " + list(d.inconclusive)) + ".\n";
    else if (!d.inconclusive.empty())
      o += ", which the seeds cannot place within the margin on " + list(d.inconclusive) + ".\n";
    else o += ".\n";
  }
  o += "\n### Setup\n\n";
  o += "- Scenes (`scenes/tradeoff/`, 500 beads, 3 seeds each):\n";
  for (const ObservableScene& s : plan.scenes) o += "  - `" + s.name + "`: " + s.description + ".\n";
  o += "- Settings (each about 20 steps per shortest collision at the 1.71 m/s impact speed, so they differ "
       "in stiffness and integrator, not in resolution):\n";
  for (const NumericalSetting& s : plan.settings) o += "  - `" + s.name + "`: " + s.label + ".\n";
  for (const ObservableScene& s : plan.scenes)
    if (!s.settingsLeftOut.empty())
      o += "- Not run on `" + s.name + "`: " + list(s.settingsLeftOut) + ". " + s.leftOutReason +
           ". These settings are therefore never the recommendation, which needs every observable.\n";
  o += "- Planar against slab: every scene of the plan has the front and back plates' friction, which the "
       "planar model leaves out, so no scene allows the planar model; the collision-level study below compares "
       "the two.\n";
  o += "- Margins (the smallest difference that matters), fixed in " + info.marginsCommit +
       ", before any record of this study was read:\n";
  // One line per kind of observable (the drives share their margins).
  std::vector<ObservableField> listed;
  for (const ObservableScene& scene : plan.scenes)
    for (const ObservableStatistic& st : scene.statistics) {
      if (std::find(listed.begin(), listed.end(), st.field) != listed.end()) continue;
      listed.push_back(st.field);
      o += "  - " + st.label.substr(0, st.label.find(',')) + ": ±" + formatNumber(st.margin, significantDigits(2)) +
           " " + st.unit + ", " + st.marginReason + ".\n";
    }
  o += "- Verdict of a difference: agrees when its 90 % interval lies inside ±margin, disagrees when it lies "
       "wholly outside, inconclusive when it straddles a bound. With 3 seeds a side the interval's half-width "
       "is about 1.7 times the seed-to-seed standard deviation, so a margin below that spread cannot be shown "
       "to hold.\n";
  std::vector<std::string> partial;  // scenes not every setting runs, left out of the costs
  for (const ObservableScene& s : plan.scenes)
    if (!s.settingsLeftOut.empty()) partial.push_back("`" + s.name + "`");
  o += "- Cost: each run's own CPU time (run.json `cpu_time_s`, settling included) over its beads and simulated "
       "seconds, the median over the setting's runs of the scenes every setting runs" +
       (partial.empty() ? std::string() : " (not " + list(partial) + ", so that every median has one mix of scenes)") +
       "; one thread per run, two runs side by side on the machine above.\n";
  o += "\n### Cost\n\n" + costTable(plan, r);
  o += "\n### The claims at each setting\n\n";
  o += "The claims that read Figs. 2-4's two drives, judged by the rules of scenes/claims.yaml on each "
       "setting's runs (statistic ± SE in brackets). These runs (30 s and 40 s, averaged from 15 s and 25 s) "
       "measure the plateau, as REPRODUCTION.md's do, but they are this study's own runs, not its.\n\n";
  o += claimsTable(plan, claims);
  o += "\n### The error of every observable\n\nEvery setting with runs; the difference is the setting's mean "
       "minus the reference's (Welch), its interval the 90 % Student-t interval of the two one-sided tests.\n\n" +
       markdownTable(errorTable(plan, r));
  return o;
}

std::string observablesCsv(const ObservablesPlan& plan, const ObservablesResults& r) {
  return csvTable(errorTable(plan, r));
}

nlohmann::ordered_json observablesEvidence(const ObservablesPlan& plan, const ObservablesResults& r,
                                           const ReportProvenance& provenance) {
  nlohmann::ordered_json j;
  j["format"] = "sawtooth-tradeoff-evidence-1";
  j["provenance"] = provenanceJson(provenance);
  j["reference"] = plan.reference().name;
  nlohmann::ordered_json settings = nlohmann::ordered_json::array();
  for (const NumericalSetting& s : plan.settings)
    settings.push_back({{"name", s.name}, {"label", s.label}, {"sets", s.sets},
                        {"cpu_per_sim_s_per_bead", jsonNumberOrNull(r.costOf(s.name))}});
  j["settings"] = settings;
  nlohmann::ordered_json statistics = nlohmann::ordered_json::array();
  for (const ObservableScene& scene : plan.scenes)
    for (const ObservableStatistic& st : scene.statistics) {
      nlohmann::ordered_json results = nlohmann::ordered_json::array();
      for (const NumericalSetting& s : plan.settings)
        if (const StatisticResult* res = r.find(st.name, s.name))
          results.push_back({{"setting", s.name}, {"value", jsonQuantity(res->value)},
                             {"difference", jsonQuantity(res->difference)}, {"verdict", nameOf(res->verdict)}});
      statistics.push_back({{"name", st.name}, {"scene", scene.name}, {"label", st.label}, {"unit", st.unit},
                            {"margin", st.margin}, {"results", results}});
    }
  j["statistics"] = statistics;
  return j;
}

void observablesParetoPlot(const ObservablesPlan& plan, const ObservablesResults& r, const std::string& path) {
  PlotCurve verlet, gear, ref, margin;
  verlet.label = "verlet";
  gear.label = "gear5";
  ref.label = "reference (real moduli)";
  margin.label = "the margin (smallest difference that matters)";
  verlet.markers = gear.markers = ref.markers = true;
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo;
  std::vector<std::pair<double, double>> points;  // (cost, error) per plotted setting
  for (const NumericalSetting& s : plan.settings) {
    const double cost = r.costOf(s.name);
    if (!std::isfinite(cost)) continue;
    double worst = s.reference ? 0 : -1, bar = 0;
    for (const StatisticResult& res : r.statistics) {
      // A difference without an SE yet (one seed of either) still places the point; it has no bar.
      if (res.setting != s.name || s.reference || !std::isfinite(res.difference.value)) continue;
      const ObservableStatistic* st = statisticNamed(plan, res.statistic);
      const double e = std::fabs(res.difference.value) / st->margin;
      if (e > worst) {
        worst = e;
        bar = res.interval.finite() ? (res.interval.hi - res.interval.lo) / 2 / st->margin : 0;
      }
    }
    if (worst < 0) continue;
    points.push_back({cost, worst});
    PlotCurve& c = s.reference ? ref : s.sets[0] == "solver.integrator=gear5" ? gear : verlet;
    const double x = std::log10(cost * kCellBeads);
    // A NaN after each point keeps a markers-only curve from joining its points.
    c.x.insert(c.x.end(), {x, x});
    c.y.insert(c.y.end(), {worst, kNotANumber});
    c.yErr.insert(c.yErr.end(), {bar, 0});
    xlo = std::min(xlo, x);
    xhi = std::max(xhi, x);
  }
  if (!(xlo <= xhi)) throw std::runtime_error("cannot plot " + path + ": no setting is measured");
  // The Pareto front: the settings no other setting beats in both cost and error, by cost.
  PlotCurve front;
  front.label = "Pareto front";
  std::sort(points.begin(), points.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [cost, error] : points)
    if (error < best) {
      best = error;
      front.x.push_back(std::log10(cost * kCellBeads));
      front.y.push_back(error);
    }
  const double pad = 0.05 * std::max(xhi - xlo, 0.5);
  margin.x = {xlo - pad, xhi + pad};
  margin.y = {1, 1};
  PlotSpec spec;
  spec.title = "Error on the paper's observables against cost";
  spec.xLabel = "log₁₀ cost [CPU s per simulated s, 500 beads]";
  spec.yLabel = "worst observable's |difference| / margin";
  spec.zeroLine = true;
  for (PlotCurve* c : {&verlet, &gear, &ref, &front, &margin})
    if (!c->x.empty()) {
      if (c->yErr.size() != c->y.size()) c->yErr.clear();
      spec.curves.push_back(*c);
    }
  PlotBackend::draw(spec, path);
}

void replaceObservablesSection(const std::string& docPath, const std::string& section) {
  const std::string begin = "<!-- observables:begin -->", end = "<!-- observables:end -->";
  const std::string text = readFileOrEmpty(docPath);
  const std::size_t b = text.find(begin), e = text.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw std::runtime_error(docPath + ": no \"" + begin + "\" ... \"" + end + "\" markers to write the study between");
  writeFileAtomic(docPath, text.substr(0, b + begin.size()) + "\n" + section + "\n" + text.substr(e));
}

}  // namespace saw
