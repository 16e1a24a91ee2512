#pragma once
// The [soil] keys shared by the elasto-plastic models (model.md 3.3): the isotropic elastic moduli
// and the Mohr-Coulomb surface parameters, and their reading into the model's parameters.
#include <vector>

#include "material/mohr_coulomb_return.hpp"
#include "material/principal_return.hpp"
#include "scenario/parameter_key.hpp"
#include "scenario/parameter_values.hpp"

namespace wheelsoil {

// Defaults: soil A of the thesis as undrained clay (docs/plastic-soil.md): E = E2 = 1600 psi,
// nu = 0.185, and an undrained strength of its cone index over a cone factor of 15,
// 80 psi / 15 = 36.8 kPa, frictionless (Tresca).
inline constexpr double kSoilAYoungsModulus = 1600.0 * 6894.757293168361;  // Pa
inline constexpr double kSoilAPoisson = 0.185;                     // -
inline constexpr double kSoilAUndrainedStrength = 80.0 * 6894.757293168361 / 15.0;  // Pa

std::vector<ParameterKey> isotropic_elastic_keys();  // E, poisson
// cohesion, friction_angle, dilation_angle (degrees), tension_cutoff (Pa or "apex").
std::vector<ParameterKey> yield_surface_keys();
// K = E / (3 (1 - 2 nu)), G = E / (2 (1 + nu)).
IsotropicModuli isotropic_moduli(double youngs_modulus, double poisson_ratio);
// The surface of the values of yield_surface_keys() (angles in rad; "apex": no cut-off).
MohrCoulombSurface read_yield_surface(const ParameterValues& v);

}  // namespace wheelsoil
