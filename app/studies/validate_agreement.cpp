#include "app/studies/validate_agreement.h"

#include <cmath>

#include "app/studies/sweep_aggregate.h"

namespace saw {

Estimate estimateOf(const std::vector<double>& values) {
  const Spread s = spreadOf(values);
  Estimate e;
  e.n = s.n;
  e.mean = s.n > 0 ? s.mean : NAN;
  e.se = s.n >= 2 ? s.stdErr : NAN;
  return e;
}

Estimate exactValue(double v) {
  Estimate e;
  e.mean = v;
  e.se = 0;
  e.n = std::isfinite(v) ? 1 : 0;
  e.deterministic = true;
  return e;
}

Agreement agreementOf(const Estimate& a, const Estimate& b, double tolerance) {
  Agreement g;
  g.difference = a.mean - b.mean;
  g.seDifference = std::sqrt(a.se * a.se + b.se * b.se);
  g.tolerance = tolerance;
  g.bound = 2 * g.seDifference + tolerance;
  const bool measured = a.n > 0 && b.n > 0 && std::isfinite(g.difference);
  if (!measured || !std::isfinite(g.bound)) g.verdict = "inconclusive";
  else g.verdict = std::abs(g.difference) <= g.bound ? "agrees" : "differs";
  return g;
}

}  // namespace saw
