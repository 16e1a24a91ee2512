#pragma once
// Linear elastic plane-strain soil (model.md 3.1), in incremental form:
// d(sxx) = C11 dexx + C12 deyy, d(syy) = C12 dexx + C11 deyy, d(sxy) = 2 G dexy,
// d(szz) = nu (d(sxx) + d(syy)). With small strain the sum of increments is the total law of 3.1.
#include "material/constitutive_model.hpp"
#include "material/soil_a_defaults.hpp"

namespace wheelsoil {

// The plane-strain law of model.md 3.1 from E and nu, and its increment for one element (shared by
// the linear elastic soil and the elastic trial of the elasto-plastic ones).
struct PlaneStrainElasticity {
  double nu = 0.0, c11 = 0.0, c12 = 0.0, g = 0.0;
  PlaneStrainElasticity() = default;
  PlaneStrainElasticity(double youngs_modulus, double poisson_ratio)
      : nu(poisson_ratio),
        c11(youngs_modulus * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu))),
        c12(youngs_modulus * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))),
        g(youngs_modulus / (2.0 * (1.0 + nu))) {}
  void add_increment(ElementFields& f, std::size_t e, double dexx, double deyy, double dexy) const {
    const double dsxx = c11 * dexx + c12 * deyy, dsyy = c12 * dexx + c11 * deyy;
    f.sxx[e] += dsxx;
    f.syy[e] += dsyy;
    f.sxy[e] += 2.0 * g * dexy;
    f.szz[e] += nu * (dsxx + dsyy);
  }
};

struct LinearElasticParameters {
  double youngs_modulus = kSoilAYoungsModulus;  // E, Pa
  double poisson_ratio = kSoilAPoisson;         // nu, -, in (-1, 0.5)
};

class LinearElastic final : public ConstitutiveModel {
 public:
  explicit LinearElastic(const LinearElasticParameters& p);
  std::string name() const override { return "elastic"; }
  void allocate_history(std::size_t) override {}
  void update_stress(const StrainIncrementBlock& block, ElementFields& fields) override;
  double constrained_modulus() const override { return law_.c11; }
  double shear_modulus() const override { return law_.g; }
  double poisson_ratio() const override { return law_.nu; }
  std::size_t history_size() const override { return 0; }
  double* history_data() override { return nullptr; }

 private:
  PlaneStrainElasticity law_;
};

}  // namespace wheelsoil
