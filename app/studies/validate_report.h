// docs/VALIDATION.md and its twin docs/VALIDATION.json from the measurements of `sawtooth validate
// liggghts`: the matched physics, the rules (app/studies/validate_rules.h) with each margin's reason, the
// comparison tables (app/studies/validate_tables.h), the seed-to-seed spreads, the paper's laws against
// Mindlin, the speed table, what was run and what was not; plots of q(t), dx_cm(t) and the oblique rebound
// into plotDir.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report/report_provenance.h"
#include "app/studies/validate_impacts.h"
#include "app/studies/validate_rolling.h"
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
  RollingRow rolling;                   // the epsd2 case
  std::string rollingNote;              // why its LIGGGHTS side is missing
  std::vector<ValidationCase> cases;
  std::vector<UnitResult> units;
  std::vector<SpeedRow> speed;
  std::string speedNote, speedMeasured;
  long speedSteps = 0;
  double cellLength = 0, diameter = 0;  // [m]
  ReportProvenance provenance;
  bool fromRecords = false;             // the values come from the committed records, not from runs
};

struct ValidationTables;

// The report's Markdown; the plots are written into plotDir (unless d.fromRecords) and linked as
// plotPrefix + name where they exist.
std::string validationReport(const ValidationData& d, const ValidationTables& tables, const std::string& plotDir,
                             const std::string& plotPrefix);
// Its machine-readable twin (docs/VALIDATION.json): the summary, the rules and every table and comparison.
nlohmann::ordered_json validationJson(const ValidationData& d, const ValidationTables& tables);

// A run's values from its folder (series.csv, run.json; bed: the final state).
RunValues sawtoothRunValues(const std::string& dir, const ValidationCase& c, double duration);
RunValues liggghtsRunValues(const std::string& exportDir, const ValidationCase& c, double duration);

}  // namespace saw
