#include "app/report/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace saw {

std::string formatNumber(double v, NumberFormat f) {
  if (!std::isfinite(v)) return kNotMeasuredText;
  const int digits = f.style == NumberFormat::Style::fixed ? std::max(0, f.digits) : std::max(1, f.digits);
  char format[16];
  std::snprintf(format, sizeof format, "%%%s.%d%s", f.plus ? "+" : "", digits,
                f.style == NumberFormat::Style::fixed ? "f" : "g");
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {  // a value that rounds to zero carries no sign
    bool zero = s.find_first_of("123456789") == std::string::npos;
    if (zero) s.erase(0, 1);
  }
  return s;
}

std::string machineNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string formatValueSe(const stats::Quantity& q, NumberFormat f) {
  if (!std::isfinite(q.value)) return kNotMeasuredText;
  NumberFormat plain = f;
  plain.plus = false;
  return formatNumber(q.value, f) + " ± " + formatNumber(q.se, plain);
}

std::string formatInterval(const stats::Interval& ci, NumberFormat f) {
  if (!ci.finite()) return kNotMeasuredText;
  std::string s = "[";
  return s.append(formatNumber(ci.lo, f)).append(", ").append(formatNumber(ci.hi, f)).append("]");
}

}  // namespace saw
