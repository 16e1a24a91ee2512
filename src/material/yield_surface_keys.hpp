#pragma once
// The [soil] keys shared by the elasto-plastic models (model.md 3.3): the isotropic elastic moduli
// and the Mohr-Coulomb surface parameters, and their reading into the model's parameters.
#include <vector>

#include "material/mohr_coulomb_return.hpp"
#include "material/principal_return.hpp"
#include "material/soil_a_defaults.hpp"
#include "parameters/parameter_key.hpp"
#include "parameters/parameter_values.hpp"

namespace wheelsoil {

std::vector<ParameterKey> isotropic_elastic_keys();  // E, poisson
// cohesion, friction_angle, dilation_angle (degrees), tension_cutoff (Pa or "apex").
std::vector<ParameterKey> yield_surface_keys();
// K = E / (3 (1 - 2 nu)), G = E / (2 (1 + nu)).
IsotropicModuli isotropic_moduli(double youngs_modulus, double poisson_ratio);
// The surface of the values of yield_surface_keys() (angles in rad; "apex": no cut-off).
MohrCoulombSurface read_yield_surface(const ParameterValues& v);

}  // namespace wheelsoil
