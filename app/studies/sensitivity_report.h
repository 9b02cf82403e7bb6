// The sensitivity report (docs/SENSITIVITY.md): per claim, parameter -> value -> statistic ± SE -> verdict
// over every point of the study, one plot per claim of its statistic against the parameter that moves it
// most, which points are missing and why, and, computed from the tables, under which settings each claim
// holds. Verdicts are those of the reproduction report's rules (evaluateClaims on each point's runs);
// the statistic is read from the claim's measured text, where those rules put it.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/studies/figures_report.h"
#include "app/studies/sensitivity_plan.h"
#include "app/studies/sensitivity_points.h"

namespace saw {

// A number and its standard error as a claim's measured text states it after label: "X ± Y (SE)" or
// "X ± S (std, n = N)" (SE = S/√N). ok = false when the label or the number is missing.
struct ClaimStatistic {
  bool ok = false;
  double value = 0, se = 0;
};
ClaimStatistic parseClaimStatistic(const std::string& measured, const std::string& label);

// One claim at one point.
struct PointClaim {
  std::string verdict;   // agrees / disagrees / inconclusive, or "not run" / "missing"
  std::string note;      // why not run, or "k of n runs"
  ClaimStatistic stat;
  std::string measured;  // the rule's measurement (Claim::measured), where the claim was evaluated
};

struct PointResult {
  const SensitivityPoint* point = nullptr;
  int runsDone = 0, runsTotal = 0;
  std::map<std::string, PointClaim> claims;  // by claim id
  std::map<std::string, std::string> rules;  // claim id -> rule text (from the claims evaluated)
  std::map<std::string, int> commits;        // the commits that made its runs, with their run counts
  double runSeconds = 0;                     // the finished runs' own wall times (one thread each) [s]
  bool fromRecord = false;                   // read from its point record, not from run folders
};

// Aggregate a planned point's runs (aggregate.csv per sweep) and evaluate its claims; a claim whose
// sweeps are not all finished is "missing".
PointResult evaluatePoint(SensitivityPoint& point, const SensitivityPlan& plan);

// The claims the crosses are for: those that disagree at the baseline (all claims when none does or the
// baseline is not measured). A crossed point runs their figures only.
std::set<std::string> crossedClaims(const SensitivityPlan& plan, const std::vector<PointResult>& results);

// The crossed pairs of plan.autoCross, from the one-at-a-time results: every pair of the autoCross
// parameters with the largest effect on the claims that disagree at the baseline (each parameter's
// largest change over its values and those claims, in SE units; all claims when none disagrees), in the
// plan's order. Empty while the baseline or a one-at-a-time point that can run is unfinished.
std::vector<std::pair<std::string, std::string>> chooseCrosses(const SensitivityPlan& plan,
                                                               const std::vector<PointResult>& results);

// The report; plots are written into plotDir and linked as plotLink/<claim>.png. outDir and recordDir
// are the study folder and the point records' folder as the report names them.
std::string sensitivityReport(const SensitivityPlan& plan, const std::vector<PointResult>& results,
                              const std::string& outDir, const std::string& recordDir, const std::string& plotDir,
                              const std::string& plotLink);

}  // namespace saw
