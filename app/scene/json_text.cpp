#include "app/scene/json_text.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace saw::json {

std::string number(double v) {
  assert(std::isfinite(v) && "a validated scene holds finite numbers only");
  if (!std::isfinite(v)) return "null";
  char buf[40];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);  // UTF-8 passes through
        }
    }
  }
  return out + "\"";
}

std::string colour(const Rgb& c) {
  // Shortest float text: reads back to the same float.
  auto f = [](float x) {
    char buf[24];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, end);
  };
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "[" + std::string&&.
  std::string out = "[";
  out.append(f(c.r)).append(", ").append(f(c.g)).append(", ").append(f(c.b)).append("]");
  return out;
}

std::string boolean(bool b) { return b ? "true" : "false"; }

std::string& Object::key(const std::string& k) {
  out_ += first_ ? "\n" : ",\n";
  first_ = false;
  out_.append(static_cast<size_t>(indent_ + 2), ' ');
  out_ += quoted(k) + ": ";
  return out_;
}

void Object::close() {
  out_ += "\n";
  out_.append(static_cast<size_t>(indent_), ' ');
  out_ += "}";
}

}  // namespace saw::json
