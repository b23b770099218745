// Physical quantities with units. Scene files write "9 mm", "0.1 um/s", "40 MPa";
// inside gouge every number is SI. A Dimension is the vector of exponents of
// (metre, kilogram, second); the parser checks a value's dimension against the
// unit its parameter declares.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace gouge {

struct Dimension {
  // Twice the exponents of (m, kg, s): powers are multiples of 1/2, as in
  // a Hertzian stiffness, N/m^1.5 = kg m^-0.5 s^-2.
  std::array<int, 3> half{0, 0, 0};
  static constexpr Dimension of(int m, int kg, int s) { return Dimension{{2 * m, 2 * kg, 2 * s}}; }
  bool operator==(const Dimension&) const = default;
  bool dimensionless() const { return half == std::array<int, 3>{0, 0, 0}; }
  std::string str() const;  // e.g. "m s^-1", "m^-0.5 kg s^-2", or "1" when dimensionless
};

// A unit expression resolved to SI: value_SI = number * factor.
struct Unit {
  double factor = 1.0;
  Dimension dim;
};

// Parses a unit expression: products of symbols with optional SI prefixes and
// powers that are multiples of 1/2, one optional '/': "mm", "um/s", "kg/m^3",
// "N/m", "N/m^1.5", "m/s^2", "1/s", "MPa", "µm/s". "" and "1" mean
// dimensionless. Throws Error with a message naming the bad symbol.
Unit parse_unit(std::string_view text);

// A number followed by an optional unit: "9 mm", "-9.81 m/s^2", "1e-3", "30 %".
struct Quantity {
  double si = 0.0;  // the value in SI
  Dimension dim;
  bool had_unit = false;  // false for a bare number
};
Quantity parse_quantity(std::string_view text);

// Converts `text` to SI checking it against the unit `expected` (as written in a
// parameter declaration, e.g. "m/s"). A bare number is accepted only when
// `expected` is dimensionless. Throws Error saying what was expected.
double parse_quantity_as(std::string_view text, std::string_view expected);

// Formats an SI value in the declared unit, e.g. format_in(0.009, "mm") = "9 mm".
std::string format_in(double si, std::string_view unit);

}  // namespace gouge
