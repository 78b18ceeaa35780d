// Unit tests of core/quantity.hpp: unit grammar, SI conversion, errors and formatting.
#include "core/quantity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"

namespace aspi::core {
namespace {

struct Example {
  const char* text;
  Dimension dimension;
  double si;         // expected SI value
  const char* unit;  // unit to format back in
};

// Every example of the design brief.
const std::vector<Example> kExamples = {
    {"34 kPa", dim::pressure, 34e3, "kPa"},
    {"102 mm", dim::length, 0.102, "mm"},
    {"7930 kg/m^3", dim::density, 7930.0, "kg/m^3"},
    {"0.02 mm/s", dim::velocity, 2e-5, "mm/s"},
    {"17.3e-6 1/K", dim::inverse_temperature, 17.3e-6, "1/K"},
    {"204 GPa", dim::pressure, 204e9, "GPa"},
    {"38 deg", dim::angle, 38.0 * pi / 180.0, "deg"},
    {"0.07 1/kPa", dim::inverse_pressure, 7e-5, "1/kPa"},
    {"17 kN/m^3", dim::unit_weight, 17e3, "kN/m^3"},
    {"9.81 m/s^2", dim::acceleration, 9.81, "m/s^2"},
    {"2 mm/s", dim::velocity, 2e-3, "mm/s"},
    {"1.5 m", dim::length, 1.5, "m"},
    {"30 kPa/mm", dim::stiffness_per_area, 30e6, "kPa/mm"},
    {"20 degC", dim::temperature, 293.15, "degC"},
    {"0.073 N/m", dim::surface_tension, 0.073, "N/m"},
    {"500 kN/m", dim::force_per_length, 5e5, "kN/m"},
};

void expect_relative(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected)) << actual << " vs " << expected;
}

TEST(Quantity, ParsesEveryBriefExample) {
  for (const Example& e : kExamples) {
    SCOPED_TRACE(e.text);
    expect_relative(parse_quantity(e.text, e.dimension), e.si);
  }
}

TEST(Quantity, RoundTripsThroughFormat) {
  for (const Example& e : kExamples) {
    SCOPED_TRACE(e.text);
    const double si = parse_quantity(e.text, e.dimension);
    const std::string formatted = format_quantity(si, e.unit);
    expect_relative(parse_quantity(formatted, e.dimension), si);
  }
  EXPECT_EQ(format_quantity(34e3, "kPa"), "34 kPa");
  EXPECT_EQ(format_quantity(0.102, "mm"), "102 mm");
  EXPECT_EQ(format_quantity(38.0 * pi / 180.0, "deg"), "38 deg");
  EXPECT_EQ(format_quantity(293.15, "degC"), "20 degC");
  EXPECT_EQ(format_quantity(5e5, "kN/m"), "500 kN/m");
  EXPECT_EQ(format_quantity(0.25, ""), "0.25");
  EXPECT_EQ(format_quantity(1.0 / 3.0, "m", 3), "0.333 m");
}

TEST(Quantity, BareNumberIsAnErrorForDimensionalValues) {
  try {
    parse_quantity("34", dim::pressure);
    FAIL() << "no exception";
  } catch (const QuantityError& e) {
    EXPECT_STREQ(e.what(), "expected a pressure (Pa), e.g. \"34 kPa\"; got bare number \"34\"");
  }
  EXPECT_THROW(parse_quantity("38", dim::angle), QuantityError);
  EXPECT_THROW(parse_quantity("20", dim::temperature), QuantityError);
}

TEST(Quantity, ANonAsciiLookAlikeInAUnitIsNamed) {
  // "34 kPа" with a Cyrillic а (U+0430): named, not "did you mean 'kip'".
  try {
    parse_quantity("34 kP\xD0\xB0", dim::pressure);
    FAIL() << "accepted";
  } catch (const QuantityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("non-ASCII character '\xD0\xB0' (U+0430)"), std::string::npos) << m;
    EXPECT_EQ(m.find("kip"), std::string::npos) << m;
  }
  // Superscripts stay exponents.
  EXPECT_DOUBLE_EQ(parse_quantity("7930 kg/m\xC2\xB3", dim::density), 7930.0);
}

TEST(Quantity, BareNumberIsFineWhenDimensionless) {
  EXPECT_DOUBLE_EQ(parse_quantity("0.3", dim::dimensionless), 0.3);
  EXPECT_DOUBLE_EQ(parse_quantity("  -2.5e-1 ", dim::dimensionless), -0.25);
  EXPECT_DOUBLE_EQ(parse_quantity("+4", dim::dimensionless), 4.0);
  EXPECT_DOUBLE_EQ(parse_quantity("0.5 m/m", dim::dimensionless), 0.5);
}

