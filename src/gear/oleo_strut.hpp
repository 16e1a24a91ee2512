#pragma once
// The oleo-pneumatic strut law (docs/model.md 5.5; Milwitzky and Cook, NACA Report 1154): the force
// with which the strut pushes its two masses apart at stroke s (compression positive) and stroke
// rate s_dot. Pure functions of the parameters: no state, no I/O.
//   air:     F_a = A_a p_0 (V_0 / (V_0 - A_a s))^n        (s clamped to [0, stroke])
//   orifice: F_h = rho_o A_h^3 s_dot |s_dot| / (2 C_d^2 A_n^2)
//   stops:   F_e = k_e s (s < 0, top-out: the extended strut carries tension and holds its
//            preload A_a p_0 within a deflection of A_a p_0 / k_e) and k_e (s - stroke) beyond
//            the stroke (bottoming).
#include "gear/gear_parameters.hpp"

namespace wheelsoil {

struct StrutForce {
  double air = 0.0, orifice = 0.0, stop = 0.0;  // N
  double total() const { return air + orifice + stop; }
};

class OleoStrut {
 public:
  // Throws std::invalid_argument for a parameter outside its range (the scenario reader checks
  // them first, with file and key).
  explicit OleoStrut(const StrutParameters& p);

  StrutForce force(double stroke, double stroke_rate) const;
  // dF/ds at s (air spring or stop), N/m, and dF/ds_dot at s_dot (orifice), N s/m: the explicit
  // stability limit of the strut.
  double stiffness(double stroke) const;
  double damping(double stroke_rate) const;
  double preload() const { return p_.preload(); }
  const StrutParameters& parameters() const { return p_; }

 private:
  StrutParameters p_;
  double orifice_coefficient_;  // rho_o A_h^3 / (2 C_d^2 A_n^2), N s^2/m^2
};

}  // namespace wheelsoil
