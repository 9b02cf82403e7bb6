// docs/VALIDATION.md from the measurements of `sawtooth validate liggghts`: the matched physics, the
// agreement rule and its tolerances (fixed in validate_report.cpp before any result was seen), one table
// per measurement with mean +- SE over seeds and the verdict, the paper's laws against Mindlin, the speed
// table, what was run and what was not; plots of q(t), dx_cm(t) and the oblique rebound into plotDir.
#pragma once

#include <string>
#include <vector>

#include "app/studies/validate_impacts.h"
#include "app/studies/validate_runs.h"
#include "app/studies/validate_speed.h"

namespace saw {

struct ImpactRow {
  ImpactCase c;
  ImpactResult sawtooth, liggghts, kondic;  // kondic: Sawtooth with the paper's wall law (oblique only)
  double mu = 0;                            // the contact's dynamic friction
  double tableE = 0;                        // the contact's restitution in the scene
};

// What one run gave: a shaking run's window means, a bed run's final heights.
struct RunValues {
  std::string status = "missing";  // run.json status, "missing"
  double q = NAN, dx = NAN;        // <q>_t [%] and <dx_cm>_t [m] over [duration / 2, end]
  double yMean = NAN, top = NAN;   // bed: mean centre height, 95th percentile of the bead tops [m]
  double seconds = NAN;            // the run's own time (Sawtooth wall time, LIGGGHTS loop time)
  std::string series;              // series.csv path ("" when missing)
  std::string commit;              // the build that made the run (run.json)
  bool completed() const;
};

struct UnitResult {
  const ValidationUnit* unit = nullptr;
  RunValues sawtooth, liggghts, paper;
};

struct ValidationData {
  std::string command, scenePath, outDisplay, commit, machine, date;
  int seeds = 0;
  double duration = 0;
  bool liggghtsFound = false;
  std::vector<ImpactRow> impacts;
  std::string impactNote;               // why the LIGGGHTS impacts are missing
  std::vector<ValidationCase> cases;
  std::vector<UnitResult> units;
  std::vector<SpeedRow> speed;
  std::string speedNote, speedMeasured;
  long speedSteps = 0;
  double cellLength = 0, diameter = 0;  // [m]
};

// The tolerances of the agreement rule (validate_report.cpp says why each).
struct Tolerances {
  double restitution, tangentialPerMu, spinPerMu, q, dxPerHalfLength, bedPerD;
};
const Tolerances& validationTolerances();

// The report's Markdown; the plots are written into plotDir and linked as plotPrefix + name.
std::string validationReport(const ValidationData& d, const std::string& plotDir, const std::string& plotPrefix);

// A run's values from its folder (series.csv, run.json; bed: the final state).
RunValues sawtoothRunValues(const std::string& dir, const ValidationCase& c, double duration);
RunValues liggghtsRunValues(const std::string& exportDir, const ValidationCase& c, double duration);

}  // namespace saw
