#include "material/standard_linear_solid.hpp"

#include <stdexcept>

#include "material/hereditary_integral.hpp"
#include "material/incremental_rotation.hpp"
#include "material/model_registry.hpp"
#include "material/soil_a_defaults.hpp"
#include "material/stored_energy.hpp"
#include "platform/multiversion.hpp"

namespace wheelsoil {

StandardLinearSolid::StandardLinearSolid(const StandardLinearSolidParameters& p)
    : e2_(p.e2),
      e1_(p.e2 / p.e2_over_e1),
      nu_(p.poisson_ratio),
      e2_over_eta1_(p.e2_over_eta1),
      unloading_ratio_(p.unloading_ratio) {
  if (!(e2_ > 0.0)) throw std::invalid_argument("E2 must be positive");
  if (!(nu_ > -1.0 && nu_ < 0.5))
    throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5)");
  if (!(p.e2_over_e1 > 0.0)) throw std::invalid_argument("E2/E1 must be positive");
  if (!(e2_over_eta1_ > 0.0)) throw std::invalid_argument("E2/eta1 must be positive");
  if (!(unloading_ratio_ > 0.0 && unloading_ratio_ <= 1.0))
    throw std::invalid_argument("unloading_ratio must lie in (0, 1]");
  g_ = p.shear_modulus ? *p.shear_modulus : e2_ / (2.0 * (1.0 + nu_));
  if (!(g_ > 0.0)) throw std::invalid_argument("shear modulus must be positive");
  c11_ = e2_ * (1.0 - nu_) / ((1.0 + nu_) * (1.0 - 2.0 * nu_));
  c12_ = e2_ * nu_ / ((1.0 + nu_) * (1.0 - 2.0 * nu_));
  const double eta1 = e2_ / e2_over_eta1_;
  relaxation_time_ = eta1 / (e1_ + e2_);  // (2.44)
}

void StandardLinearSolid::allocate_history(std::size_t element_count) {
  n_ = element_count;
  history_.assign(3 * n_, 0.0);
}

namespace {

// The three-element update of one block (model.md 3.2); kRotate: the updated-Lagrangian rotation
// of the history tensor. The loop body is one element's update; WHEELSOIL_INDEPENDENT_ITERATIONS
// states that the elements are independent. The unloading factor is applied as a product with 1 or
// unloading_ratio (x * 1 is x exactly).
template <bool kRotate>
[[gnu::always_inline]] inline void advance_block(const StrainIncrementBlock& b, ElementFields& f,
                                                 double* ixx, double* iyy, double* ixy,
                                                 const HereditaryStep step, double c11, double c12,
                                                 double g, double nu, double unloading_ratio) {
  const double a = nu / (1.0 - nu);
  const double deviatoric = c11 * (1.0 - 2.0 * nu) / (1.0 - nu);  // = E2/(1+nu), "2 G" of normals
  const double shear_part = (1.0 - 2.0 * nu) / (1.0 - nu);
  const std::size_t e0 = b.begin, n = b.end - b.begin;
  double* exx = f.exx + e0;
  double* eyy = f.eyy + e0;
  double* exy = f.exy + e0;
  double* sxx = f.sxx + e0;
  double* syy = f.syy + e0;
  double* sxy = f.sxy + e0;
  double* szz = f.szz + e0;
  ixx += e0, iyy += e0, ixy += e0;
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < n; ++k) {
    double hxx = ixx[k], hyy = iyy[k], hxy = ixy[k];
    if constexpr (kRotate)  // objective rotation of the history tensor (incremental_rotation.hpp)
      IncrementalRotation(b.spin_dt[k]).tensor(hxx, hyy, hxy);
    const double nxx = step.advance(hxx, exx[k] - b.dexx[k], exx[k]);
    const double nyy = step.advance(hyy, eyy[k] - b.deyy[k], eyy[k]);
    const double nxy = step.advance(hxy, exy[k] - b.dexy[k], exy[k]);
    const double dixx = nxx - hxx, diyy = nyy - hyy, dixy = nxy - hxy;
    ixx[k] = nxx;
    iyy[k] = nyy;
    ixy[k] = nxy;
    const double dsxx = c11 * (b.dexx[k] + a * b.deyy[k] - shear_part * (2.0 * dixx - diyy) / 3.0);
    const double dsyy = c11 * (b.deyy[k] + a * b.dexx[k] - shear_part * (2.0 * diyy - dixx) / 3.0);
    const double dsxy = 2.0 * g * (b.dexy[k] - dixy);
    const double dszz = c12 * (b.dexx[k] + b.deyy[k]) + deviatoric * (dixx + diyy) / 3.0;
    const double ev_new = exx[k] + eyy[k];
    const double dev = b.dexx[k] + b.deyy[k];
    // Compressive and decreasing in magnitude: unloading.
    const double r = (ev_new < 0.0 && dev > 0.0) ? unloading_ratio : 1.0;
    sxx[k] += dsxx * r;
    syy[k] += dsyy * r;
    sxy[k] += dsxy * r;
    szz[k] += dszz * r;
  }
}

