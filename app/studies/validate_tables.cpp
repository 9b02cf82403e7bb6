#include "app/studies/validate_tables.h"

#include <cmath>

#include "app/report/json_table.h"
#include "app/report/number_format.h"

namespace saw {
namespace {

const NumberFormat kTwo = fixedDigits(2), kThree = fixedDigits(3), kFour = fixedDigits(4), kOne = fixedDigits(1);

// "46.4 ± 0.2 (3)" over seeds, "0.718" for one deterministic value.
std::string valueText(const stats::Quantity& q, NumberFormat f) {
  if (q.n == 0 || !std::isfinite(q.value)) return kNotMeasuredText;
  if (q.se == 0 && q.dof == 0) return formatNumber(q.value, f);
  if (q.n == 1) return formatNumber(q.value, f) + " (1 seed)";
  return formatValueSe(q, f) + " (" + std::to_string(q.n) + ")";
}

// The cells every comparison ends with: difference, interval, margin, standing, verdict.
std::vector<TableCell> judgedCells(const Comparison& c, NumberFormat f, bool interval) {
  std::vector<TableCell> cells = {textCell(formatNumber(c.difference.value, withSign(f)))};
  if (interval) cells.push_back(textCell(formatInterval(c.interval, f)));
  cells.push_back(textCell(formatNumber(c.margin, f)));
  cells.push_back(textCell(c.standing == Standing::counted ? "" : standingWord(c.standing)));
  cells.push_back(textCell(verdictWord(c), true));
  return cells;
}

std::vector<TableColumn> judgedColumns(const std::string& prefix, bool interval) {
  std::vector<TableColumn> cols = {{prefix + "difference", "difference"}};
  if (interval) cols.push_back({prefix + "interval", "90 % interval"});
  cols.push_back({prefix + "margin", "margin"});
  cols.push_back({prefix + "standing", "not counted"});
  cols.push_back({prefix + "verdict", "verdict"});
  return cols;
}

// The rule these comparisons were judged by before the margins: |d| <= 2 SE_d + tol, tol the size of a
// difference the codes were known to have; inconclusive without an SE. Its verdict beside the new one,
// where they differ, with what changed it.
void ruleChange(ValidationTables& t, const std::string& item, const Comparison& c, double oldTol, NumberFormat f) {
  if (!std::isfinite(oldTol) || c.verdict == Verdict::not_measured) return;  // nothing to judge yet
  const double d = c.difference.value, bound = 2 * c.difference.se + oldTol;
  const std::string old = !std::isfinite(d) || !std::isfinite(bound) ? "inconclusive"
                          : std::abs(d) <= bound                     ? "agrees"
                                                                     : "differs";
  std::string why;
  if (c.standing == Standing::identity) why = "an identity check: not counted as an agreement";
  else if (c.standing == Standing::margin_above_signal) why = "the margin is not below the signal: not counted";
  else if (old == "agrees" && c.verdict != Verdict::agrees)
    why = c.margin < oldTol ? "the margin is smaller than the old tolerance"
                            : "the 90 % interval must lie inside the margin, not d within 2 SE + tol";
  else if (old != "agrees" && c.verdict == Verdict::agrees) why = "the margin is wider than the old tolerance";
  if (why.empty()) return;
  t.ruleChanges.addRow({textCell(item), textCell(formatNumber(bound, f)), textCell(old), textCell(formatNumber(c.margin, f)),
                        textCell(verdictWord(c)), textCell(why)});
}

void note(ValidationTables& t, const std::string& section, const std::string& item, const std::string& rule,
          const Comparison& c, double oldTol = kNotANumber, NumberFormat f = fixedDigits(3)) {
  t.tally.add(c);
  ruleChange(t, item, c, oldTol, f);
  t.comparisons.push_back({{"section", section}, {"case", item}, {"rule", rule},
                           {"sawtooth", jsonQuantity(c.sawtooth)}, {"liggghts", jsonQuantity(c.liggghts)},
                           {"difference", jsonQuantity(c.difference)}, {"interval", jsonInterval(c.interval)},
                           {"margin", jsonNumberOrNull(c.margin)}, {"signal", jsonNumberOrNull(c.signal)},
                           {"standing", standingWord(c.standing)}, {"verdict", verdictWord(c)}});
}

Table rulesTable() {
  Table t;
  t.columns = {{"observable", "observable"}, {"margin", "margin"}, {"kind", "kind"}, {"reason", "the smallest difference that matters"}};
  for (const ObservableRule& r : validationRules())
    t.addRow({textCell(r.quantity), textCell(r.margin), textCell(r.identity ? "identity check" : "equivalence"),
              textCell(r.reason)});
  return t;
}

void impactTables(const ValidationData& d, ValidationTables& t) {
  const ValidationMargins& m = validationMargins();
  t.restitution.columns = {{"pair", "pair"}, {"table_e", "table e", kFour}, {"sawtooth", "Sawtooth", kFour},
                           {"liggghts", "LIGGGHTS", kFour}};
  for (const TableColumn& c : judgedColumns("", false)) t.restitution.columns.push_back(c);
  t.restitution.emptyNote = "(no impacts)";
  t.oblique.columns = {{"incidence_deg", "incidence θ [°]", significantDigits(3)},
                       {"rebound", "rebound: Sawtooth / LIGGGHTS / Kondic"},
                       {"vt_sawtooth", "v_t'/v_n: Sawtooth", kThree}, {"vt_liggghts", "LIGGGHTS", kThree}};
  for (const TableColumn& c : judgedColumns("vt_", false)) t.oblique.columns.push_back(c);
  t.oblique.columns.push_back({"spin_sawtooth", "Rω'/v_n: Sawtooth", kThree});
  t.oblique.columns.push_back({"spin_liggghts", "LIGGGHTS", kThree});
  for (const TableColumn& c : judgedColumns("spin_", false)) t.oblique.columns.push_back(c);
  t.oblique.emptyNote = "(no impacts)";
  t.ruleChanges.columns = {{"comparison", "comparison"}, {"old_bound", "old bound (2 SE + tol)"}, {"old_verdict", "old verdict"},
                           {"margin", "margin"}, {"verdict", "verdict"}, {"why", "what changed it"}};
  t.ruleChanges.emptyNote = "(no verdict changes)";
  double eWall = 0.7;  // the oblique species' head-on restitution on the wall (Sawtooth)
  for (const ImpactRow& row : d.impacts)
    if (row.c.angleDeg == 0 && row.c.b < 0 && !d.impacts.empty() && row.c.a == d.impacts.back().c.a &&
        std::isfinite(row.sawtooth.restitution))
      eWall = row.sawtooth.restitution;
  for (const ImpactRow& row : d.impacts) {
    if (row.c.angleDeg == 0) {
      const Comparison c = identityCheck(row.sawtooth.restitution, row.liggghts.restitution, m.restitutionIdentity, "1");
      note(t, "restitution", row.c.label, "restitution", c, 0.005, significantDigits(2));
      std::vector<TableCell> cells = {textCell(row.c.label), numberCell(row.tableE), numberCell(row.sawtooth.restitution),
                                      numberCell(row.liggghts.restitution)};
      // Significant digits: an identity's difference is far below the values' fourth decimal.
      for (TableCell& cell : judgedCells(c, significantDigits(2), false)) cells.push_back(cell);
      t.restitution.addRow(cells);
      continue;
    }
    // 5 % of the mean magnitude of the two codes' values.
    auto relative = [&](double a, double b) { return m.impactRelative * 0.5 * (std::abs(a) + std::abs(b)); };
    const Comparison vt = compareExact(row.sawtooth.tangential, row.liggghts.tangential,
                                       relative(row.sawtooth.tangential, row.liggghts.tangential), "v_n");
    const Comparison sp = compareExact(row.sawtooth.spin, row.liggghts.spin, relative(row.sawtooth.spin, row.liggghts.spin), "v_n");
    // The old tolerances: 0.1 μ (1 + e) and 0.25 μ (1 + e), e the bead's head-on restitution on the wall.
    const double impulse = row.mu * (1 + eWall);
    note(t, "oblique", row.c.label + ": v_t'/v_n", "tangential", vt, 0.1 * impulse);
    note(t, "oblique", row.c.label + ": Rω'/v_n", "spin", sp, 0.25 * impulse);
    std::vector<TableCell> cells = {numberCell(row.c.angleDeg),
                                    textCell(formatNumber(row.sawtooth.reboundDeg, kOne) + "° / " +
                                             formatNumber(row.liggghts.reboundDeg, kOne) + "° / " +
                                             formatNumber(row.kondic.reboundDeg, kOne) + "°"),
                                    numberCell(row.sawtooth.tangential), numberCell(row.liggghts.tangential)};
    for (TableCell& cell : judgedCells(vt, kThree, false)) cells.push_back(cell);
    cells.push_back(numberCell(row.sawtooth.spin));
    cells.push_back(numberCell(row.liggghts.spin));
    for (TableCell& cell : judgedCells(sp, kThree, false)) cells.push_back(cell);
    t.oblique.addRow(cells);
  }
}

void rollingTable(const ValidationData& d, ValidationTables& t) {
  const ValidationMargins& m = validationMargins();
  const RollingRow& r = d.rolling;
  const NumberFormat um{NumberFormat::Style::significant, 4, false};
  t.rolling.columns = {{"observable", "observable"}, {"analytic", "analytic [µm]", um}, {"sawtooth", "Sawtooth [µm]", um},
                       {"liggghts", "LIGGGHTS [µm]", um}, {"cdt", "Sawtooth, cdt [µm]", um}};
  for (const TableColumn& c : judgedColumns("", false)) t.rolling.columns.push_back(c);
  if (!std::isfinite(r.sawtooth.stopDistance) && !std::isfinite(r.liggghts.stopDistance)) {
    t.rolling.emptyNote = "(not measured)";
    return;
  }
  const double um1 = 1e6;
  const Comparison stop = identityCheck(um1 * r.sawtooth.stopDistance, um1 * r.liggghts.stopDistance,
                                        m.rollingStopRelative * um1 * r.analyticStop, "µm");
  const Comparison rock = compareExact(um1 * r.sawtooth.rockBack, um1 * r.liggghts.rockBack,
                                       m.rockBackRelative * 0.5 * um1 * (r.sawtooth.rockBack + r.liggghts.rockBack), "µm");
  note(t, "rolling", "stop distance", "rolling_stop", stop);
  note(t, "rolling", "rock-back", "rock_back", rock);
  std::vector<TableCell> a = {textCell("distance rolled to the stop"), numberCell(um1 * r.analyticStop),
                              numberCell(um1 * r.sawtooth.stopDistance), numberCell(um1 * r.liggghts.stopDistance),
                              numberCell(um1 * r.cdt.stopDistance)};
  for (TableCell& cell : judgedCells(stop, um, false)) a.push_back(cell);
  t.rolling.addRow(a);
  std::vector<TableCell> b = {textCell("rock-back within 10 ms of the stop"), numberCell(kNotANumber),
                              numberCell(um1 * r.sawtooth.rockBack), numberCell(um1 * r.liggghts.rockBack),
                              numberCell(um1 * r.cdt.rockBack)};
  for (TableCell& cell : judgedCells(rock, um, false)) b.push_back(cell);
  t.rolling.addRow(b);
}

// The spreads of one observable of one case; a row, and a note when they differ.
void spreadRow(ValidationTables& t, const std::string& label, const std::string& observable,
               const std::vector<double>& s, const std::vector<double>& l) {
  const SpreadComparison c = compareSpreads(s, l);
  t.spreads.addRow({textCell(label), textCell(observable), numberCell(c.sdSawtooth), numberCell(c.sdLiggghts),
                    textCell(formatNumber(c.ratio, kOne)), textCell(formatNumber(c.ratioLimit, kOne)),
                    textCell(!c.measured ? "not measured" : c.differ ? "differ" : "not distinguishable", c.differ)});
  if (c.differ)
    t.spreadNotes.push_back(label + ": " + observable + " (SD " + formatNumber(c.sdLiggghts, kTwo) + " in LIGGGHTS against " +
                            formatNumber(c.sdSawtooth, kTwo) + " in Sawtooth)");
}

}  // namespace

std::vector<double> seedValues(const ValidationData& d, const ValidationCase& c, double RunValues::*field,
                               RunValues UnitResult::*code) {
  std::vector<double> v;
  for (const UnitResult& u : d.units)
    if (u.unit->vcase->name == c.name && (u.*code).completed()) v.push_back((u.*code).*field);
  return v;
}

namespace {

std::vector<double> scaledBy(std::vector<double> v, double k) {
  for (double& x : v) x *= k;
  return v;
}

void seedTables(const ValidationData& d, ValidationTables& t) {
  const ValidationMargins& m = validationMargins();
  t.bed.columns = {{"height", "height [mm]"}, {"sawtooth", "Sawtooth"}, {"liggghts", "LIGGGHTS"}};
  for (const TableColumn& c : judgedColumns("", true)) t.bed.columns.push_back(c);
  t.shaking.columns = {{"case", "case"}, {"observable", "observable"}, {"sawtooth", "Sawtooth"}, {"liggghts", "LIGGGHTS"}};
  for (const TableColumn& c : judgedColumns("", true)) t.shaking.columns.push_back(c);
  t.spreads.columns = {{"case", "case"}, {"observable", "observable"}, {"sd_sawtooth", "SD Sawtooth", kTwo},
                       {"sd_liggghts", "SD LIGGGHTS", kTwo}, {"ratio", "ratio L/S"}, {"limit", "F-test limit (either way)"},
                       {"spreads", "spreads"}};
  t.paperLaws.columns = {{"case", "case"}, {"observable", "observable"}, {"mindlin", "Mindlin"}, {"paper", "paper's laws"},
                         {"change", "change"}, {"interval", "95 % interval"}, {"beyond", "beyond the seeds?"}};
  struct Obs {
    const char* rule;
    const char* label;
    double RunValues::*field;
    double scale, margin;
    NumberFormat f;
    double oldTol;
    const char* unit;
  };
  // The old tolerances: bed 0.1 d, q 5 points, Δx_cm 5 % of L/2.
  const double bedMm = m.bedPerD * d.diameter * 1e3;
  const Obs bed[] = {{"bed", "mean centre height", &RunValues::yMean, 1e3, bedMm, kTwo, bedMm, "mm"},
                     {"bed", "95th percentile of the bead tops", &RunValues::top, 1e3, bedMm, kTwo, bedMm, "mm"}};
  const Obs shake[] = {{"q", "⟨q⟩_t [%]", &RunValues::q, 1, m.qPoints, kOne, 5.0, "%"},
                       {"dx", "⟨Δx_cm⟩_t [cm]", &RunValues::dx, 100, m.dxMetres * 100, kTwo, 0.05 * d.cellLength / 2 * 100, "cm"}};
  for (const ValidationCase& c : d.cases)
    for (const Obs& o : c.bed ? std::vector<Obs>(std::begin(bed), std::end(bed)) : std::vector<Obs>(std::begin(shake), std::end(shake))) {
      const std::vector<double> s = scaledBy(seedValues(d, c, o.field, &UnitResult::sawtooth), o.scale);
      const std::vector<double> l = scaledBy(seedValues(d, c, o.field, &UnitResult::liggghts), o.scale);
      const Comparison cmp = compareSeeds(s, l, o.margin, o.unit);
      note(t, c.bed ? "bed" : "shaking", c.label + ": " + o.label, o.rule, cmp, o.oldTol, o.f);
      std::vector<TableCell> cells;
      if (!c.bed) cells.push_back(textCell(c.label));
      cells.push_back(textCell(o.label));
      cells.push_back(textCell(valueText(cmp.sawtooth, o.f)));
      cells.push_back(textCell(valueText(cmp.liggghts, o.f)));
      for (TableCell& cell : judgedCells(cmp, o.f, true)) cells.push_back(cell);
      (c.bed ? t.bed : t.shaking).addRow(cells);
      spreadRow(t, c.label, o.label, s, l);
      if (c.bed) continue;
      const std::vector<double> p = scaledBy(seedValues(d, c, o.field, &UnitResult::paper), o.scale);
      const LawChange ch = lawChange(p, s, o.unit);
      const char* beyond = ch.beyond == Verdict::agrees ? "yes" : ch.beyond == Verdict::disagrees ? "no" : "not measured";
      t.paperLaws.addRow({textCell(c.label), textCell(o.label), textCell(valueText(cmp.sawtooth, o.f)),
                          textCell(valueText(stats::meanOf(p, o.unit), o.f)),
                          textCell(formatNumber(ch.change.value, withSign(o.f))), textCell(formatInterval(ch.interval, o.f)),
                          textCell(beyond, true)});
    }
}

}  // namespace

ValidationTables validationTables(const ValidationData& d) {
  ValidationTables t;
  t.rules = rulesTable();
  impactTables(d, t);
  rollingTable(d, t);
  seedTables(d, t);
  return t;
}

}  // namespace saw
