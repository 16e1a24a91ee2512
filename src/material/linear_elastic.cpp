#include "material/linear_elastic.hpp"

#include <stdexcept>

namespace wheelsoil {

LinearElastic::LinearElastic(const LinearElasticParameters& p) : nu_(p.poisson_ratio) {
  if (!(p.youngs_modulus > 0.0)) throw std::invalid_argument("Young's modulus must be positive");
  if (!(nu_ > -1.0 && nu_ < 0.5)) throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5)");
  const double e = p.youngs_modulus;
  c11_ = e * (1.0 - nu_) / ((1.0 + nu_) * (1.0 - 2.0 * nu_));
  c12_ = e * nu_ / ((1.0 + nu_) * (1.0 - 2.0 * nu_));
  g_ = e / (2.0 * (1.0 + nu_));
}

void LinearElastic::update_stress(const StrainIncrementBlock& b, ElementFields& f) {
  for (std::size_t k = 0, e = b.begin; e < b.end; ++k, ++e) {
    const double dsxx = c11_ * b.dexx[k] + c12_ * b.deyy[k];
    const double dsyy = c12_ * b.dexx[k] + c11_ * b.deyy[k];
    f.sxx[e] += dsxx;
    f.syy[e] += dsyy;
    f.sxy[e] += 2.0 * g_ * b.dexy[k];
    f.szz[e] += nu_ * (dsxx + dsyy);
  }
}

}  // namespace wheelsoil
