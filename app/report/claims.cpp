#include "app/report/claims.h"

#include <cmath>

#include "app/report/number_format.h"

namespace saw {
namespace {

// The verdict of one interval test on one quantity, with what it was decided on.
ClaimJudgement intervalTest(const stats::Quantity& q, double level, stats::Region region) {
  ClaimJudgement j;
  j.statistic = q;
  j.interval = stats::confidenceInterval(q, level);
  j.region = region;
  j.verdict = stats::verdictOf(j.interval, region);
  return j;
}

// Every quantity tested alike: disagrees when one disagrees, agrees when all agree, else inconclusive;
// the judgement shown is the quantity that decided.
ClaimJudgement eachQuantity(const std::vector<stats::Quantity>& qs, double level, stats::Region region) {
  ClaimJudgement worst;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const ClaimJudgement j = intervalTest(qs[i], level, region);
    const auto rank = [](Verdict v) { return v == Verdict::disagrees ? 2 : v == Verdict::inconclusive ? 1 : 0; };
    if (i == 0 || rank(j.verdict) > rank(worst.verdict)) worst = j;
  }
  return worst;
}

// +1 / -1 when the 95 % interval excludes 0 above / below, 0 when it holds 0.
int signOf(const stats::Interval& ci) { return ci.lo > 0 ? 1 : ci.hi < 0 ? -1 : 0; }

std::string names(const PaperClaim& c, const char* joiner) {
  std::string s;
  for (std::size_t i = 0; i < c.quantities.size(); ++i)
    s += (i == 0 ? "" : i + 1 == c.quantities.size() ? joiner : ", ") + c.quantities[i];
  return s;
}

std::string number(double v) { return formatNumber(v, significantDigits(3)); }

}  // namespace

const PaperClaim* ClaimsFile::find(const std::string& id) const {
  for (const PaperClaim& c : claims)
    if (c.id == id) return &c;
  return nullptr;
}

std::vector<std::string> ClaimsFile::ids() const {
  std::vector<std::string> out;
  for (const PaperClaim& c : claims) out.push_back(c.id);
  return out;
}

ClaimJudgement judgeClaim(const PaperClaim& claim, const ClaimQuantities& measured) {
  std::vector<stats::Quantity> qs;
  for (const std::string& name : claim.quantities) {
    const stats::Quantity* found = nullptr;
    for (const auto& [n, q] : measured)
      if (n == name) found = &q;
    if (!found || !found->measured()) {
      ClaimJudgement j;
      j.why = found ? name + " rests on fewer than two values" : name + " is not measured";
      if (found) j.statistic = *found;
      return j;
    }
    qs.push_back(*found);
  }
  const ClaimRule& r = claim.rule;
  switch (r.kind) {
    case RuleKind::between: return eachQuantity(qs, stats::kTestLevel, {r.lo, r.hi});
    case RuleKind::below: return eachQuantity(qs, stats::kTestLevel, {-INFINITY, r.hi});
    case RuleKind::within: return eachQuantity(qs, stats::kEquivalenceLevel, {-r.margin, r.margin});
    case RuleKind::ratio_within: {
      const double band = std::log(r.margin);
      return intervalTest(stats::logRatio(qs[0], qs[1]), stats::kEquivalenceLevel, {-band, band});
    }
    case RuleKind::opposite_signs: {
      ClaimJudgement j = intervalTest(qs[0], stats::kTestLevel, {kNotANumber, kNotANumber});
      const int a = signOf(j.interval), b = signOf(stats::confidenceInterval(qs[1], stats::kTestLevel));
      j.verdict = a == 0 || b == 0 ? Verdict::inconclusive : a != b ? Verdict::agrees : Verdict::disagrees;
      return j;
    }
  }
  return {};
}

std::string ruleText(const PaperClaim& c) {
  const ClaimRule& r = c.rule;
  const std::string unit = r.unit.empty() ? "" : " " + r.unit;
  switch (r.kind) {
    case RuleKind::between:
      return "95 % interval of " + names(c, " and of ") + " inside (" + number(r.lo) + ", " + number(r.hi) + ")" + unit;
    case RuleKind::below: return "95 % interval of " + names(c, " and of ") + " below " + number(r.hi) + unit;
    case RuleKind::within:
      return "90 % interval of " + names(c, " and of ") + " inside ±" + number(r.margin) + unit +
             " (two one-sided tests at 5 %)";
    case RuleKind::ratio_within:
      return "90 % interval of " + c.quantities.at(0) + " / " + c.quantities.at(1) + " inside (1/" + number(r.margin) +
             ", " + number(r.margin) + "), tested on its logarithm";
    case RuleKind::opposite_signs:
      return "95 % intervals of " + names(c, " and of ") + " exclude 0 on opposite sides (disagrees: on the same side)";
  }
  return "";
}

}  // namespace saw
