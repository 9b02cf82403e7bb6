#include "sim/contact_law_table.h"

namespace saw {

const char* lawKey(LawKind kind) {
  switch (kind) {
    case LawKind::Normal: return "model.normal";
    case LawKind::Damping: return "model.damping";
    case LawKind::Tangential: return "model.tangential";
    case LawKind::Wall: return "model.wall_tangential";
    case LawKind::Rolling: return "model.rolling";
  }
  return "model";
}

HistoryLayout historyLayout(const Model& m, bool friction) {
  HistoryLayout h;
  if (!friction) return h;
  const int rolling = lawRow(m.rolling).history;
  h.pairRollingOffset = lawRow(m.tangential).history;
  h.wallRollingOffset = lawRow(m.wallTangential).history;
  h.pairReals = h.pairRollingOffset + rolling;
  h.wallReals = h.wallRollingOffset + rolling;
  return h;
}

namespace {

// The words of the rows of `kind` that fit normal law n.
std::string wordsFitting(LawKind kind, int n) {
  std::string words;
  for (const LawRow& r : kLawRows)
    if (r.kind == kind && (r.normal == kAnyNormal || r.normal == n)) words += (words.empty() ? "" : " or ") + std::string(r.word);
  return words;
}

}  // namespace

LawConflict lawConflict(const Model& m) {
  const int n = static_cast<int>(m.normal);
  for (const LawRow* r : {&lawRow(m.tangential), &lawRow(m.wallTangential)})
    if (r->normal != kAnyNormal && r->normal != n)
      return {lawKey(r->kind),
              wordsFitting(r->kind, n) + " (model.normal: " + lawRow(m.normal).word + "; " + r->word + " needs " +
                  lawRow(static_cast<NormalLaw>(r->normal)).word + ")",
              r->word};
  return {};
}

std::string describeLaws(const Model& m) {
  auto part = [](const LawRow& r) {
    std::string s = r.word;
    if (r.history > 0) s += " [" + std::to_string(r.history) + " reals of history per contact]";
    return s;
  };
  std::string s = "normal " + part(lawRow(m.normal));
  if (m.normal == NormalLaw::Hertz) s += std::string(" (damping ") + lawRow(m.damping).word + ")";
  s += ", tangential " + part(lawRow(m.tangential)) + ", walls " + part(lawRow(m.wallTangential)) + ", rolling " +
       part(lawRow(m.rolling));
  return s;
}

}  // namespace saw
