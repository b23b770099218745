#include "gouge/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "gouge/error.hpp"

namespace gouge {
namespace {

constexpr Dimension kNone = Dimension::of(0, 0, 0);
constexpr Dimension kLength = Dimension::of(1, 0, 0);
constexpr Dimension kMass = Dimension::of(0, 1, 0);
constexpr Dimension kTime = Dimension::of(0, 0, 1);
constexpr Dimension kForce = Dimension::of(1, 1, -2);
constexpr Dimension kPressure = Dimension::of(-1, 1, -2);
constexpr Dimension kEnergy = Dimension::of(2, 1, -2);
constexpr Dimension kPower = Dimension::of(2, 1, -3);
constexpr Dimension kFrequency = Dimension::of(0, 0, -1);

struct Symbol {
  const char* name;
  double factor;
  Dimension dim;
  bool prefixable;
};

// Base symbols. "g" is the gram so that "kg", "mg" work with prefixes.
const Symbol kSymbols[] = {
    {"m", 1.0, kLength, true},         {"g", 1e-3, kMass, true},
    {"s", 1.0, kTime, true},           {"N", 1.0, kForce, true},
    {"Pa", 1.0, kPressure, true},      {"J", 1.0, kEnergy, true},
    {"W", 1.0, kPower, true},          {"Hz", 1.0, kFrequency, true},
    {"t", 1e3, kMass, false},          {"min", 60.0, kTime, false},
    {"h", 3600.0, kTime, false},       {"day", 86400.0, kTime, false},
    {"yr", 365.25 * 86400.0, kTime, false},
    {"rad", 1.0, kNone, false},        {"deg", M_PI / 180.0, kNone, false},
    {"%", 1e-2, kNone, false},         {"bar", 1e5, kPressure, true},
};

struct Prefix {
  const char* name;
  double factor;
};
const Prefix kPrefixes[] = {{"p", 1e-12}, {"n", 1e-9}, {"u", 1e-6}, {"\xC2\xB5", 1e-6},
                            {"\xCE\xBC", 1e-6}, {"m", 1e-3}, {"c", 1e-2}, {"k", 1e3},
                            {"M", 1e6}, {"G", 1e9}, {"T", 1e12}};

// A dimension raised to the power half2 / 2 (half2: twice the power).
Dimension scaled(Dimension d, int half2, std::string_view whole) {
  for (int& e : d.half) {
    if ((static_cast<long long>(e) * half2) % 2 != 0)
      throw Error("unit '" + std::string(whole) + "' has a power that is not a multiple of 1/2");
    const long long p = static_cast<long long>(e) * half2 / 2;
    if (p > 1000000 || p < -1000000)
      throw Error("unit '" + std::string(whole) + "' has a power beyond 500000");
    e = static_cast<int>(p);
  }
  return d;
}
Dimension added(Dimension a, const Dimension& b) {
  for (int i = 0; i < 3; ++i) {
    const long long sum = static_cast<long long>(a.half[i]) + b.half[i];
    if (sum > 1000000 || sum < -1000000) throw Error("unit with a power beyond 500000");
    a.half[i] = static_cast<int>(sum);
  }
  return a;
}

// One factor such as "mm", "s^2", "m^-3", "m^1.5".
Unit parse_factor(std::string_view tok, std::string_view whole) {
  int half2 = 2;  // twice the power
  if (auto caret = tok.find('^'); caret != std::string_view::npos) {
    std::string_view p = tok.substr(caret + 1);
    tok = tok.substr(0, caret);
    double power = 0;
    auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), power, std::chars_format::fixed);
    if (ec != std::errc() || ptr != p.data() + p.size() || p.empty() || p.front() == '+' ||
        std::abs(power) > 64)
      throw Error("bad power '^" + std::string(p) + "' in unit '" + std::string(whole) + "'");
    if (std::abs(2 * power - std::round(2 * power)) > 1e-12)
      throw Error("power '^" + std::string(p) + "' in unit '" + std::string(whole) +
                  "' is not a multiple of 1/2 (write e.g. 'N/m^1.5')");
    half2 = static_cast<int>(std::lround(2 * power));
  }
  const double power = half2 / 2.0;
  if (tok.empty()) throw Error("empty factor in unit '" + std::string(whole) + "'");
  if (tok == "1") return Unit{1.0, kNone};
  // Exact symbol first ("min", "Pa", "m"), then prefix + symbol ("mm", "MPa").
  for (const Symbol& s : kSymbols) {
    if (tok == s.name) return Unit{std::pow(s.factor, power), scaled(s.dim, half2, whole)};
  }
  for (const Prefix& pre : kPrefixes) {
    std::string_view pn(pre.name);
    if (tok.size() <= pn.size() || tok.substr(0, pn.size()) != pn) continue;
    std::string_view rest = tok.substr(pn.size());
    for (const Symbol& s : kSymbols) {
      if (s.prefixable && rest == s.name)
        return Unit{std::pow(pre.factor * s.factor, power), scaled(s.dim, half2, whole)};
    }
  }
  throw Error("unknown unit '" + std::string(tok) + "' in '" + std::string(whole) +
              "' (known: m g s N Pa J W Hz bar min h day yr rad deg %, with prefixes p n u m c k M G T)");
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// A product of factors separated by spaces, '*' or '.' ("N m", "N*m", "kg.m^2").
Unit parse_product(std::string_view s, std::string_view whole) {
  Unit u;
  std::string cur;
  auto flush = [&] {
    if (cur.empty()) return;
    Unit f = parse_factor(cur, whole);
    u.factor *= f.factor;
    u.dim = added(u.dim, f.dim);
    cur.clear();
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    // A '.' between digits of a power ("m^1.5") is a decimal point, not a product.
    const bool decimal_point = c == '.' && cur.find('^') != std::string::npos && !cur.empty() &&
                               std::isdigit(static_cast<unsigned char>(cur.back())) && i + 1 < s.size() &&
                               std::isdigit(static_cast<unsigned char>(s[i + 1]));
    if (!decimal_point && (std::isspace(static_cast<unsigned char>(c)) || c == '*' || c == '.'))
      flush();
    else
      cur += c;
  }
  flush();
  return u;
}

}  // namespace

