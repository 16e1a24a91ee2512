#pragma once
// The thesis's three-element viscoelastic soil (model.md 3.2) as the elastic part of a perfectly
// plastic Mohr-Coulomb soil (model.md 3.3.4): it keeps the rate effect and adds yield.
//
// Written isotropically in three dimensions for the elastic strain eps_e = eps - eps_p:
//   sigma = sigma_0 + K tr(eps_e) 1 + 2G dev(eps_e - I),
// I the hereditary integral of eps_e (hereditary_integral.hpp), four components (xx, yy, xy and
// zz: the plastic strain has an out-of-plane part, so eps_e,zz = -eps_p,zz is not zero). With no
// yield this is the `sls` model with shear_modulus = "isotropic" (the same increments). Each step:
//   1. trial: I advanced over eps_e -> eps_e + d(eps), sigma_trial = sigma + K tr d(eps) 1 +
//      2G dev(d(eps) - dI) (times unloading_ratio when unloading, as in `sls`);
//   2. return of sigma_trial to the Mohr-Coulomb surface (mohr_coulomb_return.hpp) with the
//      step's instantaneous moduli K and G (1 - h), h = (E2/eta1) dt / 2: the hereditary integral
//      takes h of the step's end strain, so taking d(eps_p) out of eps_e lowers I by h d(eps_p)
//      and the stress by K tr d(eps_p) + 2G (1 - h) dev d(eps_p), which lands it on the surface;
//   3. eps_p += d(eps_p), I -= h d(eps_p).
// A numeric shear_modulus gives G (with K from E2 and nu); the default is "isotropic".
#include <vector>

#include "material/constitutive_model.hpp"
#include "material/mohr_coulomb_return.hpp"
#include "material/plastic_state.hpp"
#include "material/standard_linear_solid.hpp"

namespace wheelsoil {

class SlsMohrCoulomb final : public ConstitutiveModel {
 public:
  // Throws std::invalid_argument for parameters outside their ranges.
  SlsMohrCoulomb(const StandardLinearSolidParameters& elastic, const MohrCoulombSurface& surface);
  std::string name() const override { return "sls-mohr-coulomb"; }
  void allocate_history(std::size_t element_count) override;
  void update_stress(const StrainIncrementBlock& block, ElementFields& fields) override;
  double constrained_modulus() const override { return moduli_.bulk + 4.0 * moduli_.shear / 3.0; }
  double shear_modulus() const override { return moduli_.shear; }
  // The deviatoric part relaxes to E1/(E1+E2) of itself (as in `sls`), the bulk part stays.
  double long_term_constrained_modulus() const override {
    return moduli_.bulk + 4.0 / 3.0 * moduli_.shear * relaxed_fraction_;
  }
  double long_term_shear_modulus() const override { return moduli_.shear * relaxed_fraction_; }
  double poisson_ratio() const override { return nu_; }
  // The spring E2 at the elastic strain of the stress, and the Kelvin spring E1 at dev(I), with
  // E1/E2 of E2's shear modulus (model.md 3.6).
  double stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                       std::size_t begin, std::size_t end) const override;
  std::vector<StateVariable> state_variables() override;
  std::size_t history_size() const override { return history_.size(); }
  double* history_data() override { return history_.data(); }
  const PlasticState* plastic_state() const override { return &plastic_; }
  std::size_t admit_initial_stress(ElementFields& f, std::size_t count) override;
  std::size_t return_to_yield_surface(ElementFields& f, std::size_t begin, std::size_t end) override;
  std::vector<std::pair<std::string, double>> derived_quantities() const override;

 private:
  double nu_, e2_over_eta1_, unloading_ratio_, relaxation_time_, relaxed_fraction_;
  IsotropicModuli moduli_;
  MohrCoulombSurface surface_;
  MohrCoulombReturn instantaneous_return_;  // with the moduli K, G: initial stress, checks
  std::size_t n_ = 0;
  std::vector<double> history_;  // I xx, yy, xy, zz [n each], then the plastic state
  PlasticState plastic_;
  std::size_t initially_yielded_ = 0;
};

}  // namespace wheelsoil
