// `sawtooth regress record SUITE.yaml --baseline DIR` and
// `sawtooth regress check SUITE.yaml --baseline DIR [--out REPORT_DIR] [--allow-stale]`: visual and
// numerical regression suites (app/tools/regress_suite.h). record runs every case and stores its
// snapshots, series.csv and a manifest (app/tools/regress_manifest.h) in DIR; check reruns them, compares
// (app/tools/regress_compare.h), prints one line per case and writes REPORT_DIR/report.html.
// Exit codes: 0 every case within tolerance (record: recorded), 1 a case regressed, 2 bad input (the
// suite, a scene, the command line, a missing or foreign baseline), 5 the baseline is stale (recorded
// by another compiler, other flags or another thread count: re-record it, or check with
// --allow-stale); record returns a failed run's own code (3: numerical abort) and records nothing.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runRegressCommand(const std::vector<std::string>& args);

}  // namespace saw
