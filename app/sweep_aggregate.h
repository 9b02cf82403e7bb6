// The aggregate of a sweep, read only from the run folders (so it works on folders that a cluster
// produced): per run <q>_t over [average_from, end], the final q, dx_cm and q_exit, the wall time and
// the status; and the per-parameter mean and spread over seeds that the figures and the report use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/sweep_spec.h"

namespace saw {

struct RunSummary {
  std::vector<std::string> axisValues;
  std::uint64_t seed = 0;
  std::string folder;
  double qMean = 0, qFinal = 0, dxFinal = 0, qExitFinal = 0;  // NaN where unavailable; dx in m
  double dxMean = 0;             // dx_cm averaged over the same window [m]
  double runtime = 0;            // wall_time_s of run.json; NaN without one
  double tEnd = 0;               // last series time [s]
  std::string status;            // run.json status, "missing" (no series.csv) or "incomplete" (no run.json)
};

// Mean over rows with t >= averageFrom of a column, ignoring NaN; NaN when no row qualifies.
double windowMean(const std::vector<double>& t, const std::vector<double>& y, double averageFrom);

RunSummary summarizeRun(const std::string& dir, double averageFrom);

// One summary per expanded run, in expansion order.
std::vector<RunSummary> aggregateSweep(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                       const std::string& sweepDir);

// aggregate.csv text: one column per axis, seed, q_mean, q_final, dx_cm_final, q_exit_final, runtime_s, status.
std::string aggregateCsv(const SweepSpec& spec, const std::vector<RunSummary>& rows);

// Mean, sample standard deviation and standard error of the finite values.
struct Spread {
  double mean = 0, stdDev = 0, stdErr = 0;
  int n = 0;
};
Spread spreadOf(const std::vector<double>& v);

}  // namespace saw
