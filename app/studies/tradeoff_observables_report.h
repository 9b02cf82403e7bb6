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
  std::string rule;  // ruleText of the claim
};

// The claims that read Figs. 2-4's two drives (saturation, dx_sign, growth_same,
// horizontal_above_vertical), judged at every setting by the claims file's rules.
std::vector<SettingClaim> judgeClaimsPerSetting(const ObservablesPlan& plan,
                                                const std::vector<std::vector<SettingRuns>>& runs,
                                                const ClaimsFile& claims);

// What the study recommends, over the observables the reference is measured on (the basis; a setting is
// a candidate once it is measured on all of them, so that none is chosen for lack of evidence):
// `setting`, the cheapest one shown within every margin (the reference qualifies, so there is one as
// soon as the reference is measured), and `unrefuted`, the cheapest one shown outside none (some of its
// differences inconclusive), when it is cheaper.
struct ObservablesRecommendation {
  std::string setting;
  std::string unrefuted;                 // empty: none cheaper than `setting`
  std::vector<std::string> inconclusive; // unrefuted's statistics that the seeds cannot place
  std::vector<std::string> basis;
};
ObservablesRecommendation recommendSetting(const ObservablesPlan& plan, const ObservablesResults& r);

// One setting's standing on the basis: the statistics on which it disagrees and those it leaves open.
struct SettingStanding {
  std::vector<std::string> disagrees, inconclusive, unmeasured;
};
SettingStanding standingOf(const ObservablesResults& r, const std::string& setting, const std::vector<std::string>& basis);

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
