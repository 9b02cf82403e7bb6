#include "app/scene/units.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include "app/scene/nearest_word.h"

namespace saw {

namespace {

// Exponents of (mass, length, time). Integer powers suffice for every quantity in the schema.
struct Dim {
  int mass = 0, length = 0, time = 0;
  bool operator==(const Dim&) const = default;
};

Dim operator+(Dim a, Dim b) { return {a.mass + b.mass, a.length + b.length, a.time + b.time}; }
Dim operator*(Dim a, int p) { return {a.mass * p, a.length * p, a.time * p}; }

// A unit's SI value is scale x 10^exp10. Decimal prefixes go into the exponent of the literal, so that
// "1.4 cm" converts as "1.4e-2" with one correct rounding and equals 0.014 exactly as written in SI.
struct UnitAtom {
  const char* symbol;
  Dim dim;
  int exp10;
  double scale = 1;
};

constexpr Dim kMass{1, 0, 0}, kLength{0, 1, 0}, kTime{0, 0, 1};
constexpr Dim kFrequency{0, 0, -1}, kPressure{1, -1, -2}, kForce{1, 1, -2};

// The unit table. "m" is always metres (never milli); micro is written "u" or "µ".
const std::array<UnitAtom, 26> kUnits{{
    {"m", kLength, 0},        {"cm", kLength, -2},      {"mm", kLength, -3},
    {"um", kLength, -6},      {"µm", kLength, -6},      {"km", kLength, 3},
    {"s", kTime, 0},          {"ms", kTime, -3},        {"us", kTime, -6},
    {"µs", kTime, -6},        {"ns", kTime, -9},        {"min", kTime, 0, 60},
    {"Hz", kFrequency, 0},    {"kHz", kFrequency, 3},   {"kg", kMass, 0},
    {"g", kMass, -3},         {"mg", kMass, -6},        {"Pa", kPressure, 0},
    {"kPa", kPressure, 3},    {"MPa", kPressure, 6},    {"GPa", kPressure, 9},
    {"N", kForce, 0},         {"mN", kForce, -3},       {"%", Dim{}, -2},
    {"rad", Dim{}, 0},        {"ppm", Dim{}, -6},
}};

Dim dimensionOf(Quantity q) {
  switch (q) {
    case Quantity::Length: return kLength;
    case Quantity::Time: return kTime;
    case Quantity::Frequency: return kFrequency;
    case Quantity::Mass: return kMass;
    case Quantity::Density: return Dim{1, -3, 0};
    case Quantity::Pressure: return kPressure;
    case Quantity::Speed: return Dim{0, 1, -1};
    case Quantity::Acceleration: return Dim{0, 1, -2};
    case Quantity::MassPerTime: return Dim{1, 0, -1};
    case Quantity::Dimensionless: return Dim{};
  }
  return Dim{};
}

// The noun for a dimension vector that is not one of the schema's quantities ("15 N" for a length).
std::string describeDim(Dim d) {
  for (Quantity q : {Quantity::Length, Quantity::Time, Quantity::Frequency, Quantity::Mass,
                     Quantity::Density, Quantity::Pressure, Quantity::Speed, Quantity::Acceleration,
                     Quantity::MassPerTime, Quantity::Dimensionless})
    if (dimensionOf(q) == d) return quantityNoun(q);
  if (d == kForce) return "a force";
  return "kg^" + std::to_string(d.mass) + " m^" + std::to_string(d.length) + " s^" +
         std::to_string(d.time);
}

struct ParsedUnit {
  Dim dim;
  int exp10 = 0;
  double scale = 1;
};

// Nearest table symbol to a misspelt atom, for "did you mean".
std::string nearestUnit(const std::string& atom) {
  std::vector<std::string> symbols;
  for (const UnitAtom& u : kUnits) symbols.emplace_back(u.symbol);
  return nearestWord(atom, symbols);
}

// One factor of a unit: an atom with an optional integer power, "cm3" or "s^2". Returns an error
// message instead of throwing so the caller can add the context.
std::optional<ParsedUnit> parseTerm(const std::string& term, std::string& error) {
  std::string atom = term;
  int power = 1;
  size_t digits = atom.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(atom[digits - 1]))) --digits;
  if (digits < atom.size() && digits > 0) {
    // At most two digits: a longer exponent is unsupported anyway, and atoi would overflow.
    power = atom.size() - digits > 2 ? 0 : std::atoi(atom.c_str() + digits);
    atom.resize(digits);
    if (!atom.empty() && atom.back() == '^') atom.pop_back();
    if (power < 1 || power > 4) {
      error = "unsupported power in '" + term + "'";
      return std::nullopt;
    }
  }
  for (const UnitAtom& u : kUnits)
    if (atom == u.symbol) return ParsedUnit{u.dim * power, u.exp10 * power, std::pow(u.scale, power)};
  error = "unknown unit '" + atom + "'";
  std::string near = nearestUnit(atom);
  if (!near.empty()) error += "; did you mean '" + near + "'?";
  return std::nullopt;
}

