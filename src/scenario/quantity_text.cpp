#include "scenario/quantity_text.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace wheelsoil {

std::string unit_symbol(const Dimension& d) {
  namespace D = dimensions;
  const std::pair<Dimension, const char*> units[] = {
      {D::dimensionless, ""},        {D::length, "m"},
      {D::mass, "kg"},               {D::time, "s"},
      {D::rate, "1/s"},              {D::velocity, "m/s"},
      {D::acceleration, "m/s^2"},    {D::force, "N"},
      {D::pressure, "Pa"},           {D::density, "kg/m^3"},
      {D::moment_of_inertia, "kg m^2"}, {D::torque, "N m"},
      {D::angle, "rad"},             {D::angular_velocity, "rad/s"},
      {D::area, "m^2"},              {D::volume, "m^3"},
      {D::stiffness, "N/m"}};
  for (const auto& [dim, unit] : units)
    if (dim == d) return unit;
  return d.describe();
}

std::string readable_number(double v) {
  char text[48];
  const double a = std::abs(v);
  if (v == 0.0 || (a >= 1e-4 && a < 1e6)) {
    std::snprintf(text, sizeof text, "%.4g", v);
    // %.4g writes 1.2e+05 above 9999.5: such a number is written out, rounded to an integer.
    if (std::string(text).find('e') != std::string::npos) std::snprintf(text, sizeof text, "%.0f", v);
  } else {
    std::snprintf(text, sizeof text, "%.4g", v);
  }
  return text;
}

std::string readable_with_unit(double si, const std::string& unit) {
  if (unit.empty()) return readable_number(si);
  if (unit == "Pa" || unit == "N") {
    const char* prefixes[] = {"", "k", "M", "G"};
    int k = 0;
    while (k < 3 && std::abs(si) >= 1000.0) si /= 1000.0, ++k;
    return readable_number(si) + " " + prefixes[k] + unit;
  }
  return readable_number(si) + " " + unit;
}

std::string readable_quantity(double si, const Dimension& d) { return readable_with_unit(si, unit_symbol(d)); }

}  // namespace wheelsoil
