#include "material/sls_mohr_coulomb.hpp"

#include <stdexcept>

#include "material/hereditary_integral.hpp"
#include "material/incremental_rotation.hpp"
#include "material/model_registry.hpp"
#include "material/stored_energy.hpp"
#include "material/yield_surface_keys.hpp"

namespace wheelsoil {

namespace {

IsotropicModuli sls_moduli(const StandardLinearSolidParameters& p) {
  if (!(p.e2 > 0.0)) throw std::invalid_argument("E2 must be positive");
  if (!(p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5))
    throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5)");
  IsotropicModuli m = isotropic_moduli(p.e2, p.poisson_ratio);
  if (p.shear_modulus) m.shear = *p.shear_modulus;
  return m;
}

}  // namespace

SlsMohrCoulomb::SlsMohrCoulomb(const StandardLinearSolidParameters& p, const MohrCoulombSurface& s)
    : nu_(p.poisson_ratio),
      e2_over_eta1_(p.e2_over_eta1),
      unloading_ratio_(p.unloading_ratio),
      moduli_(sls_moduli(p)),
      surface_(s),
      instantaneous_return_(s, moduli_) {
  const StandardLinearSolid checked(p);  // the viscoelastic part's own checks
  relaxation_time_ = checked.relaxation_time();
  relaxed_fraction_ = checked.relaxed_fraction();
}

void SlsMohrCoulomb::allocate_history(std::size_t element_count) {
  n_ = element_count;
  history_.assign((4 + PlasticState::kArrays) * n_, 0.0);
  plastic_.bind(history_.data() + 4 * n_, n_);
}

double SlsMohrCoulomb::stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                                    std::size_t begin, std::size_t end) const {
  const double kelvin = relaxed_fraction_ / (1.0 - relaxed_fraction_);  // E1 / E2
  const double* i = history_.data();
  // K and G as the law takes them (a numeric shear_modulus is not E2's and nu's).
  const double g = moduli_.shear;
  return elastic_stored_energy(f, s0, area, begin, end, {moduli_.bulk - 2.0 * g / 3.0, g, g}) +
         kelvin_spring_energy(i, i + n_, i + 2 * n_, i + 3 * n_, area, begin, end, kelvin * moduli_.shear,
                              kelvin * moduli_.shear);
}

void SlsMohrCoulomb::update_stress(const StrainIncrementBlock& b, ElementFields& f) {
  const HereditaryStep step(b.dt, relaxation_time_, e2_over_eta1_);
  const double h = step.half_gain, k = moduli_.bulk, g2 = 2.0 * moduli_.shear;
  const MohrCoulombReturn surface(surface_, {k, moduli_.shear * (1.0 - h)});
  double* integral[4] = {history_.data(), history_.data() + n_, history_.data() + 2 * n_,
                         history_.data() + 3 * n_};
  for (std::size_t q = 0, e = b.begin; e < b.end; ++q, ++e) {
    double hist[4] = {integral[0][e], integral[1][e], integral[2][e], integral[3][e]};
    if (b.spin_dt) {  // objective rotation of the tensor-valued history (as in `sls`)
      IncrementalRotation(b.spin_dt[q]).tensor(hist[0], hist[1], hist[2]);
      plastic_.rotate(e, b.spin_dt[q]);
    }
    const double de[4] = {b.dexx[q], b.deyy[q], b.dexy[q], 0.0};
    const double total_new[4] = {f.exx[e], f.eyy[e], f.exy[e], 0.0};
    double di[4];
    for (int c = 0; c < 4; ++c) {
      const double elastic_new = total_new[c] - plastic_.plastic_strain(c)[e];
      const double next = step.advance(hist[c], elastic_new - de[c], elastic_new);
      di[c] = next - hist[c];
      integral[c][e] = next;
    }
    // Trial increment K tr(de) 1 + 2G dev(de - dI) (de_zz = 0).
    const double x[4] = {de[0] - di[0], de[1] - di[1], de[2] - di[2], de[3] - di[3]};
    const double mean_x = (x[0] + x[1] + x[3]) / 3.0, bulk = k * (de[0] + de[1]);
    double ds[4] = {bulk + g2 * (x[0] - mean_x), bulk + g2 * (x[1] - mean_x), g2 * x[2],
                    bulk + g2 * (x[3] - mean_x)};
    if (f.exx[e] + f.eyy[e] < 0.0 && de[0] + de[1] > 0.0)  // unloading (as in `sls`)
      for (double& v : ds) v *= unloading_ratio_;
    f.sxx[e] += ds[0], f.syy[e] += ds[1], f.sxy[e] += ds[2], f.szz[e] += ds[3];
  }
  // The return of the elements that may yield; a return's plastic strain leaves the Kelvin
  // element's history (an elastic element's dp = 0 would leave it as it is).
  plastic_.return_block(surface, f, b.begin, b.end, b.area, [&](std::size_t e, const PlaneTensor& dp) {
    integral[0][e] -= h * dp.xx, integral[1][e] -= h * dp.yy, integral[2][e] -= h * dp.xy;
    integral[3][e] -= h * dp.zz;
  });
}

