#include "material/stored_energy.hpp"

namespace wheelsoil {

double elastic_stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                             std::size_t begin, std::size_t end, const ElasticModuli& m) {
  // Young's modulus and Poisson's ratio of the normal part.
  const double g = m.g_normal;
  const double young = g * (3.0 * m.lambda + 2.0 * g) / (m.lambda + g);
  const double nu = m.lambda / (2.0 * (m.lambda + g));
  double total = 0.0;
  for (std::size_t e = begin; e < end; ++e) {
    const double dxx = f.sxx[e] - s0.sxx[e], dyy = f.syy[e] - s0.syy[e];
    const double dzz = f.szz[e] - s0.szz[e], dxy = f.sxy[e] - s0.sxy[e];
    const double exx = (dxx - nu * (dyy + dzz)) / young;
    const double eyy = (dyy - nu * (dxx + dzz)) / young;
    const double ezz = (dzz - nu * (dxx + dyy)) / young;
    const double exy = dxy / (2.0 * m.g_shear);
    const double w = (s0.sxx[e] + 0.5 * dxx) * exx + (s0.syy[e] + 0.5 * dyy) * eyy + (s0.szz[e] + 0.5 * dzz) * ezz +
                     2.0 * (s0.sxy[e] + 0.5 * dxy) * exy;
    total += area[e] * w;
  }
  return total;
}

double kelvin_spring_energy(const double* ixx, const double* iyy, const double* ixy, const double* izz,
                            const double* area, std::size_t begin, std::size_t end, double g, double g_shear) {
  double total = 0.0;
  for (std::size_t e = begin; e < end; ++e) {
    const double zz = izz ? izz[e] : 0.0;
    const double mean = (ixx[e] + iyy[e] + zz) / 3.0;
    const double dxx = ixx[e] - mean, dyy = iyy[e] - mean, dzz = zz - mean;
    total += area[e] * (g * (dxx * dxx + dyy * dyy + dzz * dzz) + 2.0 * g_shear * ixy[e] * ixy[e]);
  }
  return total;
}

double ConstitutiveModel::stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                                       std::size_t begin, std::size_t end) const {
  return elastic_stored_energy(f, s0, area, begin, end,
                               ElasticModuli::of(constrained_modulus(), poisson_ratio(), shear_modulus()));
}

}  // namespace wheelsoil
