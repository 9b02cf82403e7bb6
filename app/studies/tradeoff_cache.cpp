#include "app/studies/tradeoff_cache.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace saw {

void FlatJson::remember(const std::string& key) {
  if (numbers_.count(key) == 0 && strings_.count(key) == 0) order_.push_back(key);
}

void FlatJson::set(const std::string& key, double value) {
  remember(key);
  strings_.erase(key);
  numbers_[key] = value;
}

void FlatJson::set(const std::string& key, const std::string& value) {
  remember(key);
  numbers_.erase(key);
  strings_[key] = value;
}

bool FlatJson::has(const std::string& key) const { return numbers_.count(key) || strings_.count(key); }

double FlatJson::num(const std::string& key, double fallback) const {
  auto it = numbers_.find(key);
  return it == numbers_.end() || std::isnan(it->second) ? fallback : it->second;
}

std::string FlatJson::str(const std::string& key, const std::string& fallback) const {
  auto it = strings_.find(key);
  return it == strings_.end() ? fallback : it->second;
}

std::string FlatJson::dump() const {
  // nlohmann writes doubles in their shortest form that reads back to the same value.
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  for (const std::string& key : order_) {
    if (auto s = strings_.find(key); s != strings_.end()) {
      o[key] = s->second;
    } else if (const double v = numbers_.at(key); std::isfinite(v)) {
      o[key] = v;
    } else {
      o[key] = nullptr;
    }
  }
  return o.dump(2) + "\n";
}

FlatJson FlatJson::parse(const std::string& text) {
  nlohmann::ordered_json o;
  try {
    o = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error("offset " + std::to_string(e.byte) + ": " + e.what());
  }
  if (!o.is_object()) throw std::runtime_error(std::string("expected an object, found ") + o.type_name());
  FlatJson j;
  for (auto it = o.begin(); it != o.end(); ++it) {
    const auto& v = it.value();
    if (v.is_string())
      j.set(it.key(), v.get<std::string>());
    else if (v.is_null())
      j.set(it.key(), std::numeric_limits<double>::quiet_NaN());
    else if (v.is_boolean())
      j.set(it.key(), v.get<bool>() ? 1.0 : 0.0);
    else if (v.is_number())
      j.set(it.key(), v.get<double>());
    else
      throw std::runtime_error("\"" + it.key() + "\": expected a number, string or null, found " + v.type_name());
  }
  return j;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace saw
