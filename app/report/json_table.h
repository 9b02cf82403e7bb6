// The JSON writer of Table, and the JSON form of the statistics' results, for the reports' twins
// (REPRODUCTION.json, SENSITIVITY.json): a value that was not measured is null.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report/statistics.h"
#include "app/report/table.h"

namespace saw {

// An array with one object per row, members named by the column keys.
nlohmann::ordered_json jsonTable(const Table& table);
// A number, or null when not finite.
nlohmann::ordered_json jsonNumberOrNull(double v);
// {"value", "se", "n", "dof", "unit"}.
nlohmann::ordered_json jsonQuantity(const stats::Quantity& q);
// {name: jsonQuantity(q), ...} of named quantities, in their order.
nlohmann::ordered_json jsonQuantities(const std::vector<std::pair<std::string, stats::Quantity>>& quantities);
// {name: [value or null, ...], ...}: named per-seed values, a value that is not finite null.
nlohmann::ordered_json jsonSamples(const std::vector<std::pair<std::string, std::vector<double>>>& samples);
// The Quantity of jsonQuantity's object (null members: NaN); throws nlohmann::json::exception on a
// member of the wrong type.
stats::Quantity quantityFromJson(const nlohmann::json& j);
// The twin of a report: "REPRODUCTION.md" -> "REPRODUCTION.json", beside it.
std::string twinPath(const std::string& reportPath);
// {"lo", "hi", "level"}.
nlohmann::ordered_json jsonInterval(const stats::Interval& ci);

}  // namespace saw
