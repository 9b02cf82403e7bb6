// The quantity parser: every unit of the table, dimension checks, and malformed input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/scene/units.h"

namespace saw {
namespace {

// Relative tolerance: the factors are exact decimal powers, so only the last bit may differ.
void expectSi(const std::string& text, Quantity q, double si) {
  SCOPED_TRACE(text);
  EXPECT_NEAR(parseQuantity(text, q), si, 1e-12 * std::abs(si));
}

// The parser must throw, with the expectation and the text in the message (and detail if given).
void expectBad(const std::string& text, Quantity q, const std::string& detailPart = {}) {
  SCOPED_TRACE(text);
  try {
    parseQuantity(text, q);
    ADD_FAILURE() << "accepted '" << text << "'";
  } catch (const QuantityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("expected " + quantityDescription(q)), std::string::npos) << what;
    EXPECT_NE(what.find("found '" + text + "'"), std::string::npos) << what;
    if (!detailPart.empty()) {
      EXPECT_NE(e.detail().find(detailPart), std::string::npos) << e.detail();
    }
  }
}

TEST(Units, PlainNumbersAreSi) {
  expectSi("6", Quantity::Length, 6);
  expectSi("1e-6", Quantity::Time, 1e-6);
  expectSi("-2.5", Quantity::Dimensionless, -2.5);
  expectSi("+.5", Quantity::Dimensionless, 0.5);
  expectSi("3.", Quantity::Dimensionless, 3);
  expectSi("  0.7  ", Quantity::Dimensionless, 0.7);
}

TEST(Units, LengthUnits) {
  expectSi("6 mm", Quantity::Length, 6e-3);
  expectSi("0.5 cm", Quantity::Length, 5e-3);
  expectSi("2 m", Quantity::Length, 2);
  expectSi("30 um", Quantity::Length, 3e-5);
  expectSi("30 µm", Quantity::Length, 3e-5);
  expectSi("0.001 km", Quantity::Length, 1);
}

TEST(Units, TimeAndFrequencyUnits) {
  expectSi("30 s", Quantity::Time, 30);
  expectSi("10 ms", Quantity::Time, 1e-2);
  expectSi("1 us", Quantity::Time, 1e-6);
  expectSi("1 µs", Quantity::Time, 1e-6);
  expectSi("5 ns", Quantity::Time, 5e-9);
  expectSi("2 min", Quantity::Time, 120);
  expectSi("1e-6 s", Quantity::Time, 1e-6);
  expectSi("15 Hz", Quantity::Frequency, 15);
  expectSi("0.015 kHz", Quantity::Frequency, 15);
}

TEST(Units, MassDensityPressure) {
  expectSi("0.872 g", Quantity::Mass, 8.72e-4);
  expectSi("1 kg", Quantity::Mass, 1);
  expectSi("93 mg", Quantity::Mass, 9.3e-5);
  expectSi("7.714 g/cm3", Quantity::Density, 7714);
  expectSi("7714 kg/m3", Quantity::Density, 7714);
  expectSi("822 kg/m^3", Quantity::Density, 822);
  expectSi("216 GPa", Quantity::Pressure, 2.16e11);
  expectSi("3.2e9 Pa", Quantity::Pressure, 3.2e9);
  expectSi("20 MPa", Quantity::Pressure, 2e7);
  expectSi("5 kPa", Quantity::Pressure, 5e3);
  expectSi("1 N/mm2", Quantity::Pressure, 1e6);
}

TEST(Units, CompoundUnits) {
  expectSi("0.5 m/s", Quantity::Speed, 0.5);
  expectSi("50 cm/s", Quantity::Speed, 0.5);
  expectSi("9.81 m/s2", Quantity::Acceleration, 9.81);
  expectSi("9.81 m/s^2", Quantity::Acceleration, 9.81);
  expectSi("2 g/s", Quantity::MassPerTime, 2e-3);
  expectSi("2e-3 kg/s", Quantity::MassPerTime, 2e-3);
  expectSi("70 %", Quantity::Dimensionless, 0.7);
}

TEST(Units, PrefixesConvertWithOneRounding) {
  // Equal to the SI literal bit for bit, so "1.4 cm" and "0.014" give the same scene hash.
  EXPECT_EQ(parseQuantity("1.4 cm", Quantity::Length), 0.014);
  EXPECT_EQ(parseQuantity("9 mm", Quantity::Length), 0.009);
  EXPECT_EQ(parseQuantity("6.6 mm", Quantity::Length), 0.0066);
  EXPECT_EQ(parseQuantity("2 g/s", Quantity::MassPerTime), 0.002);
  EXPECT_EQ(parseQuantity("7.714 g/cm3", Quantity::Density), 7714.0);
  EXPECT_EQ(parseQuantity("0.35e-1 GPa", Quantity::Pressure), 3.5e7);
  EXPECT_EQ(parseQuantity("-3 mm", Quantity::Length), -0.003);
}

TEST(Units, NoSpaceFormIsAccepted) {
  expectSi("6mm", Quantity::Length, 6e-3);
  expectSi("15Hz", Quantity::Frequency, 15);
  expectSi("1e-5s", Quantity::Time, 1e-5);
  expectBad("2em", Quantity::Length, "unknown unit 'em'");
}

TEST(Units, DimensionMismatchNamesBoth) {
  expectBad("15 Hz", Quantity::Length, "'Hz' is a frequency");
  expectBad("6 mm", Quantity::Time, "'mm' is a length");
  expectBad("2 g", Quantity::MassPerTime, "'g' is a mass");
  expectBad("7714 kg/m2", Quantity::Density, "kg^1 m^-2");
  expectBad("70 %", Quantity::Length, "a number");
  try {
    parseQuantity("15 Hz", Quantity::Length);
  } catch (const QuantityError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("expected a length (e.g. '6 mm' or metres), found '15 Hz'", 0),
              0u)
        << e.what();
  }
}

TEST(Units, MalformedStrings) {
  expectBad("6 mmm", Quantity::Length, "did you mean 'mm'?");
  expectBad("abc", Quantity::Length, "not a number");
  expectBad("", Quantity::Length, "not a number");
  expectBad("mm", Quantity::Length, "not a number");
  expectBad("1e400 m", Quantity::Length, "out of range");
  expectBad("1e400", Quantity::Length, "out of range");
  expectBad("inf", Quantity::Length, "not a number");
  expectBad(".nan", Quantity::Length, "not a number");
  expectBad("0x10", Quantity::Length, "x10");
  expectBad("6 m m", Quantity::Length, "unknown unit");
  expectBad("1 m/s/s", Quantity::Acceleration, "only one '/'");
  expectBad("1 m9", Quantity::Length, "unsupported power");
  expectBad("1.2.3", Quantity::Dimensionless, "unknown unit");
}

TEST(Units, EditDistance) {
  EXPECT_EQ(editDistance("teeth", "teeth"), 0);
  EXPECT_EQ(editDistance("teth", "teeth"), 1);
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
}

TEST(Units, Descriptions) {
  EXPECT_EQ(quantityNoun(Quantity::Acceleration), "an acceleration");
  EXPECT_EQ(siUnitSymbol(Quantity::Density), "kg/m^3");
  EXPECT_EQ(quantityDescription(Quantity::Dimensionless), "a number");
}

}  // namespace
}  // namespace saw
