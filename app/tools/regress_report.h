// The report of `sawtooth regress check` a person looks at: REPORT_DIR/report.html, one file, with its
// images in REPORT_DIR/images/<case>/ (baseline | new | difference of every snapshot, written by the
// comparison, and the curves of the compared series.csv columns, baseline and new overlaid, drawn here
// with the run plots' code). Failing cases come first, then the passing ones, each with its numbers.
// A small script in the page writes, once it has loaded, how many images loaded into
// <pre id="image-check" data-loaded="N" data-total="M"> (tests read it from a headless browser).
#pragma once

#include <string>
#include <vector>

#include "app/tools/regress_compare.h"
#include "app/tools/regress_manifest.h"

namespace saw {

struct RegressReport {
  std::string suiteName, suitePath, baselineDir;
  const RegressManifest* baseline = nullptr;
  BuildIdentity now;
  std::vector<std::string> staleNotes;  // non-empty: checked with --allow-stale
  std::vector<CaseCheck> cases;         // in suite order
};

// Draws the curves and writes outDir/report.html; returns its path. Throws IoError when it cannot be
// written; a curve that cannot be drawn is said so in the page instead.
std::string writeRegressReport(const RegressReport& r, const std::string& outDir);

// The cases' order in the report: failures first, each group in suite order.
std::vector<const CaseCheck*> reportOrder(const std::vector<CaseCheck>& cases);

}  // namespace saw
