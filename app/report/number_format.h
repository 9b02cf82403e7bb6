// The one number formatter of the reports. Text for people (Markdown, messages) spells a value that was
// not measured "n/a"; text for programs leaves it out: an empty CSV field, a JSON null (JSON has no NaN).
#pragma once

#include <string>

#include "app/report/statistics.h"

namespace saw {

inline constexpr const char* kNotMeasuredText = "n/a";

// How a number is written: `digits` decimals (fixed) or significant digits (significant); plus: a sign
// on positive values too.
struct NumberFormat {
  enum class Style { fixed, significant };
  Style style = Style::significant;
  int digits = 3;
  bool plus = false;
};
inline constexpr NumberFormat fixedDigits(int decimals) { return {NumberFormat::Style::fixed, decimals, false}; }
inline constexpr NumberFormat significantDigits(int digits) { return {NumberFormat::Style::significant, digits, false}; }
inline constexpr NumberFormat withSign(NumberFormat f) { return {f.style, f.digits, true}; }

// v as people read it; "n/a" when not finite.
std::string formatNumber(double v, NumberFormat f);
// v at full precision for a program (CSV): the shortest text that reads back exactly; "" when not finite.
std::string machineNumber(double v);
// "42.1 ± 1.9" (value ± SE), "n/a" when not measured.
std::string formatValueSe(const stats::Quantity& q, NumberFormat f);
// "[38.0, 46.2]", "n/a" without a finite interval.
std::string formatInterval(const stats::Interval& ci, NumberFormat f);

}  // namespace saw
