// The paper's claims as data (scenes/claims.yaml, read by app/scene/claims_reader): each claim's id, the
// paper's words with their section, the figures and scenes that measure it, the statistic, and a rule
// with its practical margin and the margin's reason. A study measures a claim's quantities (per-seed
// values reduced by app/report/statistics); judgeClaim applies the rule. No YAML, no I/O.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/report/statistics.h"

namespace saw {

// How a rule reads its quantities (docs/CLAIMS.md has the wording of each).
enum class RuleKind {
  between,         // each quantity's 95 % interval inside (lo, hi): "slightly higher" is (0, max)
  below,           // each quantity's 95 % interval below hi: "within a few seconds"
  within,          // each quantity equivalent to 0 within ±margin (90 % interval, two one-sided tests)
  ratio_within,    // quantities[0] / quantities[1] within a factor `margin` (90 % interval of the log ratio)
  opposite_signs,  // the 95 % intervals of the two quantities exclude 0, on opposite sides
};

struct ClaimRule {
  RuleKind kind = RuleKind::between;
  double lo = 0, hi = 0;   // between: (lo, hi); below: hi
  double margin = 0;       // within: ±margin; ratio_within: the factor (> 1)
  std::string unit;        // the unit of lo, hi and margin ("percentage points", "s", "share of the rate")
  std::string reason;      // why this margin: the claim's words read as a number
};

// The verdict a claim had under the rules the reports used before this claims file (the rules that were
// written in code), and that rule in words: the report says which rule changed a verdict.
struct EarlierVerdict {
  Verdict verdict = Verdict::not_measured;
  std::string rule;
};

struct PaperClaim {
  std::string id;                      // "horizontal_above_vertical"
  std::string quote;                   // the paper's words
  std::string section;                 // "3.1"
  std::vector<std::string> figures;    // fig2 ... fig8: the figure runs the claim reads; empty: none
  std::vector<std::string> scenes;     // scene stems (scenes/<stem>.yaml) or study points that measure it
  std::string statistic;               // what is measured, per seed, and how it is reduced
  std::vector<std::string> quantities; // the names of the quantities the rule reads, in order
  ClaimRule rule;
  std::optional<EarlierVerdict> earlier;  // absent: the earlier rules did not test the claim
  int line = 0;                        // of the claim in its file
};

struct ClaimsFile {
  std::string path;
  std::string earlierReport;           // the report whose verdicts the claims' `earlier` entries hold
  std::vector<PaperClaim> claims;      // in the file's order (the paper's)
  const PaperClaim* find(const std::string& id) const;
  std::vector<std::string> ids() const;
};

// A claim's measured quantities, by the names its entry lists (a missing name: not measured).
using ClaimQuantities = std::vector<std::pair<std::string, stats::Quantity>>;

// The rule applied: the verdict, and the interval and region of the statistic that decided it (the
// first quantity, or the log ratio, or the quantity whose verdict is the claim's).
struct ClaimJudgement {
  Verdict verdict = Verdict::not_measured;
  stats::Quantity statistic;
  stats::Interval interval;
  stats::Region region{kNotANumber, kNotANumber};
  std::string why;  // for not_measured: which quantity is missing
};
ClaimJudgement judgeClaim(const PaperClaim& claim, const ClaimQuantities& measured);

// The rule in one line, with its margin: "95 % interval of d inside (0, 10) percentage points".
std::string ruleText(const PaperClaim& claim);

}  // namespace saw
