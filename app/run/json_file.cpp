#include "app/run/json_file.h"

#include <fstream>
#include <limits>
#include <sstream>

namespace saw {

namespace {

const nlohmann::json* member(const nlohmann::json& j, std::initializer_list<std::string_view> path) {
  const nlohmann::json* p = &j;
  for (std::string_view k : path) {
    if (!p->is_object()) return nullptr;
    const auto it = p->find(std::string(k));
    if (it == p->end()) return nullptr;
    p = &*it;
  }
  return p;
}

}  // namespace

nlohmann::json readJsonFileOrNull(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return nullptr;
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  return j.is_discarded() ? nlohmann::json() : j;
}

std::string jsonString(const nlohmann::json& j, std::initializer_list<std::string_view> path) {
  const nlohmann::json* m = member(j, path);
  return m && m->is_string() ? m->get<std::string>() : std::string();
}

double jsonNumber(const nlohmann::json& j, std::initializer_list<std::string_view> path) {
  const nlohmann::json* m = member(j, path);
  return m && m->is_number() ? m->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string jsonFileText(const nlohmann::ordered_json& j) {
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace saw
