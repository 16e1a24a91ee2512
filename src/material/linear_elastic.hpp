#pragma once
// Linear elastic plane-strain soil (model.md 3.1), in incremental form:
// d(sxx) = C11 dexx + C12 deyy, d(syy) = C12 dexx + C11 deyy, d(sxy) = 2 G dexy,
// d(szz) = nu (d(sxx) + d(syy)). With small strain the sum of increments is the total law of 3.1.
#include "material/constitutive_model.hpp"

namespace wheelsoil {

struct LinearElasticParameters {
  double youngs_modulus = 11.03e6;  // E, Pa
  double poisson_ratio = 0.185;     // nu, -, in (-1, 0.5)
};

class LinearElastic final : public ConstitutiveModel {
 public:
  explicit LinearElastic(const LinearElasticParameters& p);
  std::string name() const override { return "elastic"; }
  void allocate_history(std::size_t) override {}
  void update_stress(const StrainIncrementBlock& block, ElementFields& fields) override;
  double constrained_modulus() const override { return c11_; }
  double shear_modulus() const override { return g_; }
  double poisson_ratio() const override { return nu_; }
  std::size_t history_size() const override { return 0; }
  double* history_data() override { return nullptr; }

 private:
  double nu_, c11_, c12_, g_;
};

}  // namespace wheelsoil
