// REPRODUCTION.md: each claim of the paper against what the figure runs measured, decided by stated
// rules on the spread over seeds; the figures, the settings, the deviations, commit, machine, run time.
#pragma once

#include <string>
#include <vector>

#include "app/studies/figures_compose.h"
#include "app/studies/figures_plan.h"

namespace saw {

struct Claim {
  std::string claim;      // the paper's statement
  std::string figure;     // "Figs. 3, 4"
  std::string measured;   // numbers with spread
  std::string verdict;    // agrees / disagrees / inconclusive
  std::string rule;       // how the verdict was decided
};

// Evaluate the claims for which the figures' runs are present.
std::vector<Claim> evaluateClaims(const FiguresContext& ctx);

// Where the report links its figures, each relative to the report's folder ("" or ending in '/'): the
// images (ctx.outDir, or the committed compact copies of ctx.docsFiguresDir) and the movies (ctx.outDir).
struct FigureLinks {
  std::string images;
  std::string movies;
};

// The whole report.
std::string reproductionReport(const FiguresContext& ctx, const std::vector<FigureOutput>& figures,
                               const std::vector<Claim>& claims, const FigureLinks& links, double totalWallSeconds);

// Three-way decision on a difference d with standard error se: "agrees" when d > 2 se in the claimed
// direction, "disagrees" when d < -2 se, "inconclusive" otherwise (and whenever fewer than 2 seeds).
std::string verdictTwoSe(double d, double se, int n);

// Least-squares slope of y on x and its standard error (NaN with fewer than 3 points).
struct Fit {
  double slope = 0, slopeErr = 0, intercept = 0;
  int n = 0;
};
Fit linearFit(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace saw
