#include "app/tools/phase_classes.h"

#include <algorithm>
#include <cmath>

#include "app/report/statistics.h"

namespace saw {
namespace {

// Both parts hold: agrees only when both agree, disagrees as soon as one lies wholly short.
Verdict both(Verdict a, Verdict b) {
  if (a == Verdict::disagrees || b == Verdict::disagrees) return Verdict::disagrees;
  if (a == Verdict::not_measured || b == Verdict::not_measured) return Verdict::not_measured;
  if (a == Verdict::agrees && b == Verdict::agrees) return Verdict::agrees;
  return Verdict::inconclusive;
}

double meanOrNaN(const std::vector<double>& v) { return stats::summarize(v).mean; }

}  // namespace

PhaseVerdicts classifyCell(const PhaseCell& cell) {
  PhaseVerdicts v;
  const stats::Quantity q = stats::meanOf(cell.q, "%");
  stats::Quantity dx = stats::meanOf(cell.dxMm, "mm");
  const stats::Quantity dy = stats::meanOf(cell.dyMm, "mm");
  v.seeds = std::min({q.n, dx.n, dy.n});
  // |Δx_cm| on the side of its mean: a mean below zero is tested as its mirror image.
  if (dx.value < 0) dx.value = -dx.value;
  v.separates = both(stats::superiority(q, kSeparatesQ), stats::superiority(dx, kSeparatesDxMm));
  v.layered = stats::superiority(dy, kLayeredDyMm);
  return v;
}

std::string phaseStateText(const PhaseCell& cell, const PhaseVerdicts& v) {
  const auto state = [](bool separates, bool layered) -> std::string {
    if (separates && layered) return "separates and layered";
    if (separates) return "separates";
    if (layered) return "layered";
    return "neither";
  };
  if (v.seeds == 0) return "(no run)";
  if (v.separates == Verdict::not_measured || v.layered == Verdict::not_measured) {
    // One seed: no interval; the state the values alone give, marked as such.
    const double q = meanOrNaN(cell.q), dx = meanOrNaN(cell.dxMm), dy = meanOrNaN(cell.dyMm);
    return "one seed: " + state(q >= kSeparatesQ && std::fabs(dx) >= kSeparatesDxMm, dy >= kLayeredDyMm);
  }
  if (v.separates == Verdict::inconclusive || v.layered == Verdict::inconclusive) {
    std::string open;
    if (v.separates == Verdict::inconclusive) open = "separates?";
    if (v.layered == Verdict::inconclusive) open += std::string(open.empty() ? "" : " ") + "layered?";
    const std::string known = v.separates == Verdict::agrees   ? " (separates)"
                              : v.layered == Verdict::agrees    ? " (layered)"
                                                                : "";
    return "undecided: " + open + known;
  }
  return state(v.separates == Verdict::agrees, v.layered == Verdict::agrees);
}

}  // namespace saw
