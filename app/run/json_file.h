// Reading the JSON files the commands write (run.json, last_run_phase.json) through nlohmann-json: a
// parsed document and typed member access, so a key is found where it is, never by scanning the text.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace saw {

// The parsed file; null when it is missing, empty or not JSON (a run killed before writing it).
nlohmann::json readJsonFileOrNull(const std::string& path);

// The member at a path of keys ({"diagnostics", "max_overlap_over_d"}): the string, "" when absent or
// not a string; the number, NaN when absent, null or not a number.
std::string jsonString(const nlohmann::json& j, std::initializer_list<std::string_view> path);
double jsonNumber(const nlohmann::json& j, std::initializer_list<std::string_view> path);

// The text for a file: two-space indent, a final newline, invalid UTF-8 replaced (never a throw).
std::string jsonFileText(const nlohmann::ordered_json& j);

}  // namespace saw
