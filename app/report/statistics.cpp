#include "app/report/statistics.h"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/students_t.hpp>

namespace saw::stats {
namespace {

std::vector<double> finiteValues(const std::vector<double>& values) {
  std::vector<double> out;
  for (double v : values)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}

// Welch-Satterthwaite degrees of freedom of a sum of two variances u = SE_a², v = SE_b².
double welchDof(double u, double dofA, double v, double dofB) {
  if (!(dofA > 0) || !(dofB > 0)) return 0;
  const double den = u * u / dofA + v * v / dofB;
  if (!(den > 0)) return std::min(dofA, dofB);  // both exact: no spread to weigh
  return (u + v) * (u + v) / den;
}

}  // namespace

bool Quantity::measured() const { return std::isfinite(value) && std::isfinite(se) && se >= 0 && dof > 0; }

bool Interval::finite() const { return std::isfinite(lo) && std::isfinite(hi); }

double median(std::vector<double> values) {
  values = finiteValues(values);
  if (values.empty()) return kNotANumber;
  std::sort(values.begin(), values.end());
  const std::size_t m = values.size() / 2;
  return values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

SampleSummary summarize(const std::vector<double>& values) {
  const std::vector<double> v = finiteValues(values);
  SampleSummary s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  s.median = median(v);
  if (s.n < 2) return s;
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  s.se = s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

Quantity meanOf(const std::vector<double>& values, const std::string& unit) {
  const SampleSummary s = summarize(values);
  Quantity q;
  q.value = s.mean;
  q.se = s.se;
  q.n = s.n;
  q.unit = unit;
  q.dof = s.n > 1 ? s.n - 1 : 0;
  return q;
}

Quantity difference(const Quantity& a, const Quantity& b) {
  Quantity d;
  d.value = a.value - b.value;
  d.se = std::hypot(a.se, b.se);
  d.n = a.n + b.n;
  d.unit = a.unit;
  d.dof = welchDof(a.se * a.se, a.dof, b.se * b.se, b.dof);
  return d;
}

Quantity scaled(const Quantity& a, double factor, const std::string& unit) {
  Quantity q = a;
  q.value = a.value * factor;
  q.se = a.se * std::fabs(factor);
  q.unit = unit;
  return q;
}

Quantity logRatio(const Quantity& a, const Quantity& b) {
  Quantity r;
  r.unit = "ln ratio";
  r.n = a.n + b.n;
  if (!(a.value > 0) || !(b.value > 0)) return r;  // a ratio of non-positive means has no logarithm
  const double u = a.se / a.value, v = b.se / b.value;
  r.value = std::log(a.value / b.value);
  r.se = std::hypot(u, v);
  r.dof = welchDof(u * u, a.dof, v * v, b.dof);
  return r;
}

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y, const std::string& slopeUnit) {
  LineFit f;
  f.slope.unit = slopeUnit;
  std::vector<std::pair<double, double>> p;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) p.emplace_back(x[i], y[i]);
  const int m = static_cast<int>(p.size());
  f.slope.n = m;
  if (m < 3) return f;
  double mx = 0, my = 0;
  for (auto [a, b] : p) mx += a, my += b;
  mx /= m, my /= m;
  double sxx = 0, sxy = 0;
  for (auto [a, b] : p) sxx += (a - mx) * (a - mx), sxy += (a - mx) * (b - my);
  if (!(sxx > 0)) return f;
  f.slope.value = sxy / sxx;
  f.intercept = my - f.slope.value * mx;
  double rss = 0;
  for (auto [a, b] : p) rss += std::pow(b - f.intercept - f.slope.value * a, 2);
  f.slope.se = std::sqrt(rss / (m - 2) / sxx);
  f.slope.dof = m - 2;
  return f;
}

double studentT(double p, double dof) {
  if (!(dof > 0) || !(p > 0 && p < 1)) return kNotANumber;
  return boost::math::quantile(boost::math::students_t(dof), p);
}

Interval confidenceInterval(const Quantity& q, double level) {
  Interval ci;
  ci.level = level;
  if (!q.measured()) return ci;
  const double half = studentT(0.5 * (1 + level), q.dof) * q.se;
  ci.lo = q.value - half;
  ci.hi = q.value + half;
  return ci;
}

Verdict verdictOf(const Interval& ci, const Region& r) {
  if (!ci.finite() || std::isnan(r.lo) || std::isnan(r.hi)) return Verdict::not_measured;
  if (ci.lo >= r.lo && ci.hi <= r.hi) return Verdict::agrees;
  if (ci.hi <= r.lo || ci.lo >= r.hi) return Verdict::disagrees;
  return Verdict::inconclusive;
}

Verdict superiority(const Quantity& q, double bound) {
  return verdictOf(confidenceInterval(q, kTestLevel), {bound, INFINITY});
}

Verdict boundedSuperiority(const Quantity& q, double lo, double hi) {
  return verdictOf(confidenceInterval(q, kTestLevel), {lo, hi});
}

Verdict belowBound(const Quantity& q, double bound) {
  return verdictOf(confidenceInterval(q, kTestLevel), {-INFINITY, bound});
}

Verdict equivalence(const Quantity& q, double margin) {
  return verdictOf(confidenceInterval(q, kEquivalenceLevel), {-margin, margin});
}

}  // namespace saw::stats
