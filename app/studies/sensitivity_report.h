// The sensitivity report (docs/SENSITIVITY.md): per claim, parameter -> value -> statistic ± SE -> verdict
// over every point of the study, one plot per claim of its statistic against the parameter that moves it
// most, which points are missing and why, and, computed from the tables, under which settings each claim
// holds. Verdicts are those of the rules of scenes/claims.yaml, applied to each point's quantities (from its
// runs, or from its record); the twin SENSITIVITY.json holds every table.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report/claims.h"
#include "app/report/table.h"
#include "app/report/verdict.h"
#include "app/scene/sensitivity_plan_reader.h"
#include "app/studies/sensitivity_points.h"

namespace saw {

// The statistic a claim's tables and plots show: its rule's first quantity (the log ratio for a ratio
// rule), with its standard error. ok = false where not measured.
struct ClaimStatistic {
  bool ok = false;
  double value = 0, se = 0;
};

// One claim at one point.
struct PointClaim {
  ClaimRuns runs = ClaimRuns::complete;    // missing / not_run: the point lacks its runs, and no verdict
  Verdict verdict = Verdict::not_measured;  // the rule's, on complete runs
  std::string note;      // why not run, or "k of n runs", or why not measured
  ClaimStatistic stat;
  std::string measured;  // what the runs measured, for people
  ClaimQuantities quantities;  // what the rule reads (the record keeps them)
  std::vector<std::pair<std::string, std::vector<double>>> samples;  // their per-seed values, where known
  stats::Interval interval;    // of stat, at the rule's level
  std::optional<Verdict> recordedVerdict;     // a record's verdict under the rule it was made with
  std::string recordedRule;

  // Complete runs whose rule decides: agrees, disagrees or inconclusive.
  bool decided() const { return runs == ClaimRuns::complete && verdict != Verdict::not_measured; }
  // The word the report writes: the verdict's, or "missing" / "not run".
  const char* word() const;
  bool sameOutcome(const PointClaim& o) const { return runs == o.runs && (runs != ClaimRuns::complete || verdict == o.verdict); }
};

// A point's claim without its runs (missing, not_run), with why.
PointClaim claimWithoutRuns(ClaimRuns runs, const std::string& note);
// A point's claim as judged elsewhere: its verdict and statistic.
PointClaim pointClaimOf(Verdict verdict, const std::string& note, ClaimStatistic stat = {}, const std::string& measured = "");

// The claim judged by its rule on its quantities (the verdict, the statistic shown and its interval).
PointClaim judgePointClaim(const PaperClaim& claim, const ClaimQuantities& quantities, const std::string& measured);

struct PointResult {
  const SensitivityPoint* point = nullptr;
  int runsDone = 0, runsTotal = 0;
  std::map<std::string, PointClaim> claims;  // by claim id
  std::map<std::string, std::string> rules;  // claim id -> rule text (ruleText of the claims file)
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

// Per claim of the plan, its table of points (what the report prints under "Claim <id>").
std::vector<std::pair<std::string, Table>> sensitivityTables(const SensitivityPlan& plan,
                                                              const std::vector<PointResult>& results);
// The twin: the claims with their rules, and every claim's table (app/report/json_table.h).
nlohmann::ordered_json sensitivityJson(const SensitivityPlan& plan, const std::vector<PointResult>& results);

}  // namespace saw
