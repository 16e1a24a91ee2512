#pragma once
// The recoverable elastic energy of a soil's current state (model.md 3.6): what its springs would
// give back if every element were unloaded to its initial stress. State-based, so that anything
// that changes the state (a remap) can be measured against the work the forces did.
//
// Spring part, for the elastic strain eps_e = C^-1 (sigma - sigma_0) of an isotropic law (Lame's
// lambda and the shear modulus G_n of the normal stresses, and a shear modulus G of the shear
// stress, which the thesis's soil A gives independently):
//   w = (sigma_0 + (sigma - sigma_0) / 2) : eps_e
// over the xx, yy, zz and (twice) xy components: sigma_0 : eps_e + eps_e : C : eps_e / 2, the
// energy from the initial state of a linear spring prestressed by sigma_0. A viscoelastic soil
// adds what its Kelvin spring E1 holds (standard_linear_solid.hpp).
#include <cstddef>

#include "material/constitutive_model.hpp"

namespace wheelsoil {

struct ElasticModuli {
  double lambda;    // Pa
  double g_normal;  // G of the normal stresses, Pa
  double g_shear;   // G of the shear stress, Pa
  // From a constrained modulus C11, Poisson's ratio and the shear modulus of the shear stress.
  static ElasticModuli of(double c11, double nu, double g_shear) {
    return {c11 * nu / (1.0 - nu), c11 * (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu)), g_shear};
  }
};

// sum over elements [begin, end) of area * w (above), J per unit width.
double elastic_stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                             std::size_t begin, std::size_t end, const ElasticModuli& moduli);

// The energy of a Kelvin spring of shear modulus g (normal deviatoric parts) and g_shear (shear) at
// the deviatoric strain dev(I) of a hereditary integral I: g (d_xx^2 + d_yy^2 + d_zz^2) +
// 2 g_shear I_xy^2 per unit volume, summed with the areas over elements [begin, end). `izz` may be nullptr (I_zz = 0).
double kelvin_spring_energy(const double* ixx, const double* iyy, const double* ixy, const double* izz,
                            const double* area, std::size_t begin, std::size_t end, double g, double g_shear);

}  // namespace wheelsoil
