#include "app/report/json_table.h"

#include <cmath>

namespace saw {

nlohmann::ordered_json jsonNumberOrNull(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::ordered_json jsonTable(const Table& t) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : t.rows) {
    nlohmann::ordered_json r = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < row.size(); ++i)
      r[t.columns[i].key] = row[i].numeric ? jsonNumberOrNull(row[i].number) : nlohmann::ordered_json(row[i].text);
    rows.push_back(r);
  }
  return rows;
}

nlohmann::ordered_json jsonQuantity(const stats::Quantity& q) {
  return {{"value", jsonNumberOrNull(q.value)}, {"se", jsonNumberOrNull(q.se)}, {"n", q.n},
          {"dof", jsonNumberOrNull(q.dof)}, {"unit", q.unit}};
}

nlohmann::ordered_json jsonQuantities(const std::vector<std::pair<std::string, stats::Quantity>>& quantities) {
  nlohmann::ordered_json q = nlohmann::ordered_json::object();
  for (const auto& [name, quantity] : quantities) q[name] = jsonQuantity(quantity);
  return q;
}

nlohmann::ordered_json jsonSamples(const std::vector<std::pair<std::string, std::vector<double>>>& samples) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [name, values] : samples) {
    nlohmann::ordered_json v = nlohmann::ordered_json::array();
    for (double x : values) v.push_back(jsonNumberOrNull(x));
    out[name] = v;
  }
  return out;
}

stats::Quantity quantityFromJson(const nlohmann::json& j) {
  const auto number = [&](const char* key) {
    return j.contains(key) && !j.at(key).is_null() ? j.at(key).get<double>() : kNotANumber;
  };
  stats::Quantity q;
  q.value = number("value");
  q.se = number("se");
  q.n = j.value("n", 0);
  const double dof = number("dof");
  q.dof = std::isfinite(dof) ? dof : 0;
  q.unit = j.value("unit", std::string());
  return q;
}

std::string twinPath(const std::string& reportPath) {
  const std::size_t dot = reportPath.rfind('.'), slash = reportPath.rfind('/');
  const bool extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (extension ? reportPath.substr(0, dot) : reportPath) + ".json";
}

nlohmann::ordered_json jsonInterval(const stats::Interval& ci) {
  return {{"lo", jsonNumberOrNull(ci.lo)}, {"hi", jsonNumberOrNull(ci.hi)}, {"level", ci.level}};
}

}  // namespace saw