std::size_t SlsMohrCoulomb::admit_initial_stress(ElementFields& f, std::size_t count) {
  initially_yielded_ = 0;
  for (std::size_t e = 0; e < count; ++e)
    initially_yielded_ += PlasticState::admit(instantaneous_return_, f, e) ? 1 : 0;
  return initially_yielded_;
}

std::size_t SlsMohrCoulomb::return_to_yield_surface(ElementFields& f, std::size_t begin, std::size_t end) {
  std::size_t moved = 0;
  for (std::size_t e = begin; e < end; ++e) moved += PlasticState::admit(instantaneous_return_, f, e) ? 1 : 0;
  return moved;
}

std::vector<std::pair<std::string, double>> SlsMohrCoulomb::derived_quantities() const {
  std::vector<std::pair<std::string, double>> q{{"relaxation_time", relaxation_time_}};
  if (instantaneous_return_.has_apex())
    q.emplace_back("apex_stress", instantaneous_return_.apex_stress());
  q.emplace_back("initially_yielded_elements", double(initially_yielded_));
  return q;
}

namespace {

std::unique_ptr<ConstitutiveModel> make_sls_mohr_coulomb(const ParameterValues& v) {
  return std::make_unique<SlsMohrCoulomb>(read_standard_linear_solid(v), read_yield_surface(v));
}

std::vector<ParameterKey> sls_mohr_coulomb_keys() {
  std::vector<ParameterKey> keys = standard_linear_solid_keys();
  for (ParameterKey& k : keys)
    if (k.name == "shear_modulus") {
      k.default_word = "isotropic";
      k.doc = "shear modulus G; \"isotropic\": G = E2 / (2 (1 + nu)) (the bulk modulus is "
              "E2 / (3 (1 - 2 nu)) either way)";
    }
  for (ParameterKey& k : yield_surface_keys()) keys.push_back(std::move(k));
  return keys;
}

const ConstitutiveModelRegistrar registrar{
    {.info = {.name = "sls-mohr-coulomb",
              .doc = "the thesis's three-element viscoelastic soil as the elastic part of "
                     "perfectly plastic Mohr-Coulomb (model.md 3.3.4)",
              .keys = sls_mohr_coulomb_keys()},
     .make = make_sls_mohr_coulomb}};

}  // namespace

std::vector<StateVariable> SlsMohrCoulomb::state_variables() {
  // The hereditary integrals I (model.md 3.2) per volume, then the plastic state.
  std::vector<StateVariable> v{{"hereditary_xx", history_.data(), RemapKind::per_volume},
                               {"hereditary_yy", history_.data() + n_, RemapKind::per_volume},
                               {"hereditary_xy", history_.data() + 2 * n_, RemapKind::per_volume},
                               {"hereditary_zz", history_.data() + 3 * n_, RemapKind::per_volume}};
  for (const StateVariable& p : plastic_.variables()) v.push_back(p);
  return v;
}

}  // namespace wheelsoil
