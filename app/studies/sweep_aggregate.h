// The aggregate of a sweep, read only from the run folders (so it works on folders that a cluster
// produced): per run <q>_t over [average_from, end], the final q, dx_cm and q_exit, the wall time and
// the status; and the per-parameter mean and spread over seeds that the figures and the report use.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "app/studies/sweep_spec.h"

namespace saw {

struct RunSummary {
  std::vector<std::string> axisValues;
  std::uint64_t seed = 0;
  std::string folder;
  double qMean = 0, qFinal = 0, dxFinal = 0, qExitFinal = 0;  // NaN where unavailable; dx in m
  double dxMean = 0;             // dx_cm averaged over the same window [m]
  double t90 = 0;                // saturation time: the 0.5 s running mean of q first 90 % of the way
                                 // from q(0) to q_mean (figures_claims.h growthOf) [s]; NaN if never
  double runtime = 0;            // wall_time_s of run.json; NaN without one
  double cpuSeconds = 0;         // the run's CPU time (RunRecord::cpuSeconds); NaN where unknown
  double q0 = 0;                 // q near t = 0, the mean over t <= 0.2 s (growthOf); NaN where unknown
  std::vector<double> bedMeans;  // each of aggregatedBedColumns() averaged over the window; NaN if absent
  std::string commit;            // the commit of the program that made the run (run.json), or empty
  double tEnd = 0;               // last series time [s]
  std::string status;            // run.json status (RunStatus's word), "missing" (no series.csv), "incomplete"
                                 // (no run.json), "unreadable" (a series.csv that cannot be read),
                                 // "other_scene" (run.json of another scene hash than the plan's)
  // Its run.json says completed (and, where the plan's hash was checked, of this scene).
  bool completed() const;
};

// The series.csv columns of the bed's state (docs/OBSERVABLES.md: dy_cm, q_signed, lacey_m, ...) that
// aggregate.csv carries as <column>_mean, each averaged over [average_from, end] like q_mean.
const std::vector<std::string>& aggregatedBedColumns();

// Mean over rows with averageFrom <= t <= averageTo of a column, ignoring NaN; NaN when no row qualifies.
// The bounds are inclusive (1e-9 s slack): [4 s, 8 s] of a longer run averages the rows an 8 s run
// averages from 4 s.
double windowMean(const std::vector<double>& t, const std::vector<double>& y, double averageFrom,
                  double averageTo = std::numeric_limits<double>::infinity());

RunSummary summarizeRun(const std::string& dir, double averageFrom);

// One summary per expanded run, in expansion order. expectedHashes (one per run, or empty: unchecked):
// a run whose run.json carries another scene hash is "other_scene" (the scene changed since it ran).
// A run that did not complete keeps its means (of a truncated series) only with includeIncomplete;
// otherwise they are NaN, so that no mean of an unfinished run passes for a result.
std::vector<RunSummary> aggregateSweep(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                       const std::string& sweepDir,
                                       const std::vector<std::string>& expectedHashes = {},
                                       bool includeIncomplete = false);

// "DIR/folder (interrupted at t = 0.12 s)", one per run that did not complete, for a message.
std::vector<std::string> describeUnfinished(const std::vector<RunSummary>& rows, const std::string& sweepDir);

// aggregate.csv text: one column per axis with its values as written ("15 Hz"), followed, for an axis
// whose values carry a unit, by the same values as SI numbers in a column named <axis>_<SI unit>
// ("drive.frequency_Hz": 15; "container.tooth_length_m": 0.043); then seed, q_mean, q_final,
// dx_cm_final, q_exit_final, runtime_s, status; then <column>_mean for each of aggregatedBedColumns();
// then dx_cm_mean [m] over the window and t90_s.
std::string aggregateCsv(const SweepSpec& spec, const std::vector<RunSummary>& rows);

// A swept value as a number in SI, and its SI unit symbol ("" for a plain number): "15 Hz" gives
// (15, "Hz"), "6 mm" (0.006, "m"), "0.2" (0.2, ""). False for a word ("verlet") or a malformed value.
bool sweptValueSi(const std::string& written, double& si, std::string& unit);

// The SI column name of an axis ("drive.frequency_Hz"), or empty when its values need none (plain
// numbers) or cannot have one (words, mixed units).
std::string sweptSiColumn(const SweepAxis& axis);

// Mean, sample standard deviation and standard error of the finite values.
struct Spread {
  double mean = 0, stdDev = 0, stdErr = 0;
  int n = 0;
};
Spread spreadOf(const std::vector<double>& v);

// An aggregate.csv table (render/series_table.h's readCsvTable) reduced for a plot of yColumn against
// xColumn: the completed runs grouped by the value of xColumn, mean and sample standard deviation over
// seeds at each value, one curve per combination of the other swept columns (named "axis=value, ...").
// An empty xColumn is the first swept column that holds numbers. Throws std::runtime_error naming the
// file and column when a column is missing or x is not numeric, or when no run is complete.
struct AggregateCurve {
  std::string label;
  std::vector<double> x, mean, stdDev;
  std::vector<int> n;  // seeds at each x
};
struct AggregatePlotData {
  std::string xColumn;
  std::vector<AggregateCurve> curves;
};
struct SeriesTable;
AggregatePlotData aggregateForPlot(const SeriesTable& table, const std::string& xColumn, const std::string& yColumn);
// Whether a table is a sweep's aggregate.csv (it has the seed and status columns).
bool isAggregateTable(const SeriesTable& table);

}  // namespace saw
