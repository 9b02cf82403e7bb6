// The report of the observable trade-off study (`sawtooth tradeoff observables`): the Markdown section
// that leads docs/TRADEOFF.md (the Pareto plot, the one-glance table, the error of every observable at
// every setting, the costs, the claims' verdicts at each setting, the recommendation), its CSV twin, the
// Pareto plot, and the evidence file that `sawtooth check --tolerance` recommends from.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report/claims.h"
#include "app/report/report_provenance.h"
#include "app/studies/tradeoff_observables.h"

namespace saw {

// One claim of the paper judged on one setting's runs of the two drives.
struct SettingClaim {
  std::string claim, setting;
  ClaimJudgement judgement;
};

// The claims that read Figs. 2-4's two drives (saturation, dx_sign, growth_same,
// horizontal_above_vertical), judged at every setting by the claims file's rules.
std::vector<SettingClaim> judgeClaimsPerSetting(const ObservablesPlan& plan,
                                                const std::vector<std::vector<SettingRuns>>& runs,
                                                const ClaimsFile& claims);

// The cheapest setting whose every measured statistic agrees with the reference within its margin, or,
// when none does, the cheapest none of whose statistics disagrees; empty when nothing is measured.
struct ObservablesRecommendation {
  std::string setting;
  bool allAgree = false;  // false: chosen because nothing disagrees (the seeds cannot show agreement)
  std::string why;        // one sentence
};
ObservablesRecommendation recommendSetting(const ObservablesPlan& plan, const ObservablesResults& r);

struct ObservablesReportInfo {
  ReportProvenance provenance;
  std::string command;               // how to regenerate
  std::string plotLink;              // the Pareto plot's path relative to the report; empty: none
  std::string defaultSetting;        // the figure scenes' setting (a plan name)
  std::vector<std::string> missing;  // "vertical at gear_real: 0 of 3 runs", one per incomplete ensemble
  std::string marginsCommit;         // the commit that fixed the plan's margins
};

std::string observablesMarkdown(const ObservablesPlan& plan, const ObservablesResults& r,
                                const std::vector<SettingClaim>& claims, const ObservablesReportInfo& info);
std::string observablesCsv(const ObservablesPlan& plan, const ObservablesResults& r);

// The file `check --tolerance` reads (format sawtooth-tradeoff-evidence-1): every setting with its
// overrides and cost, every statistic with its margin and each setting's difference (value, SE, dof).
nlohmann::ordered_json observablesEvidence(const ObservablesPlan& plan, const ObservablesResults& r,
                                           const ReportProvenance& provenance);

// Error against cost: per setting, the largest |difference| / margin over its measured statistics, with
// that statistic's 90 % half-width as the error bar; the margin at 1. Throws when nothing is measured.
void observablesParetoPlot(const ObservablesPlan& plan, const ObservablesResults& r, const std::string& path);

// Replace the text between the markers "<!-- observables:begin -->" and "<!-- observables:end -->" of a
// document by `section` (atomically); throws std::runtime_error when the file lacks them.
void replaceObservablesSection(const std::string& docPath, const std::string& section);

}  // namespace saw
