#include "parameters/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

namespace wheelsoil {

Dimension Dimension::operator*(const Dimension& o) const {
  Dimension d;
  for (std::size_t i = 0; i < 4; ++i) d.exponent[i] = exponent[i] + o.exponent[i];
  return d;
}

Dimension Dimension::power(int p) const {
  Dimension d;
  for (std::size_t i = 0; i < 4; ++i) d.exponent[i] = exponent[i] * p;
  return d;
}

std::string Dimension::describe() const {
  static const char* base[4] = {"kg", "m", "s", "rad"};
  std::string out;
  for (std::size_t i = 0; i < 4; ++i) {
    if (exponent[i] == 0) continue;
    if (!out.empty()) out += "*";
    out += base[i];
    if (exponent[i] != 1) out += "^" + std::to_string(exponent[i]);
  }
  return out.empty() ? "1 (dimensionless)" : out;
}

std::string dimension_name(const Dimension& d) {
  namespace D = dimensions;
  const std::pair<Dimension, const char*> names[] = {
      {D::dimensionless, "a dimensionless number"}, {D::length, "a length"},
      {D::mass, "a mass"}, {D::time, "a time"}, {D::rate, "a rate (1/s)"},
      {D::velocity, "a velocity"}, {D::acceleration, "an acceleration"}, {D::force, "a force"},
      {D::pressure, "a pressure or modulus"}, {D::density, "a density"},
      {D::moment_of_inertia, "a moment of inertia"}, {D::torque, "a torque"},
      {D::angle, "an angle"}, {D::angular_velocity, "an angular velocity"},
      {D::area, "an area"}, {D::volume, "a volume"}, {D::stiffness, "a stiffness (force/length)"}};
  for (const auto& [dim, name] : names)
    if (dim == d) return name;
  return "a quantity of dimension " + d.describe();
}

namespace {

const std::map<std::string, Quantity, std::less<>>& unit_table() {
  namespace D = dimensions;
  static const std::map<std::string, Quantity, std::less<>> table = {
      // length
      {"m", {1.0, D::length}}, {"cm", {0.01, D::length}}, {"mm", {0.001, D::length}},
      {"km", {1000.0, D::length}}, {"in", {0.0254, D::length}}, {"ft", {0.3048, D::length}},
      {"yd", {0.9144, D::length}}, {"mi", {1609.344, D::length}},
      // volume
      {"L", {1e-3, D::volume}},
      // mass
      {"kg", {1.0, D::mass}}, {"g", {0.001, D::mass}}, {"Mg", {1000.0, D::mass}},
      {"t", {1000.0, D::mass}}, {"lb", {0.45359237, D::mass}}, {"lbm", {0.45359237, D::mass}},
      {"slug", {14.593902937206364, D::mass}},
      // time
      {"s", {1.0, D::time}}, {"ms", {0.001, D::time}}, {"us", {1e-6, D::time}},
      {"min", {60.0, D::time}}, {"h", {3600.0, D::time}},
      // force
      {"N", {1.0, D::force}}, {"kN", {1000.0, D::force}}, {"MN", {1e6, D::force}},
      {"lbf", {4.4482216152605, D::force}}, {"kip", {4448.2216152605, D::force}},
      // pressure
      {"Pa", {1.0, D::pressure}}, {"kPa", {1e3, D::pressure}}, {"MPa", {1e6, D::pressure}},
      {"GPa", {1e9, D::pressure}}, {"bar", {1e5, D::pressure}},
      {"psi", {6894.757293168361, D::pressure}}, {"ksi", {6894757.293168361, D::pressure}},
      {"psf", {47.88025898033584, D::pressure}},
      // velocity
      {"mph", {0.44704, D::velocity}}, {"kph", {1.0 / 3.6, D::velocity}},
      {"kn", {1852.0 / 3600.0, D::velocity}},
      // energy, power
      {"J", {1.0, D::torque}}, {"W", {1.0, D::make(1, 2, -3)}},
      // angle
      {"rad", {1.0, D::angle}}, {"deg", {M_PI / 180.0, D::angle}}, {"rev", {2.0 * M_PI, D::angle}},
      {"rpm", {2.0 * M_PI / 60.0, D::angular_velocity}},
      {"Hz", {1.0, D::rate}},
  };
  return table;
}

// The symbol a user most likely meant by an unknown unit: the spelled-out names of the table's
// units, and any symbol of the table that differs only in case ("KPA" for "kPa"); empty when none.
std::string suggested_unit(std::string_view unknown) {
  static const std::map<std::string_view, std::string_view> spelled{
      {"inch", "\"in\""}, {"inches", "\"in\""}, {"foot", "\"ft\""}, {"feet", "\"ft\""}, {"meter", "\"m\""}, {"meters", "\"m\""},
      {"metre", "\"m\""}, {"metres", "\"m\""}, {"millimeter", "\"mm\""}, {"millimetre", "\"mm\""}, {"centimeter", "\"cm\""},
      {"centimetre", "\"cm\""}, {"second", "\"s\""}, {"seconds", "\"s\""}, {"sec", "\"s\""}, {"kilogram", "\"kg\""},
      {"kilograms", "\"kg\""}, {"pound", "\"lb\" (mass) or \"lbf\" (force)"}, {"pounds", "\"lb\" (mass) or \"lbf\" (force)"},
      {"newton", "\"N\""}, {"newtons", "\"N\""}, {"knot", "\"kn\""}, {"knots", "\"kn\""}, {"kt", "\"kn\""}, {"kts", "\"kn\""},
      {"degree", "\"deg\""}, {"degrees", "\"deg\""}, {"radian", "\"rad\""}, {"radians", "\"rad\""}, {"liter", "\"L\""},
      {"litre", "\"L\""}, {"pascal", "\"Pa\""}, {"tonne", "\"t\""}, {"hour", "\"h\""}, {"minute", "\"min\""}};
  if (const auto it = spelled.find(unknown); it != spelled.end()) return std::string(it->second);
  auto lower = [](std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  for (const auto& [symbol, quantity] : unit_table())
    if (lower(symbol) == lower(unknown)) return "\"" + symbol + "\"";
  return "";
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

namespace {
constexpr int kMaxPower = 12;      // of one unit symbol: m^12 at most
constexpr int kMaxExponent = 100;  // of a base dimension in the whole expression
}  // namespace

Quantity parse_unit(std::string_view unit) {
  unit = trim(unit);
  if (unit.empty()) throw std::invalid_argument("missing unit");
  Quantity q{1.0, dimensions::dimensionless};
  int sign = +1;  // +1 after '*' (or at the start), -1 after '/'
  std::size_t pos = 0;
  while (pos <= unit.size()) {
    std::size_t end = unit.find_first_of("*/", pos);
    if (end == std::string_view::npos) end = unit.size();
    std::string_view factor = trim(unit.substr(pos, end - pos));
    if (factor.empty()) throw std::invalid_argument("malformed unit \"" + std::string(unit) + "\"");
    int power = 1;
    if (const std::size_t caret = factor.find('^'); caret != std::string_view::npos) {
      const std::string_view p = trim(factor.substr(caret + 1));
      const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), power);
      if (ec != std::errc{} || ptr != p.data() + p.size())
        throw std::invalid_argument("malformed power in unit \"" + std::string(unit) + "\"");
      // A power such as ^-2147483648 would overflow int in sign * power (undefined behaviour); no
      // unit needs more than a few (tests/scenario/test_fuzz_regressions.cpp).
      if (power < -kMaxPower || power > kMaxPower)
        throw std::invalid_argument("power out of range (at most " + std::to_string(kMaxPower) + ") in unit \"" +
                                    std::string(unit) + "\"");
      factor = trim(factor.substr(0, caret));
    }
    if (factor == "1" && power == 1) {  // "1/s"
      if (end == unit.size()) break;
      sign = unit[end] == '/' ? -1 : +1;
      pos = end + 1;
      continue;
    }
    const auto it = unit_table().find(factor);
    if (it == unit_table().end()) {
      const std::string suggestion = suggested_unit(factor);
      throw std::invalid_argument("unknown unit \"" + std::string(factor) + "\" in \"" + std::string(unit) + "\"" +
                                  (suggestion.empty() ? "" : " (did you mean " + suggestion + "?)"));
    }
    q.value_si *= std::pow(it->second.value_si, sign * power);
    q.dimension = q.dimension * it->second.dimension.power(sign * power);
    // The exponents of a long product ("m^12*m^12*...") could overflow int; each factor adds at
    // most a few tens, so checking after each keeps them far from the limit.
    for (int e : q.dimension.exponent)
      if (e < -kMaxExponent || e > kMaxExponent)
        throw std::invalid_argument("unit \"" + std::string(unit) + "\" has a dimension with too large a power");
    if (end == unit.size()) break;
    sign = unit[end] == '/' ? -1 : +1;
    pos = end + 1;
  }
  return q;
}

Quantity parse_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  // The number: the longest prefix that parses as a floating-point literal.
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc{} || ptr == s.data())
    throw std::invalid_argument("expected a number followed by a unit, such as \"23 in\"");
  // from_chars reads "inf" and "nan", and a large value times a unit factor can overflow; a
  // scenario value must be a finite number.
  if (!std::isfinite(value)) throw std::invalid_argument("expected a finite number, found \"" + std::string(s) + "\"");
  const std::string_view rest = trim(std::string_view(ptr, std::size_t(s.data() + s.size() - ptr)));
  if (rest.empty()) return {value, dimensions::dimensionless};
  const Quantity unit = parse_unit(rest);
  if (!std::isfinite(value * unit.value_si))
    throw std::invalid_argument("\"" + std::string(s) + "\" is out of range in SI units");
  return {value * unit.value_si, unit.dimension};
}

}  // namespace wheelsoil
