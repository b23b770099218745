// Units: scene files write "9 mm", "0.1 um/s", "40 MPa"; everything inside
// gouge is SI. A wrong factor here silently scales a whole simulation, so the
// values are checked exactly, and a wrong dimension must be refused loudly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gouge/error.hpp"
#include "gouge/units.hpp"

namespace {
using namespace gouge;

constexpr Dimension kLength = Dimension::of(1, 0, 0);
constexpr Dimension kMass = Dimension::of(0, 1, 0);
constexpr Dimension kTime = Dimension::of(0, 0, 1);
constexpr Dimension kNone = Dimension::of(0, 0, 0);
constexpr Dimension kVelocity = Dimension::of(1, 0, -1);
constexpr Dimension kAccel = Dimension::of(1, 0, -2);
constexpr Dimension kDensity = Dimension::of(-3, 1, 0);
constexpr Dimension kForce = Dimension::of(1, 1, -2);
constexpr Dimension kStiffness = Dimension::of(0, 1, -2);  // N/m
constexpr Dimension kPressure = Dimension::of(-1, 1, -2);
constexpr Dimension kEnergy = Dimension::of(2, 1, -2);
constexpr Dimension kFrequency = Dimension::of(0, 0, -1);

// The message of the gouge::Error thrown by f, or "" if it did not throw.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// ---------------------------------------------------------------------------
// Dimension

TEST(Dimension, StrNamesExponentsInMetreKilogramSecondOrder) {
  EXPECT_EQ(kLength.str(), "m");
  EXPECT_EQ(kVelocity.str(), "m s^-1");
  EXPECT_EQ(kPressure.str(), "m^-1 kg s^-2");
  EXPECT_EQ(kDensity.str(), "m^-3 kg");
  EXPECT_EQ(kFrequency.str(), "s^-1");
  // Dimensionless prints as "1", never as an empty string in a message.
  EXPECT_EQ(kNone.str(), "1");
}

TEST(Dimension, EqualityAndDimensionless) {
  EXPECT_TRUE(kNone.dimensionless());
  EXPECT_TRUE(Dimension{}.dimensionless());
  EXPECT_FALSE(kLength.dimensionless());
  EXPECT_EQ(kForce, Dimension::of(1, 1, -2));
  EXPECT_NE(kForce, kEnergy);
}

// ---------------------------------------------------------------------------
// parse_unit

TEST(ParseUnit, LengthWithSiPrefixes) {
  struct Case {
    const char* text;
    double factor;
  } cases[] = {{"m", 1.0},   {"mm", 1e-3}, {"um", 1e-6}, {"nm", 1e-9}, {"pm", 1e-12},
               {"cm", 1e-2}, {"km", 1e3},  {"Mm", 1e6},  {"Gm", 1e9},  {"Tm", 1e12}};
  for (const auto& c : cases) {
    Unit u = parse_unit(c.text);
    EXPECT_DOUBLE_EQ(u.factor, c.factor) << c.text;
    EXPECT_EQ(u.dim, kLength) << c.text;
  }
}

TEST(ParseUnit, MicroSignInUtf8) {
  // Scientists paste "µm" from papers: both the micro sign U+00B5 and the
  // Greek small mu U+03BC must mean 1e-6, like the ASCII "u".
  Unit micro_sign = parse_unit("\xC2\xB5m");
  EXPECT_DOUBLE_EQ(micro_sign.factor, 1e-6);
  EXPECT_EQ(micro_sign.dim, kLength);
  Unit greek_mu = parse_unit("\xCE\xBCm");
  EXPECT_DOUBLE_EQ(greek_mu.factor, 1e-6);
  EXPECT_EQ(greek_mu.dim, kLength);
  Unit velocity = parse_unit("\xC2\xB5m/s");
  EXPECT_DOUBLE_EQ(velocity.factor, 1e-6);
  EXPECT_EQ(velocity.dim, kVelocity);
}

TEST(ParseUnit, MassIsGramBasedSoKilogramIsOne) {
  // The kilogram is the SI base unit but carries a prefix; "g" is the symbol.
  EXPECT_DOUBLE_EQ(parse_unit("kg").factor, 1.0);
  EXPECT_EQ(parse_unit("kg").dim, kMass);
  EXPECT_DOUBLE_EQ(parse_unit("g").factor, 1e-3);
  EXPECT_DOUBLE_EQ(parse_unit("mg").factor, 1e-6);
  EXPECT_DOUBLE_EQ(parse_unit("t").factor, 1e3);
  EXPECT_EQ(parse_unit("t").dim, kMass);
}

TEST(ParseUnit, TimeUnitsIncludingNonSiOnes) {
  EXPECT_DOUBLE_EQ(parse_unit("s").factor, 1.0);
  EXPECT_DOUBLE_EQ(parse_unit("ms").factor, 1e-3);
  EXPECT_DOUBLE_EQ(parse_unit("us").factor, 1e-6);
  EXPECT_DOUBLE_EQ(parse_unit("ns").factor, 1e-9);
  EXPECT_EQ(parse_unit("min").factor, 60.0);
  EXPECT_EQ(parse_unit("h").factor, 3600.0);
  EXPECT_EQ(parse_unit("day").factor, 86400.0);
  EXPECT_EQ(parse_unit("yr").factor, 365.25 * 86400.0);  // Julian year
  for (const char* t : {"s", "ms", "min", "h", "day", "yr"}) EXPECT_EQ(parse_unit(t).dim, kTime) << t;
  EXPECT_EQ(parse_unit("Hz").dim, kFrequency);
  EXPECT_DOUBLE_EQ(parse_unit("kHz").factor, 1e3);
}

TEST(ParseUnit, MinIsMinuteNotMilliInch) {
  // Exact symbols are tried before prefix+symbol: "min" must not be read as
  // m + "in" (or fail), and "mm" is still milli-metre.
  EXPECT_EQ(parse_unit("min").dim, kTime);
  EXPECT_EQ(parse_unit("mm").dim, kLength);
}

TEST(ParseUnit, DerivedUnits) {
  EXPECT_EQ(parse_unit("N").dim, kForce);
  EXPECT_DOUBLE_EQ(parse_unit("kN").factor, 1e3);
  EXPECT_EQ(parse_unit("Pa").dim, kPressure);
  EXPECT_DOUBLE_EQ(parse_unit("MPa").factor, 1e6);
  EXPECT_DOUBLE_EQ(parse_unit("GPa").factor, 1e9);
  EXPECT_DOUBLE_EQ(parse_unit("bar").factor, 1e5);
  EXPECT_EQ(parse_unit("bar").dim, kPressure);
  EXPECT_DOUBLE_EQ(parse_unit("mbar").factor, 1e2);
  EXPECT_EQ(parse_unit("J").dim, kEnergy);
  EXPECT_EQ(parse_unit("W").dim, Dimension::of(2, 1, -3));
}

TEST(ParseUnit, QuotientsPowersAndProducts) {
  Unit density = parse_unit("kg/m^3");
  EXPECT_DOUBLE_EQ(density.factor, 1.0);
  EXPECT_EQ(density.dim, kDensity);
  // g/cm^3 = 1e-3 / 1e-6 = 1000 kg/m^3: the prefix is raised to the power too.
  EXPECT_DOUBLE_EQ(parse_unit("g/cm^3").factor, 1e3);
  EXPECT_DOUBLE_EQ(parse_unit("mm^2").factor, 1e-6);
  EXPECT_EQ(parse_unit("mm^2").dim, Dimension::of(2, 0, 0));

  EXPECT_EQ(parse_unit("m/s^2").dim, kAccel);
  EXPECT_EQ(parse_unit("m s^-2").dim, kAccel);  // negative power instead of '/'
  EXPECT_EQ(parse_unit("N/m").dim, kStiffness);
  EXPECT_EQ(parse_unit("1/s").dim, kFrequency);
  EXPECT_DOUBLE_EQ(parse_unit("1/s").factor, 1.0);

  Unit v = parse_unit("um/s");
  EXPECT_DOUBLE_EQ(v.factor, 1e-6);
  EXPECT_EQ(v.dim, kVelocity);

  // Products separated by space, '*' or '.'.
  for (const char* t : {"N m", "N*m", "N.m", "kg.m^2/s^2", "kg m^2 s^-2"}) {
    Unit u = parse_unit(t);
    EXPECT_EQ(u.dim, kEnergy) << t;
    EXPECT_DOUBLE_EQ(u.factor, 1.0) << t;
  }
  // Spaces around '/' are trimmed.
  EXPECT_EQ(parse_unit(" kg / m^3 ").dim, kDensity);
}

TEST(ParseUnit, HalfIntegerPowersForHertzianStiffness) {
  // A Hertzian normal stiffness: fn = kn_h delta^1.5, so kn_h is in N/m^1.5
  // = kg m^-0.5 s^-2. The '.' of a power is a decimal point, not a product.
  Unit h = parse_unit("N/m^1.5");
  EXPECT_DOUBLE_EQ(h.factor, 1.0);
  EXPECT_EQ(h.dim, (Dimension{{-1, 2, -4}}));
  EXPECT_EQ(h.dim.str(), "m^-0.5 kg s^-2");
  EXPECT_DOUBLE_EQ(parse_unit("N/mm^1.5").factor, std::pow(1e-3, -1.5));
  EXPECT_EQ(parse_unit("kg.m^0.5").dim, (Dimension{{1, 2, 0}}));  // a product with a half power
  EXPECT_EQ(parse_unit("m^-1.5 kg").dim, (Dimension{{-3, 2, 0}}));
  EXPECT_EQ(parse_unit("Pa m^0.5").dim, (Dimension{{-1, 2, -4}}));  // the same as N/m^1.5
  EXPECT_DOUBLE_EQ(parse_quantity_as("2e10 N/m^1.5", "Pa m^0.5"), 2e10);
  std::string m = error_of([] { parse_unit("m^0.3"); });
  EXPECT_TRUE(contains(m, "not a multiple of 1/2")) << m;
  m = error_of([] { parse_unit("m^1.5.5"); });
  EXPECT_TRUE(contains(m, "bad power")) << m;
}

TEST(ParseUnit, DimensionlessSpellings) {
  for (const char* t : {"", "1", "   ", "rad"}) {
    Unit u = parse_unit(t);
    EXPECT_TRUE(u.dim.dimensionless()) << "'" << t << "'";
    EXPECT_EQ(u.factor, 1.0) << "'" << t << "'";
  }
  EXPECT_DOUBLE_EQ(parse_unit("%").factor, 0.01);
  EXPECT_TRUE(parse_unit("%").dim.dimensionless());
  EXPECT_DOUBLE_EQ(parse_unit("deg").factor, M_PI / 180.0);
  EXPECT_TRUE(parse_unit("deg").dim.dimensionless());
}

TEST(ParseUnit, UnknownSymbolIsNamedInTheError) {
  std::string m = error_of([] { parse_unit("furlong"); });
  EXPECT_TRUE(contains(m, "unknown unit 'furlong'")) << m;
  // The message lists what is known, so the user can pick a valid spelling.
  EXPECT_TRUE(contains(m, "known:")) << m;

  m = error_of([] { parse_unit("kg/ft^3"); });
  EXPECT_TRUE(contains(m, "unknown unit 'ft'")) << m;
  EXPECT_TRUE(contains(m, "'kg/ft^3'")) << m;  // and the whole expression
}

TEST(ParseUnit, NonPrefixableSymbolsRefusePrefixes) {
  // "kh", "mmin", "kt", "mdeg" are not units; "ms" and "mm" are.
  for (const char* t : {"kh", "mmin", "kt", "mdeg", "k%", "Mday"})
    EXPECT_THROW(parse_unit(t), Error) << t;
}

TEST(ParseUnit, MalformedExpressions) {
  std::string m = error_of([] { parse_unit("m/s/s"); });
  EXPECT_TRUE(contains(m, "more than one '/'")) << m;
  m = error_of([] { parse_unit("m/"); });
  EXPECT_TRUE(contains(m, "nothing after '/'")) << m;
  m = error_of([] { parse_unit("m^x"); });
  EXPECT_TRUE(contains(m, "bad power '^x'")) << m;
  m = error_of([] { parse_unit("m^"); });
  EXPECT_TRUE(contains(m, "bad power")) << m;
  m = error_of([] { parse_unit("m^2x"); });
  EXPECT_TRUE(contains(m, "bad power")) << m;
  m = error_of([] { parse_unit("^2"); });
  EXPECT_TRUE(contains(m, "empty factor")) << m;
  // Unit errors are plain gouge::Error: the caller adds the location.
  EXPECT_THROW(parse_unit("m/s/s"), Error);
}

TEST(ParseUnit, CaseMatters) {
  // "Mm" is a megametre, "mm" a millimetre; "MM" or "M" alone are not units.
  EXPECT_DOUBLE_EQ(parse_unit("Mm").factor, 1e6);
  EXPECT_THROW(parse_unit("MM"), Error);
  EXPECT_THROW(parse_unit("M"), Error);
  EXPECT_THROW(parse_unit("pa"), Error);
}

// ---------------------------------------------------------------------------
// parse_quantity

TEST(ParseQuantity, ConvertsToSiExactly) {
  Quantity q = parse_quantity("9 mm");
  EXPECT_DOUBLE_EQ(q.si, 0.009);
  EXPECT_EQ(q.dim, kLength);
  EXPECT_TRUE(q.had_unit);

  // A typical shear velocity: 0.1 um/s must be 1e-7 m/s, not off by a prefix.
  q = parse_quantity("0.1 um/s");
  EXPECT_NEAR(q.si, 1e-7, 1e-22);
  EXPECT_EQ(q.dim, kVelocity);

  EXPECT_EQ(parse_quantity("40 MPa").si, 4e7);
  EXPECT_EQ(parse_quantity("40 MPa").dim, kPressure);
  EXPECT_EQ(parse_quantity("2650 kg/m^3").si, 2650.0);
  EXPECT_EQ(parse_quantity("2650 kg/m^3").dim, kDensity);
  EXPECT_DOUBLE_EQ(parse_quantity("2.65 g/cm^3").si, 2650.0);
  EXPECT_EQ(parse_quantity("1 min").si, 60.0);
  EXPECT_DOUBLE_EQ(parse_quantity("-9.81 m/s^2").si, -9.81);
  EXPECT_EQ(parse_quantity("-9.81 m/s^2").dim, kAccel);
  EXPECT_DOUBLE_EQ(parse_quantity("1.5e3 mm").si, 1.5);
  EXPECT_DOUBLE_EQ(parse_quantity("45 deg").si, M_PI / 4);
  EXPECT_NEAR(parse_quantity("5 \xC2\xB5m").si, 5e-6, 1e-21);
}

TEST(ParseQuantity, PercentIsAHundredth) {
  Quantity q = parse_quantity("30 %");
  EXPECT_DOUBLE_EQ(q.si, 0.3);
  EXPECT_TRUE(q.dim.dimensionless());
  EXPECT_TRUE(q.had_unit);
  EXPECT_DOUBLE_EQ(parse_quantity("30%").si, 0.3);  // no space needed
}

TEST(ParseQuantity, BareNumbers) {
  for (const char* t : {"1e-3", "  1e-3  ", "0.001", "+0.001"}) {
    Quantity q = parse_quantity(t);
    EXPECT_DOUBLE_EQ(q.si, 1e-3) << t;
    EXPECT_FALSE(q.had_unit) << t;
    EXPECT_TRUE(q.dim.dimensionless()) << t;
  }
  EXPECT_EQ(parse_quantity("-42").si, -42.0);
  EXPECT_EQ(parse_quantity("0").si, 0.0);
}

TEST(ParseQuantity, RefusesWhatIsNotAFiniteDecimalNumber) {
  std::string m = error_of([] { parse_quantity(""); });
  EXPECT_TRUE(contains(m, "empty value")) << m;
  m = error_of([] { parse_quantity("   "); });
  EXPECT_TRUE(contains(m, "empty value")) << m;

  m = error_of([] { parse_quantity("abc"); });
  EXPECT_TRUE(contains(m, "'abc' is not a number")) << m;
  m = error_of([] { parse_quantity("mm 9"); });
  EXPECT_TRUE(contains(m, "is not a number")) << m;
  // strtod would take hexadecimal; a scene file never means that.
  m = error_of([] { parse_quantity("0x10"); });
  EXPECT_TRUE(contains(m, "is not a number")) << m;
  m = error_of([] { parse_quantity("0x1p3 m"); });
  EXPECT_TRUE(contains(m, "is not a number")) << m;

  // Infinities and NaN would poison every force they touch.
  for (const char* t : {"inf", "-inf", "nan", "infinity", "1e400", "inf m"}) {
    m = error_of([&] { parse_quantity(t); });
    EXPECT_TRUE(contains(m, "not a finite number")) << t << ": " << m;
  }
  // Finite number, infinite in SI: 1e300 Tm^2 = 1e324 m^2.
  m = error_of([] { parse_quantity("1e300 Tm^2"); });
  EXPECT_TRUE(contains(m, "overflows")) << m;

  m = error_of([] { parse_quantity("9 furlong"); });
  EXPECT_TRUE(contains(m, "unknown unit 'furlong'")) << m;
}

// ---------------------------------------------------------------------------
// parse_quantity_as

TEST(ParseQuantityAs, AcceptsAnyUnitOfTheExpectedDimension) {
  EXPECT_DOUBLE_EQ(parse_quantity_as("9 mm", "m"), 0.009);
  // The declared unit says which dimension, not which spelling.
  EXPECT_DOUBLE_EQ(parse_quantity_as("9 mm", "um"), 0.009);
  EXPECT_DOUBLE_EQ(parse_quantity_as("100 kPa", "MPa"), 1e5);
  EXPECT_DOUBLE_EQ(parse_quantity_as("1 N/m^2", "Pa"), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity_as("3 J", "N m"), 3.0);
  EXPECT_DOUBLE_EQ(parse_quantity_as("2 Hz", "1/s"), 2.0);
  EXPECT_NEAR(parse_quantity_as("0.1 um/s", "m/s"), 1e-7, 1e-22);
  EXPECT_DOUBLE_EQ(parse_quantity_as("2 h", "s"), 7200.0);
}

TEST(ParseQuantityAs, DimensionlessAcceptsBareNumbersAndPercent) {
  EXPECT_DOUBLE_EQ(parse_quantity_as("0.3", ""), 0.3);
  EXPECT_DOUBLE_EQ(parse_quantity_as("0.3", "1"), 0.3);
  EXPECT_DOUBLE_EQ(parse_quantity_as("30 %", ""), 0.3);
  EXPECT_DOUBLE_EQ(parse_quantity_as("30 %", "1"), 0.3);
  // Angles are dimensionless: a bare number is radians.
  EXPECT_DOUBLE_EQ(parse_quantity_as("0.5", "rad"), 0.5);
  EXPECT_DOUBLE_EQ(parse_quantity_as("90 deg", "rad"), M_PI / 2);
}

TEST(ParseQuantityAs, WrongDimensionSaysWhatWasExpected) {
  // "9 s" for a length: the commonest unit slip after a missing unit.
  std::string m = error_of([] { parse_quantity_as("9 s", "m"); });
  EXPECT_TRUE(contains(m, "'9 s' has dimension s, expected m")) << m;
  EXPECT_TRUE(contains(m, "(like 'm')")) << m;

  m = error_of([] { parse_quantity_as("40 MPa", "N/m"); });
  EXPECT_TRUE(contains(m, "has dimension m^-1 kg s^-2, expected kg s^-2")) << m;

  m = error_of([] { parse_quantity_as("9 mm", ""); });
  EXPECT_TRUE(contains(m, "has dimension m, expected 1")) << m;
  EXPECT_TRUE(contains(m, "(like '1')")) << m;
}

TEST(ParseQuantityAs, BareNumberForDimensionedValueIsRefused) {
  // "radius: 9" could mean metres or millimetres; guessing would be a
  // thousandfold error, so the unit is required and the fix is suggested.
  std::string m = error_of([] { parse_quantity_as("9", "mm"); });
  EXPECT_TRUE(contains(m, "'9' needs a unit of m")) << m;
  EXPECT_TRUE(contains(m, "(e.g. '9 mm')")) << m;
  m = error_of([] { parse_quantity_as(" 2650 ", "kg/m^3"); });
  EXPECT_TRUE(contains(m, "'2650' needs a unit of m^-3 kg (e.g. '2650 kg/m^3')")) << m;
}

TEST(ParseQuantityAs, BadExpectedUnitThrows) {
  EXPECT_THROW(parse_quantity_as("9 mm", "furlong"), Error);
}

// ---------------------------------------------------------------------------
// format_in

TEST(FormatIn, WritesTheValueInTheDeclaredUnit) {
  EXPECT_EQ(format_in(0.009, "mm"), "9 mm");
  EXPECT_EQ(format_in(4e7, "MPa"), "40 MPa");
  EXPECT_EQ(format_in(1e-7, "um/s"), "0.1 um/s");
  EXPECT_EQ(format_in(60.0, "min"), "1 min");
  EXPECT_EQ(format_in(-9.81, "m/s^2"), "-9.81 m/s^2");
  EXPECT_EQ(format_in(2650.0, "kg/m^3"), "2650 kg/m^3");
}

TEST(FormatIn, DimensionlessHasNoUnitSuffix) {
  EXPECT_EQ(format_in(0.3, ""), "0.3");
  EXPECT_EQ(format_in(0.3, "1"), "0.3");
  EXPECT_EQ(format_in(0.3, "%"), "30 %");
  EXPECT_EQ(format_in(1.0 / 3.0, ""), "0.3333333333");  // 10 significant digits
}

TEST(FormatIn, RoundTripsThroughParseQuantityAs) {
  // format_in writes the resolved scene into outputs; reading it back must
  // give the same SI value to 10 significant digits.
  struct Case {
    double si;
    const char* unit;
  } cases[] = {{0.009, "mm"}, {1e-7, "um/s"}, {4e7, "MPa"}, {2650.0, "kg/m^3"}, {0.3, ""}, {-9.81, "m/s^2"},
               {1.234567e-5, "m"}};
  for (const auto& c : cases) {
    double back = parse_quantity_as(format_in(c.si, c.unit), c.unit);
    EXPECT_NEAR(back, c.si, std::fabs(c.si) * 1e-9) << format_in(c.si, c.unit);
  }
}

TEST(FormatIn, BadUnitThrows) { EXPECT_THROW(format_in(1.0, "furlong"), Error); }

}  // namespace