WHEELSOIL_MULTIVERSION
void advance_standard_linear_solid(const StrainIncrementBlock& b, ElementFields& f, double* history,
                                   std::size_t elements, const HereditaryStep step, double c11,
                                   double c12, double g, double nu, double unloading_ratio) {
  double* ixx = history;
  double* iyy = ixx + elements;
  double* ixy = iyy + elements;
  if (b.spin_dt)
    advance_block<true>(b, f, ixx, iyy, ixy, step, c11, c12, g, nu, unloading_ratio);
  else
    advance_block<false>(b, f, ixx, iyy, ixy, step, c11, c12, g, nu, unloading_ratio);
}

}  // namespace

void StandardLinearSolid::update_stress(const StrainIncrementBlock& b, ElementFields& f) {
  advance_standard_linear_solid(b, f, history_.data(), n_,
                                HereditaryStep(b.dt, relaxation_time_, e2_over_eta1_), c11_, c12_,
                                g_, nu_, unloading_ratio_);
}

double StandardLinearSolid::stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                                         std::size_t begin, std::size_t end) const {
  const double g_normal = c11_ * (1.0 - 2.0 * nu_) / (2.0 * (1.0 - nu_)), kelvin = e1_ / e2_;
  const double* i = history_.data();
  return ConstitutiveModel::stored_energy(f, s0, area, begin, end) +
         kelvin_spring_energy(i, i + n_, i + 2 * n_, nullptr, area, begin, end, kelvin * g_normal, kelvin * g_);
}

namespace {

std::unique_ptr<ConstitutiveModel> make_standard_linear_solid(const ParameterValues& v) {
  return std::make_unique<StandardLinearSolid>(read_standard_linear_solid(v));
}

}  // namespace

// `shear_modulus` holds G in Pa, or the word "isotropic" for G = E2 / (2 (1 + nu)).
StandardLinearSolidParameters read_standard_linear_solid(const ParameterValues& v) {
  const bool isotropic = v.is_word("shear_modulus", "isotropic");
  return StandardLinearSolidParameters{
      .e2 = v.number("E2"),
      .poisson_ratio = v.number("poisson"),
      .shear_modulus = isotropic ? std::nullopt : std::optional<double>(v.number("shear_modulus")),
      .e2_over_e1 = v.number("E2_over_E1"),
      .e2_over_eta1 = v.number("E2_over_eta1"),
      .unloading_ratio = v.number("unloading_ratio")};
}

std::vector<ParameterKey> standard_linear_solid_keys() {
  namespace D = dimensions;
  const StandardLinearSolidParameters soil_a;
  return {
      {.name = "E2",
       .dimension = D::pressure,
       .fallback = kSoilAYoungsModulus,
       .range = Range::positive(),
       .doc = "instantaneous Young's modulus E2 (soil A: 1600 psi)"},
      {.name = "poisson",
       .fallback = soil_a.poisson_ratio,
       .range = Range{-1.0, 0.5, false, false},
       .doc = "Poisson's ratio nu"},
      {.name = "shear_modulus",
       .dimension = D::pressure,
       .fallback = 300.0 * kPsiInPascal,
       .range = Range::positive(),
       .doc = "shear modulus G (soil A's measured 300 psi); \"isotropic\": G = E2 / (2 (1 + nu))",
       .words = {"isotropic"}},
      {.name = "E2_over_E1",
       .fallback = soil_a.e2_over_e1,
       .range = Range::positive(),
       .doc = "ratio of the two spring moduli E2/E1"},
      {.name = "E2_over_eta1",
       .dimension = D::rate,
       .fallback = soil_a.e2_over_eta1,
       .range = Range::positive(),
       .doc = "E2/eta1, the inverse relaxation time scale"},
      {.name = "unloading_ratio",
       .fallback = soil_a.unloading_ratio,
       .range = Range{0.0, 1.0, false, true},
       .doc = "unloading modulus / loading modulus"},
  };
}

namespace {

// soil.model = "sls" and its [soil] keys; the defaults are soil A of Table 6.2.
const ConstitutiveModelRegistrar registrar{
    {.info = {.name = "sls",
              .doc =
                  "the thesis's three-element viscoelastic soil: spring E2 in series with spring "
                  "E1 parallel to dashpot eta1 (model.md 3.2)",
              .keys = standard_linear_solid_keys()},
     .make = make_standard_linear_solid}};

}  // namespace

}  // namespace wheelsoil
