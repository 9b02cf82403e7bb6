// A flat JSON object of numbers and strings (written and read with nlohmann-json), for the study's
// per-candidate cache files (DIR/cells/<name>.json). Keys keep their insertion order; NaN and infinities
// are written as null and read back as NaN. Nested values are not supported (the cache does not need them).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace saw {

class FlatJson {
 public:
  void set(const std::string& key, double value);
  void set(const std::string& key, const std::string& value);
  void set(const std::string& key, const char* value) { set(key, std::string(value)); }
  bool has(const std::string& key) const;
  // The number under key, or fallback when absent or null.
  double num(const std::string& key, double fallback) const;
  std::string str(const std::string& key, const std::string& fallback = {}) const;
  const std::vector<std::string>& keys() const { return order_; }

  std::string dump() const;  // one key per line
  // Throws std::runtime_error (the offset of a syntax error, or the key of a nested value) on anything but
  // a flat object.
  static FlatJson parse(const std::string& text);

 private:
  void remember(const std::string& key);
  std::vector<std::string> order_;
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> strings_;
};

std::string readTextFile(const std::string& path);  // throws std::runtime_error

}  // namespace saw
