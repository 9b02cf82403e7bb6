// The records of `sawtooth validate liggghts`: every value its verdicts use, seed by seed and code by code
// (the impacts, the rolling bead, each run's status, window means and bed heights, its wall time and the
// commit that made it), written beside the report (docs/validation/records/validation.json) so that a later
// build judges them again, under the same or changed rules, without rerunning (`--from-records`).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "app/studies/validate_report.h"

namespace saw {

inline constexpr int kValidationRecordsFormat = 1;

// The records of d (its units must point into the cases they were made for).
nlohmann::ordered_json validationRecords(const ValidationData& d);

// The records read back into d: its duration, seeds, cases, impacts, rolling case, cellLength and diameter,
// and one UnitResult per recorded unit into units (which d.units then point into; units must outlive d).
// Throws std::runtime_error naming the file and the member on a record of the wrong shape.
void readValidationRecords(const std::string& path, ValidationData& d, std::vector<ValidationUnit>& units);

// Where the records of a report live: <report's folder>/validation/records/validation.json.
std::string validationRecordsPath(const std::string& reportPath);

}  // namespace saw