std::string Dimension::str() const {
  static const char* names[] = {"m", "kg", "s"};
  std::string out;
  for (int i = 0; i < 3; ++i) {
    if (half[i] == 0) continue;
    if (!out.empty()) out += ' ';
    out += names[i];
    if (half[i] % 2 != 0)
      out += "^" + std::string(half[i] < 0 ? "-" : "") + std::to_string(std::abs(half[i]) / 2) + ".5";
    else if (half[i] != 2)
      out += "^" + std::to_string(half[i] / 2);
  }
  return out.empty() ? "1" : out;
}

Unit parse_unit(std::string_view text) {
  std::string_view t = trim(text);
  if (t.empty()) return Unit{};
  auto slash = t.find('/');
  if (slash == std::string_view::npos) return parse_product(t, text);
  if (t.find('/', slash + 1) != std::string_view::npos)
    throw Error("unit '" + std::string(text) + "' has more than one '/'; write e.g. 'kg/m^3' or 'm s^-2'");
  if (trim(t.substr(0, slash)).empty())
    throw Error("unit '" + std::string(text) + "' has nothing before '/'; write e.g. '1/s'");
  Unit num = parse_product(trim(t.substr(0, slash)), text);
  Unit den = parse_product(trim(t.substr(slash + 1)), text);
  if (trim(t.substr(slash + 1)).empty()) throw Error("unit '" + std::string(text) + "' has nothing after '/'");
  return Unit{num.factor / den.factor, added(num.dim, scaled(den.dim, -2, text))};
}

Quantity parse_quantity(std::string_view text) {
  std::string_view t = trim(text);
  if (t.empty()) throw Error("empty value where a number was expected");
  // strtod accepts "inf"/"nan" and hex; we accept only finite decimal numbers.
  std::string buf(t);
  const char* begin = buf.c_str();
  char* end = nullptr;
  double v = std::strtod(begin, &end);
  bool hexlike = buf.find_first_of("xX") != std::string::npos && end > begin &&
                 std::string_view(begin, end - begin).find_first_of("xX") != std::string_view::npos;
  if (end == begin || hexlike)
    throw Error("'" + std::string(t) + "' is not a number (expected e.g. '9 mm' or '0.3')");
  if (!std::isfinite(v)) throw Error("'" + std::string(t) + "' is not a finite number");
  std::string_view rest = trim(std::string_view(end));
  Quantity q;
  if (rest.empty()) {
    q.si = v;
    return q;
  }
  Unit u = parse_unit(rest);
  q.si = v * u.factor;
  q.dim = u.dim;
  q.had_unit = true;
  if (!std::isfinite(q.si)) throw Error("'" + std::string(t) + "' overflows in SI units");
  return q;
}

double parse_quantity_as(std::string_view text, std::string_view expected) {
  Unit want = parse_unit(expected);
  Quantity q = parse_quantity(text);
  std::string exp_s(expected.empty() ? "1" : expected);
  if (!q.had_unit) {
    if (!want.dim.dimensionless())
      throw Error("'" + std::string(trim(text)) + "' needs a unit of " + want.dim.str() + " (e.g. '" +
                  std::string(trim(text)) + " " + exp_s + "')");
    return q.si;
  }
  if (!(q.dim == want.dim))
    throw Error("'" + std::string(trim(text)) + "' has dimension " + q.dim.str() + ", expected " +
                want.dim.str() + " (like '" + exp_s + "')");
  return q.si;
}

std::string format_in(double si, std::string_view unit) {
  Unit u = parse_unit(unit);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", si / u.factor);
  std::string s(buf);
  if (!unit.empty() && unit != "1") s += " " + std::string(unit);
  return s;
}

}  // namespace gouge
