#pragma once
// Three-element viscoelastic soil, the "standard linear solid" of the thesis (model.md 3.2).
//
// Spring E1 in parallel with dashpot eta1, in series with spring E2. Uniaxially
//   sigma + T dsigma/dt = (E1 E2/(E1+E2)) eps + (E2 eta1/(E1+E2)) deps/dt,  T = eta1/(E1+E2),
// i.e. sigma = E2 (eps - I) with the hereditary integral I of hereditary_integral.hpp.
// Plane strain: volumetric strain elastic, deviatoric strain viscoelastic (the thesis ignores the
// time dependence of the volumetric strain):
//   sxx = sxx0 + C11 { exx + nu/(1-nu) eyy - (1-2nu)/(1-nu) (2 Ixx - Iyy)/3 }
//   syy = syy0 + C11 { eyy + nu/(1-nu) exx - (1-2nu)/(1-nu) (2 Iyy - Ixx)/3 }
//   sxy = sxy0 + 2 G (exy - Ixy)
//   szz = szz0 + C12 (exx + eyy) + C11 (1-2nu)/(1-nu) (Ixx + Iyy)/3   (ours: the same split for zz)
// C11, C12 from E2 and nu. With `shear_modulus` given, G is independent of E2 and nu (the
// source's reproduction mode after Pi 1988; not frame-indifferent); otherwise G = E2/(2(1+nu)).
//
// The model is applied in incremental form (stress += increment of the law), which equals the
// total form above to round-off. Unloading (our reading of the thesis's remark that unloading
// "may be modelled by a smaller E2"): while the element's volumetric strain is compressive and
// its magnitude decreases during the step, the whole increment is scaled by unloading_ratio.
#include <optional>
#include <vector>

#include "material/constitutive_model.hpp"
#include "parameters/parameter_key.hpp"
#include "parameters/parameter_values.hpp"

namespace wheelsoil {

struct StandardLinearSolidParameters {
  double e2 = 11.03e6;           // instantaneous Young's modulus E2, Pa (soil A: 1600 psi)
  double poisson_ratio = 0.185;  // nu, -
  std::optional<double> shear_modulus = 2.069e6;  // G, Pa (soil A: 300 psi); nullopt: isotropic
  double e2_over_e1 = 1.0;                        // E2/E1, -
  double e2_over_eta1 = 0.7;                      // E2/eta1, 1/s
  double unloading_ratio = 1.0;                   // E2_unload/E2, in (0, 1]
};

// The [soil] keys of the model (defaults: soil A of the thesis's Table 6.2) and their reading.
std::vector<ParameterKey> standard_linear_solid_keys();
StandardLinearSolidParameters read_standard_linear_solid(const ParameterValues& v);

class StandardLinearSolid final : public ConstitutiveModel {
 public:
  explicit StandardLinearSolid(const StandardLinearSolidParameters& p);
  std::string name() const override { return "sls"; }
  void allocate_history(std::size_t element_count) override;
  void update_stress(const StrainIncrementBlock& block, ElementFields& fields) override;
  double constrained_modulus() const override { return c11_; }
  double shear_modulus() const override { return g_; }
  // Under a constant strain the hereditary integral tends to E2/(E1+E2) eps, so the deviatoric
  // part of every modulus relaxes to the fraction E1/(E1+E2) and the volumetric part stays:
  // C11 -> K + 4/3 G_n E1/(E1+E2), with K = C11 - 4/3 G_n, G_n = C11 (1-2nu)/(2(1-nu)) the
  // shear modulus of the normal terms; G -> G E1/(E1+E2).
  double long_term_constrained_modulus() const override {
    const double gn = c11_ * (1.0 - 2.0 * nu_) / (2.0 * (1.0 - nu_));
    return c11_ - 4.0 / 3.0 * gn * (1.0 - relaxed_fraction());
  }
  double long_term_shear_modulus() const override { return g_ * relaxed_fraction(); }
  double poisson_ratio() const override { return nu_; }
  // The spring E2 at the elastic strain of the stress, and the Kelvin spring E1 at dev(I): its
  // moduli are E1/E2 of E2's (model.md 3.6).
  double stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                       std::size_t begin, std::size_t end) const override;
  // The hereditary integrals I (model.md 3.1), per volume.
  std::vector<StateVariable> state_variables() override {
    return {{"hereditary_xx", history_.data(), RemapKind::per_volume},
            {"hereditary_yy", history_.data() + n_, RemapKind::per_volume},
            {"hereditary_xy", history_.data() + 2 * n_, RemapKind::per_volume}};
  }
  std::size_t history_size() const override { return history_.size(); }
  double* history_data() override { return history_.data(); }

  double relaxation_time() const { return relaxation_time_; }  // T, s
  // Long-term Young's modulus E1 E2/(E1+E2), Pa.
  double relaxed_modulus() const { return e2_ * e1_ / (e1_ + e2_); }
  // E1 / (E1 + E2): the long-term fraction of the deviatoric stiffness.
  double relaxed_fraction() const { return e1_ / (e1_ + e2_); }
  std::vector<std::pair<std::string, double>> derived_quantities() const override {
    return {{"relaxation_time", relaxation_time()}, {"relaxed_modulus", relaxed_modulus()}};
  }

 private:
  double e2_, e1_, nu_, g_, e2_over_eta1_, unloading_ratio_;
  double c11_, c12_, relaxation_time_;
  std::size_t n_ = 0;
  std::vector<double> history_;  // Ixx[n], Iyy[n], Ixy[n]
};

}  // namespace wheelsoil
