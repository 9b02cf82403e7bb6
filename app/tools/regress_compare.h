// Comparing one case's new run with its baseline: every baseline snapshot with the metric of
// `sawtooth compare` (render/image_compare.h: the score, how many pixels differ and where), every
// series.csv column the case lists against its tolerance (the largest absolute deviation and the time
// it occurs), every field column the case lists (fields/<file>: the largest absolute deviation over the
// grid's nodes and the node's x, y), and the final state hash (identical / differs). The images the report shows (baseline,
// new, difference) are written into an image folder as the comparison goes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/tools/regress_manifest.h"
#include "app/tools/regress_run.h"
#include "app/tools/regress_suite.h"
#include "render/image_compare.h"

namespace saw {

struct ImageCheck {
  std::string name;                 // snapshot_0.100.png
  std::string problem;              // "missing in the new run", "sizes differ": a failure with no score
  CompareResult result;
  std::int64_t limit = 0;           // bad pixels allowed
  bool pass = false;
  std::string baselinePng, newPng, diffPng;  // in the image folder; empty when not there
};

struct ColumnCheck {
  std::string column;
  double tolerance = 0;
  double maxDeviation = 0;  // largest |new - baseline| over the rows both have; +inf where one is NaN
  double atTime = 0;        // the baseline's t of that row [s]
  std::string problem;      // "missing in the new run", row counts that differ
  bool pass = false;
};

struct FieldCheck {
  std::string file, column;   // fields_mean.csv, vx
  double tolerance = 0;
  double maxDeviation = 0;    // largest |new - baseline| over the nodes; +inf where one is NaN
  double atX = 0, atY = 0;    // the node of that deviation, container frame [m]
  std::string problem;        // "missing in the new run", grids that differ
  bool pass = false;
  std::string label() const { return file + " " + column; }
};

struct CaseCheck {
  std::string name, scene;
  int exitCode = 0;  // of the new run
  std::vector<ImageCheck> images;
  std::vector<ColumnCheck> columns;
  std::vector<FieldCheck> fields;
  std::string baselineStateHash, newStateHash, baselineSceneHash, newSceneHash;
  bool stateHashMustMatch = false;
  std::string baselineSeries, newSeries;  // the two series.csv files
  double wallSeconds = 0;

  bool stateHashMatches() const { return !newStateHash.empty() && baselineStateHash == newStateHash; }
  bool pass() const;
  // "FAIL gate: snapshot_0.100.png: 312 bad pixels in x 100..140, y 50..90 (limit 8); ..." or
  // "ok   gate: 2 images match, 3 columns within tolerance, 2 field columns within tolerance, state hash
  // identical" (the field part only where the case compares fields).
  std::string summaryLine() const;
};

// baseDir: the baseline's folder of this case; imageDir receives baseline_*, new_*, diff_* PNGs.
CaseCheck compareCase(const RegressCase& c, const ManifestCase& base, const std::string& baseDir, const CaseRun& now,
                      const std::string& imageDir);

}  // namespace saw
