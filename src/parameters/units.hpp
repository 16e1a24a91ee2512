#pragma once
// Physical quantities written with units in scenario files (docs/model.md 9): "23 in", "9300 lbf",
// "80 psi", "95 mph", "13.9 deg", "0.000114 lbf*s^2/in^4". A unit expression is a product of
// unit symbols with optional integer powers, joined by '*' or '/', e.g. "kg*m^2", "N*s/m".
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace wheelsoil {

// Exponents of mass, length, time and plane angle.
struct Dimension {
  std::array<int, 4> exponent{0, 0, 0, 0};
  bool operator==(const Dimension&) const = default;
  Dimension operator*(const Dimension& o) const;
  Dimension power(int p) const;
  std::string describe() const;  // e.g. "kg*m^-1*s^-2"
};

namespace dimensions {
inline constexpr Dimension make(int m, int l, int t, int a = 0) { return Dimension{{m, l, t, a}}; }
inline constexpr Dimension dimensionless = make(0, 0, 0);
inline constexpr Dimension length = make(0, 1, 0);
inline constexpr Dimension mass = make(1, 0, 0);
inline constexpr Dimension time = make(0, 0, 1);
inline constexpr Dimension rate = make(0, 0, -1);  // 1/s
inline constexpr Dimension velocity = make(0, 1, -1);
inline constexpr Dimension acceleration = make(0, 1, -2);
inline constexpr Dimension force = make(1, 1, -2);
inline constexpr Dimension pressure = make(1, -1, -2);
inline constexpr Dimension density = make(1, -3, 0);
inline constexpr Dimension moment_of_inertia = make(1, 2, 0);
inline constexpr Dimension torque = make(1, 2, -2);
inline constexpr Dimension angle = make(0, 0, 0, 1);
inline constexpr Dimension angular_velocity = make(0, 0, -1, 1);
inline constexpr Dimension area = make(0, 2, 0);
inline constexpr Dimension volume = make(0, 3, 0);
inline constexpr Dimension stiffness = make(1, 0, -2);  // N/m
}  // namespace dimensions

// Human name of a dimension for messages ("a length", "a pressure", ...).
std::string dimension_name(const Dimension& d);

struct Quantity {
  double value_si;  // value in SI units (radians for angles); not `si_value`, a macro of <signal.h>
  Dimension dimension;
};

// Parses "<number> <unit expression>". Throws std::invalid_argument with a message that says what
// was wrong (unknown unit symbol, malformed number).
Quantity parse_quantity(std::string_view text);
// Scale factor to SI and dimension of a unit expression such as "lbf*s^2/in^4".
Quantity parse_unit(std::string_view unit);

}  // namespace wheelsoil
