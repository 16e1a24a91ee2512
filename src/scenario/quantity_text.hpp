#pragma once
// Quantities as a reader takes them in (`wheelsoil info`): the SI symbol of a dimension, and a
// value with four significant digits in its SI unit, pressures and forces with the prefix that
// keeps the number between 1 and 1000 ("11.03 MPa", "36.77 kPa", "0.5842 m").
#include <string>

#include "parameters/units.hpp"

namespace wheelsoil {

// "Pa", "m/s", "kg m^2"; "" for a dimensionless quantity; the exponents for any other.
std::string unit_symbol(const Dimension& d);
// Four significant digits, no exponent for 1e-4 <= |v| < 1e6 ("0.185", "42.4", "1.2e+07").
std::string readable_number(double v);
// readable_number in the SI unit `unit` (unit_symbol), with a prefix for "Pa" and "N".
std::string readable_with_unit(double si, const std::string& unit);
// readable_with_unit in the dimension's unit.
std::string readable_quantity(double si, const Dimension& d);

}  // namespace wheelsoil