std::optional<ParsedUnit> parseUnit(const std::string& unit, std::string& error) {
  size_t slash = unit.find('/');
  if (slash == std::string::npos) return parseTerm(unit, error);
  if (unit.find('/', slash + 1) != std::string::npos) {
    error = "only one '/' is allowed in a unit";
    return std::nullopt;
  }
  auto num = parseTerm(unit.substr(0, slash), error);
  if (!num) return std::nullopt;
  auto den = parseTerm(unit.substr(slash + 1), error);
  if (!den) return std::nullopt;
  return ParsedUnit{num->dim + den->dim * -1, num->exp10 - den->exp10, num->scale / den->scale};
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

QuantityError::QuantityError(std::string expected, std::string found, std::string detail)
    : std::invalid_argument("expected " + expected + ", found '" + found + "'" +
                            (detail.empty() ? "" : " (" + detail + ")")),
      expected_(std::move(expected)),
      found_(std::move(found)),
      detail_(std::move(detail)) {}

std::string quantityNoun(Quantity q) {
  switch (q) {
    case Quantity::Length: return "a length";
    case Quantity::Time: return "a time";
    case Quantity::Frequency: return "a frequency";
    case Quantity::Mass: return "a mass";
    case Quantity::Density: return "a density";
    case Quantity::Pressure: return "a pressure";
    case Quantity::Speed: return "a speed";
    case Quantity::Acceleration: return "an acceleration";
    case Quantity::MassPerTime: return "a mass per time";
    case Quantity::Dimensionless: return "a number";
  }
  return "a number";
}

std::string quantityDescription(Quantity q) {
  switch (q) {
    case Quantity::Length: return "a length (e.g. '6 mm' or metres)";
    case Quantity::Time: return "a time (e.g. '30 s', '10 ms' or seconds)";
    case Quantity::Frequency: return "a frequency (e.g. '15 Hz' or hertz)";
    case Quantity::Mass: return "a mass (e.g. '0.872 g' or kilograms)";
    case Quantity::Density: return "a density (e.g. '7714 kg/m3', '7.714 g/cm3')";
    case Quantity::Pressure: return "a pressure (e.g. '216 GPa' or pascals)";
    case Quantity::Speed: return "a speed (e.g. '0.5 m/s')";
    case Quantity::Acceleration: return "an acceleration (e.g. '9.81 m/s2')";
    case Quantity::MassPerTime: return "a mass per time (e.g. '2 g/s' or kg/s)";
    case Quantity::Dimensionless: return "a number";
  }
  return "a number";
}

std::string siUnitSymbol(Quantity q) {
  switch (q) {
    case Quantity::Length: return "m";
    case Quantity::Time: return "s";
    case Quantity::Frequency: return "Hz";
    case Quantity::Mass: return "kg";
    case Quantity::Density: return "kg/m^3";
    case Quantity::Pressure: return "Pa";
    case Quantity::Speed: return "m/s";
    case Quantity::Acceleration: return "m/s^2";
    case Quantity::MassPerTime: return "kg/s";
    case Quantity::Dimensionless: return "";
  }
  return "";
}

double parseQuantity(const std::string& rawText, Quantity expected) {
  const std::string text = trim(rawText);
  auto fail = [&](const std::string& detail) {
    return QuantityError(quantityDescription(expected), rawText, detail);
  };
  // Scan a decimal literal ourselves: strtod would also take "inf", "nan" and hex.
  size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  const size_t start = i;
  auto digitsFrom = [&](size_t& k) {
    size_t k0 = k;
    while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
    return k - k0;
  };
  size_t mantissaDigits = digitsFrom(i);
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissaDigits += digitsFrom(i);
  }
  if (mantissaDigits == 0) throw fail("not a number");
  const size_t mantissaEnd = i;
  // An exponent only counts when digits follow, so "2em" leaves "em" as the unit.
  long long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    size_t k = i + 1;
    if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
    if (digitsFrom(k) > 0) {
      const char* first = text.data() + i + 1 + (text[i + 1] == '+' ? 1 : 0);
      if (std::from_chars(first, text.data() + k, exponent).ec != std::errc())
        throw fail("the number is out of range");
      i = k;
    }
  }

  const std::string unit = trim(text.substr(i));
  ParsedUnit parsed;
  if (!unit.empty()) {  // a plain number is SI
    std::string error;
    auto p = parseUnit(unit, error);
    if (!p) throw fail(error);
    if (!(p->dim == dimensionOf(expected))) throw fail("'" + unit + "' is " + describeDim(p->dim));
    parsed = *p;
  }

  // Convert mantissa x 10^(exponent + prefix) in one correctly rounded step.
  const std::string literal =
      text.substr(start, mantissaEnd - start) + "e" + std::to_string(exponent + parsed.exp10);
  double value = 0;
  auto [end, ec] = std::from_chars(literal.data(), literal.data() + literal.size(), value);
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    throw fail("the number is out of range");
  if (ec != std::errc() || end != literal.data() + literal.size()) throw fail("not a number");
  const double si = (negative ? -value : value) * parsed.scale;
  if (!std::isfinite(si)) throw fail("the number is out of range");
  return si;
}

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace saw
