// The statistics every study's verdicts rest on, computed once and before any report is written (the
// shape of google/benchmark's statistics.cc): mean, standard deviation, standard error and median of the
// per-seed values, Student-t confidence intervals for few seeds, Welch's difference of two means, the
// least-squares slope with its standard error, and the interval tests of docs/CLAIMS.md (superiority,
// bounded superiority, equivalence by two one-sided tests). No I/O, no YAML.
//
// NaN policy (one for the whole layer): a value that is not finite is not a measurement. Samples drop
// such values (n counts the finite ones); a Quantity with a non-finite value or standard error, or with
// no degrees of freedom, is not measured, its interval is NaN on both ends and every test on it gives
// Verdict::not_measured. Reports spell NaN one way (app/report/number_format.h).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "app/report/verdict.h"

namespace saw {

// The value of a quantity that was not measured.
inline constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();

// Its own namespace: saw::Quantity is the scene reader's kind of physical quantity (app/scene/units.h).
namespace stats {

// A measured value with its standard error, the number of values it rests on and its unit. dof: the
// degrees of freedom of its t interval (n - 1 for a mean, m - 2 for a slope over m points,
// Welch-Satterthwaite for a difference); 0: none (a single value).
struct Quantity {
  double value = kNotANumber;
  double se = kNotANumber;
  int n = 0;
  std::string unit;
  double dof = 0;
  bool measured() const;
};

// Mean, standard deviation (n - 1 in the denominator), standard error and median of a sample's finite
// values. A sample of one has SD and SE NaN; an empty one NaN everywhere.
struct SampleSummary {
  int n = 0;
  double mean = kNotANumber, sd = kNotANumber, se = kNotANumber, median = kNotANumber;
};
SampleSummary summarize(const std::vector<double>& values);
double median(std::vector<double> values);

// The mean of the sample as a Quantity (dof n - 1).
Quantity meanOf(const std::vector<double>& values, const std::string& unit);

// Welch: a - b with SE = sqrt(SE_a² + SE_b²) and Welch-Satterthwaite degrees of freedom.
Quantity difference(const Quantity& a, const Quantity& b);
// a scaled by a constant (its SE and unit with it): a slope times the range it spans.
Quantity scaled(const Quantity& a, double factor, const std::string& unit);
// ln(a / b) of two positive means, SE by the delta method, sqrt((SE_a/a)² + (SE_b/b)²), Welch-Satterthwaite
// degrees of freedom on those relative errors. A ratio claim is tested on this logarithm.
Quantity logRatio(const Quantity& a, const Quantity& b);

// Least-squares line y = intercept + slope x through the finite pairs; slope's SE is
// sqrt(Σr² / (m - 2) / Σ(x - x̄)²) with m - 2 degrees of freedom. Fewer than 3 points or no spread in x:
// not measured.
struct LineFit {
  Quantity slope;
  double intercept = kNotANumber;
};
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y, const std::string& slopeUnit);

// The two-sided quantile t_{p, dof} of Student's t (Boost.Math), e.g. p = 0.975: 12.71 at dof 1, 4.30 at 2.
double studentT(double p, double dof);

// A two-sided confidence interval at `level` (0.95: 95 %): value ± t_{(1 + level)/2, dof} SE.
struct Interval {
  double lo = kNotANumber, hi = kNotANumber;
  double level = 0;
  bool finite() const;
};
Interval confidenceInterval(const Quantity& q, double level);

// The region of values the claim allows, (lo, hi); either end may be infinite.
struct Region {
  double lo, hi;
};

// The one decision rule: agrees when the interval lies inside the region, disagrees when it lies wholly
// outside it, inconclusive when it straddles a bound; not_measured without a finite interval.
Verdict verdictOf(const Interval& ci, const Region& region);

// Superiority: is q above `bound`? The 95 % interval against (bound, ∞).
Verdict superiority(const Quantity& q, double bound);
// Bounded superiority ("slightly higher"): the 95 % interval against (lo, hi).
Verdict boundedSuperiority(const Quantity& q, double lo, double hi);
// Upper bound ("within seconds"): the 95 % interval against (-∞, bound).
Verdict belowBound(const Quantity& q, double bound);
// Equivalence by two one-sided tests at alpha = 0.05: the 90 % interval against (-margin, margin).
Verdict equivalence(const Quantity& q, double margin);

// The confidence levels the tests above use.
inline constexpr double kTestLevel = 0.95;
inline constexpr double kEquivalenceLevel = 0.90;

}  // namespace stats
}  // namespace saw
