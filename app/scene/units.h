// Quantities with units, as written in scene files: "6 mm", "15 Hz", "7.714 g/cm3", "2 g/s", or a plain
// number taken as SI. Units come from a small table (atom, dimension, factor) combined only as `unit`,
// `unit/unit` and integer powers (`cm3`, `s2`, `s^2`): enough for the scene schema, no expression parser.
#pragma once

#include <stdexcept>
#include <string>

namespace saw {

// The dimension a scene key expects. Each maps to an exponent vector over (mass, length, time).
enum class Quantity {
  Length,
  Time,
  Frequency,
  Mass,
  Density,
  Pressure,
  Speed,
  Acceleration,
  MassPerTime,
  Dimensionless,
};

// A malformed quantity or a unit of the wrong dimension. expected() is the human description of what
// was wanted ("a length (e.g. '6 mm' or metres)"), detail() says what was wrong ("unknown unit 'mmm';
// did you mean 'mm'?"), possibly empty. what() is "expected E, found 'TEXT' (DETAIL)".
class QuantityError : public std::invalid_argument {
 public:
  QuantityError(std::string expected, std::string found, std::string detail);
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string expected_, found_, detail_;
};

// "a length", "a time", ..., "a number": the noun used in range messages ("a length > 0").
std::string quantityNoun(Quantity q);

// The noun with an example, as used in dimension errors: "a length (e.g. '6 mm' or metres)".
std::string quantityDescription(Quantity q);

// The SI unit symbol of q ("m", "kg/m^3", "" for dimensionless), for printing SI values.
std::string siUnitSymbol(Quantity q);

// Parse "number", "number unit" or "numberunit" (no space, e.g. "6mm") into SI. The number must be a
// finite decimal literal (no hex, inf or nan). Throws QuantityError.
double parseQuantity(const std::string& text, Quantity expected);

// Levenshtein distance, shared with the scene reader's "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b);

}  // namespace saw