TEST(Quantity, WrongDimensionIsAnError) {
  try {
    parse_quantity("34 mm", dim::pressure);
    FAIL() << "no exception";
  } catch (const QuantityError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("expected a pressure (Pa)"), std::string::npos) << message;
    EXPECT_NE(message.find("\"34 mm\""), std::string::npos) << message;
    EXPECT_NE(message.find("length (m)"), std::string::npos) << message;
  }
  EXPECT_THROW(parse_quantity("38 deg", dim::dimensionless), QuantityError);
  EXPECT_THROW(parse_quantity("1 rad", dim::length), QuantityError);
  EXPECT_THROW(parse_quantity("17 kN/m^3", dim::density), QuantityError);
  // QuantityError is an invalid_argument.
  EXPECT_THROW(parse_quantity("1 s", dim::length), std::invalid_argument);
}

TEST(Quantity, Prefixes) {
  expect_relative(parse_quantity("3 nm", dim::length), 3e-9);
  expect_relative(parse_quantity("3 um", dim::length), 3e-6);
  expect_relative(parse_quantity("3 \xC2\xB5m", dim::length), 3e-6);  // µ micro sign
  expect_relative(parse_quantity("3 \xCE\xBCm", dim::length), 3e-6);  // μ Greek mu
  expect_relative(parse_quantity("3 mm", dim::length), 3e-3);
  expect_relative(parse_quantity("3 cm", dim::length), 3e-2);
  expect_relative(parse_quantity("3 km", dim::length), 3e3);
  expect_relative(parse_quantity("3 MPa", dim::pressure), 3e6);
  expect_relative(parse_quantity("3 GN", dim::force), 3e9);
  expect_relative(parse_quantity("3 g", dim::mass), 3e-3);
  expect_relative(parse_quantity("3 Mg", dim::mass), 3e3);
  expect_relative(parse_quantity("3 ms", dim::time), 3e-3);
  expect_relative(parse_quantity("3 mrad", dim::angle), 3e-3);
  expect_relative(parse_quantity("3 mK", dim::temperature_difference), 3e-3);
  EXPECT_THROW(parse_quantity("3 kft", dim::length), QuantityError);  // no prefix on ft
}

TEST(Quantity, PowersIncludingNegative) {
  expect_relative(parse_quantity("2 m^2", dim::area), 2.0);
  expect_relative(parse_quantity("2 mm^2", dim::area), 2e-6);
  expect_relative(parse_quantity("2 cm^3", dim::volume), 2e-6);
  expect_relative(parse_quantity("9.81 m*s^-2", dim::acceleration), 9.81);
  expect_relative(parse_quantity("7930 kg m^-3", dim::density), 7930.0);
  expect_relative(parse_quantity("7930 kg.m^-3", dim::density), 7930.0);
  expect_relative(parse_quantity("5 m^+1", dim::length), 5.0);
  expect_relative(parse_quantity("5 m^(-1)", dim::inverse_length), 5.0);
  expect_relative(parse_quantity("7930 kg/m\xC2\xB3", dim::density), 7930.0);  // m³
  expect_relative(parse_quantity("2 m\xC2\xB2", dim::area), 2.0);              // m²
}

TEST(Quantity, ProductsAndQuotients) {
  expect_relative(parse_quantity("5 kN*m", dim::force * dim::length), 5e3);
  expect_relative(parse_quantity("5 kN m", dim::force * dim::length), 5e3);
  expect_relative(parse_quantity("5 kN / m", dim::force_per_length), 5e3);
  // Division takes the whole product after it.
  expect_relative(parse_quantity("1 N/m*s", dim::force / (dim::length * dim::time)), 1.0);
  expect_relative(parse_quantity("1 kN/m/m", dim::pressure), 1e3);
  expect_relative(parse_quantity("1 kN/(m*m)", dim::pressure), 1e3);
  expect_relative(parse_quantity("34kPa", dim::pressure), 34e3);
}

