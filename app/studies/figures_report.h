// REPRODUCTION.md and its twin REPRODUCTION.json: each claim of scenes/claims.yaml against what the
// figure runs measured, decided by its rule (app/report/claims.h); the figures, the settings, the
// deviations, and the provenance block (commits of the runs, machine, date, load). The claims and the
// settings are Tables (app/report/table.h), written as Markdown here and as JSON in the twin.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report/json_table.h"
#include "app/report/report_provenance.h"
#include "app/report/table.h"
#include "app/studies/figures_claims.h"
#include "app/studies/figures_compose.h"
#include "app/studies/figures_plan.h"

namespace saw {

// Where the report links its figures, each relative to the report's folder ("" or ending in '/'): the
// images (ctx.outDir, or the committed compact copies of ctx.docsFiguresDir) and the movies (ctx.outDir).
struct FigureLinks {
  std::string images;
  std::string movies;
};

// The provenance block of this report (its own outputs are not a change of the tree).
ReportProvenance reportProvenance(const FiguresContext& ctx);

// One row per claim: the claim and the paper's words, section and figures, what was measured, the
// statistic, its interval, the verdict, the rule with its margin and reason.
Table claimsTable(const std::vector<ClaimResult>& claims);

// One row per claim measured over an early window (sweep.early_window): that window, what was measured,
// the statistic, interval and verdict under the claim's rule, and the verdict of the main window.
Table earlyWindowsTable(const std::vector<ClaimResult>& claims);

// One row per claim: its verdict under the earlier rules (the claims file's `earlier` entry), under its
// rule, and what changed it (unchanged, a claim not tested before, or the margin of the rule).
Table ruleChangesTable(const std::vector<ClaimResult>& claims);

// The whole report; claimsPath: the claims file as the report names it; earlierReport: the report whose
// verdicts the claims' `earlier` entries hold ("": no such section).
std::string reproductionReport(const FiguresContext& ctx, const std::vector<FigureOutput>& figures,
                               const std::vector<ClaimResult>& claims, const FigureLinks& links,
                               const ReportProvenance& provenance, const std::string& claimsPath,
                               const std::string& earlierReport, double totalWallSeconds);

// The twin: every claim with its verdict, rule, statistic, interval, quantities and per-seed values;
// the earlier rules' verdicts (rule_changes); the settings table; the provenance block.
nlohmann::ordered_json reproductionJson(const FiguresContext& ctx, const std::vector<ClaimResult>& claims,
                                        const ReportProvenance& provenance, const std::string& earlierReport);

}  // namespace saw
