// A finished point's result kept beside the report (docs/sensitivity/points/<point>.json): its claims'
// quantities (value, SE, n, degrees of freedom, unit; per-seed values where known), the verdicts and the
// rules that decided them when it was recorded, the commits that made its runs, a key of those runs
// (their scene hashes) and (format 3) each sweep's scene reduced to what decides its series, with its
// runs' folders. The run folders live in outputs/, which a fresh checkout does not have; with the records a
// study continues in any checkout, and the report is rebuilt from them. A record whose key matches the
// point's planned runs is used. One whose key differs (another program version, whose scene text has keys
// added since) is used when its scenes show the same runs: the same sweeps and run folders, every recorded
// value unchanged and every key added since at its default (app/scene/scene_equivalence.h). Otherwise it
// is stale: neither used nor trusted, and the point runs again.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "app/studies/sensitivity_report.h"

namespace saw {

// What the report needs of a point, as recorded.
struct PointRecord {
  std::string folder, key;
  int runs = 0;
  std::map<std::string, int> commits;        // commit -> runs it made
  double runSeconds = 0;                     // the runs' own wall times [s]
  std::map<std::string, PointClaim> claims;  // by claim id: quantities, measured text, recorded verdict and rule
  std::map<std::string, std::string> rules;  // claim id -> the rule text it was recorded with
};

// The key of a planned point: a hash of every run's sweep, folder and expected scene hash, in plan order.
// It names no path, so the same plan gives the same key in any checkout and study folder.
std::string pointKey(const SensitivityPoint& point);

// The record file of a point in recordDir.
std::string pointRecordPath(const std::string& recordDir, const SensitivityPoint& point);

// Write the record of an evaluated point whose runs are all complete (atomically).
void writePointRecord(const std::string& recordDir, const PointResult& result);

// The point's record when recordDir holds one of the point's runs; nullopt when there is none or it is
// stale (why says which, naming the first difference); a record kept though its key differs says so in why. Throws std::runtime_error naming the file when the file is not a record.
std::optional<PointRecord> readPointRecord(const std::string& recordDir, const SensitivityPoint& point,
                                           std::string& why);

// The point's result as the report reads it, from its record: its quantities judged by the plan's claims.
PointResult resultFromRecord(const SensitivityPoint& point, const PointRecord& record, const SensitivityPlan& plan);

}  // namespace saw