TEST(Quantity, NonSiUnits) {
  expect_relative(parse_quantity("2 min", dim::time), 120.0);
  expect_relative(parse_quantity("2 h", dim::time), 7200.0);
  expect_relative(parse_quantity("1 ft", dim::length), 0.3048);
  expect_relative(parse_quantity("1 in", dim::length), 0.0254);
  expect_relative(parse_quantity("1 lbf", dim::force), 4.4482216152605);
  expect_relative(parse_quantity("1 kips", dim::force), 4448.2216152605);
  expect_relative(parse_quantity("1 ksf", dim::pressure), 4448.2216152605 / (0.3048 * 0.3048));
  expect_relative(parse_quantity("1 kips/ft^2", dim::pressure),
                  parse_quantity("1 ksf", dim::pressure));
  expect_relative(parse_quantity("1 psi", dim::pressure), 6894.757293168361);
  expect_relative(parse_quantity("1 bar", dim::pressure), 1e5);
  expect_relative(parse_quantity("1 atm", dim::pressure), 101325.0);
  expect_relative(parse_quantity("1 rad", dim::angle), 1.0);
}

TEST(Quantity, Temperatures) {
  expect_relative(parse_quantity("20 degC", dim::temperature), 293.15);
  expect_relative(parse_quantity("293.15 K", dim::temperature), 293.15);
  // Differences: degC and K are the same scale.
  expect_relative(parse_quantity("50 degC", dim::temperature_difference), 50.0);
  expect_relative(parse_quantity("50 K", dim::temperature_difference), 50.0);
  // Inside a compound unit degC is always the kelvin scale.
  expect_relative(parse_quantity("17.3e-6 1/degC", dim::inverse_temperature), 17.3e-6);
  EXPECT_THROW(parse_quantity("-300 degC", dim::temperature), QuantityError);
  EXPECT_THROW(parse_quantity("-1 K", dim::temperature), QuantityError);
  EXPECT_NO_THROW(parse_quantity("-1 K", dim::temperature_difference));
}

TEST(Quantity, SyntaxErrors) {
  EXPECT_THROW(parse_quantity("", dim::length), QuantityError);
  EXPECT_THROW(parse_quantity("kPa", dim::pressure), QuantityError);
  EXPECT_THROW(parse_quantity("nan kPa", dim::pressure), QuantityError);
  EXPECT_THROW(parse_quantity("inf m", dim::length), QuantityError);
  EXPECT_THROW(parse_quantity("1e999 m", dim::length), QuantityError);
  EXPECT_THROW(parse_quantity("1 m^", dim::length), QuantityError);
  EXPECT_THROW(parse_quantity("1 m^x", dim::length), QuantityError);
  EXPECT_THROW(parse_quantity("1 kN/", dim::force), QuantityError);
  EXPECT_THROW(parse_quantity("1 (m", dim::length), QuantityError);
  EXPECT_THROW(parse_quantity("1 2/m", dim::inverse_length), QuantityError);
  EXPECT_THROW(parse_quantity("1 hPa", dim::pressure), QuantityError);
  try {
    parse_quantity("2 m2", dim::area);
    FAIL() << "no exception";
  } catch (const QuantityError& e) {
    EXPECT_NE(std::string(e.what()).find("m^2"), std::string::npos) << e.what();
  }
}

TEST(Quantity, UnknownUnitSuggestsTheClosest) {
  try {
    parse_quantity("34 kpa", dim::pressure);
    FAIL() << "no exception";
  } catch (const QuantityError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown unit 'kpa'"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'kPa'"), std::string::npos) << message;
    EXPECT_NE(message.find("expected a pressure (Pa)"), std::string::npos) << message;
  }
}

TEST(Quantity, ParseUnitAndSplit) {
  const Unit kpa = parse_unit("kPa");
  EXPECT_DOUBLE_EQ(kpa.factor, 1e3);
  EXPECT_EQ(kpa.dimension, dim::pressure);
  EXPECT_DOUBLE_EQ(parse_unit("degC").offset, 273.15);
  EXPECT_DOUBLE_EQ(parse_unit("degC/m").offset, 0.0);
  EXPECT_EQ(parse_unit("").dimension, dim::dimensionless);
  const QuantityText q = split_quantity(" 95 deg ");
  EXPECT_DOUBLE_EQ(q.number, 95.0);
  EXPECT_EQ(q.unit, "deg");
  EXPECT_EQ(split_quantity("3").unit, "");
  EXPECT_DOUBLE_EQ(in_unit(0.102, "mm"), 102.0);
}

TEST(Quantity, FormatNumberIsLikePrintfG) {
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(format_number(1e-5), "1e-05");
  EXPECT_EQ(format_number(0.1 + 0.2, 10), "0.3");
  EXPECT_EQ(format_number(123456789.0, 10), "123456789");
}

}  // namespace
}  // namespace aspi::core
