#include "gear/oleo_strut.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelsoil {

OleoStrut::OleoStrut(const StrutParameters& p) : p_(p) {
  if (!(p.stroke >= 0.0)) throw std::invalid_argument("strut stroke must be >= 0");
  if (!(p.piston_area > 0.0 && p.air_volume > 0.0 && p.orifice_area > 0.0 && p.oil_area() > 0.0))
    throw std::invalid_argument("strut areas and air volume must be positive");
  if (!(p.air_volume > p.piston_area * p.stroke))
    throw std::invalid_argument("the strut's air volume must exceed piston_area * stroke");
  if (!(p.air_pressure >= 0.0 && p.polytropic_exponent > 0.0 && p.discharge_coefficient > 0.0 &&
        p.oil_density > 0.0 && p.end_stop_stiffness > 0.0))
    throw std::invalid_argument("strut parameter out of range");
  const double cd = p.discharge_coefficient, an = p.orifice_area, ah = p.oil_area();
  orifice_coefficient_ = p.oil_density * ah * ah * ah / (2.0 * cd * cd * an * an);
}

StrutForce OleoStrut::force(double s, double s_dot) const {
  StrutForce f;
  const double compressed = std::clamp(s, 0.0, p_.stroke);
  f.air = p_.preload() * std::pow(p_.air_volume / (p_.air_volume - p_.piston_area * compressed),
                                  p_.polytropic_exponent);
  f.orifice = orifice_coefficient_ * s_dot * std::abs(s_dot);
  if (s < 0.0) f.stop = p_.end_stop_stiffness * s;
  if (s > p_.stroke) f.stop = p_.end_stop_stiffness * (s - p_.stroke);
  return f;
}

double OleoStrut::stiffness(double s) const {
  if (s < 0.0 || s > p_.stroke) return p_.end_stop_stiffness;
  const double v = p_.air_volume - p_.piston_area * s;
  return p_.polytropic_exponent * p_.preload() * std::pow(p_.air_volume / v, p_.polytropic_exponent) *
         p_.piston_area / v;
}

double OleoStrut::damping(double s_dot) const { return 2.0 * orifice_coefficient_ * std::abs(s_dot); }

}  // namespace wheelsoil
