#include "material/modified_cam_clay.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "material/model_registry.hpp"
#include "material/soil_a_defaults.hpp"
#include "parameters/parameter_values.hpp"

namespace wheelsoil {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// M of the triaxial compression meridian for a critical-state friction angle (Wood 1990, 4.2):
// M = 6 sin(phi) / (3 - sin(phi)).
double critical_state_ratio(double phi) { return 6.0 * std::sin(phi) / (3.0 - std::sin(phi)); }

// The defaults: a clay standing in for soil A (docs/compacting-soil.md). lambda, kappa and the
// critical-state angle of a lean clay (Wood 1990, table 3.2 range; kappa = lambda / 5); the void
// ratio of soil A's 1218 kg/m^3 as a dry density with G_s = 2.65; a preconsolidation whose
// ellipse reaches soil A's Tresca strength at its top, M p_c / 2 = 2 c_u.
constexpr double kLambda = 0.12, kKappa = 0.024, kFrictionAngle = 25.0 * kDeg;
constexpr double kVoidRatio = 2650.0 / 1218.0 - 1.0;
const double kPreconsolidation = 4.0 * kSoilAUndrainedStrength / critical_state_ratio(kFrictionAngle);

// The energy of the volumetric spring per volume up to p along the unloading line: kappa/v p above
// p_min, kappa/v (p_min / 2 + p^2 / (2 p_min)) on the linear law below it (one constant apart).
double volumetric_energy(const CamClayParameters& m, double p, double v) {
  const double pm = m.minimum_pressure;
  return m.kappa / v * (p >= pm ? p : 0.5 * pm + 0.5 * p * p / pm);
}

}  // namespace

ModifiedCamClay::ModifiedCamClay(const ModifiedCamClayParameters& p) : p_(p) {
  if (!(p.law.kappa < p.law.lambda))
    throw ParameterError("kappa", "below lambda (" + std::to_string(p.law.lambda) +
                                      ": the virgin line is steeper than the unloading line)",
                         std::to_string(p.law.kappa));
  reference_ = cam_clay_moduli(p_.law, std::max(p_.preconsolidation_pressure, p_.law.minimum_pressure),
                               1.0 + p_.initial_void_ratio);
}

void ModifiedCamClay::allocate_history(std::size_t element_count) {
  n_ = element_count;
  history_.assign((PlasticState::kArrays + 3) * n_, 0.0);
  plastic_.bind(history_.data(), n_);
  std::fill_n(specific_volume_data(), n_, 1.0 + p_.initial_void_ratio);
  std::fill_n(preconsolidation_data(), n_, p_.preconsolidation_pressure);
  std::fill_n(step_modulus_data(), n_, constrained_modulus());
}

double ModifiedCamClay::constrained_of(double p, double v) const {
  const CamClayModuli m = cam_clay_moduli(p_.law, p, v);
  return m.bulk + 4.0 * m.shear / 3.0;
}

double ModifiedCamClay::stable_step_modulus() const {
  const double* c = step_modulus_data();
  double largest = 0.0;  // a maximum: the same for any order
  for (std::size_t e = 0; e < n_; ++e) largest = std::max(largest, c[e]);
  return largest;
}

double ModifiedCamClay::step_modulus(double p_start, double p_end, double v) const {
  // The constrained modulus at p_end times the growth of p over the step just taken: the next step,
  // if it compresses as much, stiffens the element as much again, and the stable step must hold
  // for the stiffness it reaches (the exponential law's stiffness grows by e^(v d(eps_v) / kappa)
  // over a step).
  const double pm = p_.law.minimum_pressure;
  const double growth = std::max(1.0, std::max(p_end, pm) / std::max(p_start, pm));
  return constrained_of(std::max(p_end, pm) * growth, v);
}

void ModifiedCamClay::update_stress(const StrainIncrementBlock& b, ElementFields& f) {
  if (b.spin_dt) plastic_.rotate_block(b.begin, b.end, b.spin_dt);
  double* v = specific_volume_data();
  double* pc = preconsolidation_data();
  double* modulus = step_modulus_data();
  for (std::size_t e = b.begin; e < b.end; ++e) {
    const std::size_t k = e - b.begin;
    CamClayPoint a{f.sxx[e], f.syy[e], f.szz[e], f.sxy[e], v[e], pc[e]};
    const CamClayStep step = cam_clay_update(p_.law, a, {b.dexx[k], b.deyy[k], 0.0, b.dexy[k]});
    f.sxx[e] = a.sxx, f.syy[e] = a.syy, f.szz[e] = a.szz, f.sxy[e] = a.sxy;
    v[e] = a.v, pc[e] = a.pc;
    if (step.failed) failed_returns_.fetch_add(1, std::memory_order_relaxed);
    if (step.yielded) {
      const StrainIncrement& d = step.plastic;
      plastic_.book(e, {d.xx, d.yy, d.xy, d.zz}, {a.sxx, a.syy, a.sxy, a.szz}, b.area[e]);
    } else {
      plastic_.set_elastic(e);
    }
    modulus[e] = step_modulus(step.pressure_before, step.pressure_after, a.v);
  }
}

double ModifiedCamClay::stored_energy(const ElementFields& f, const InitialStressFields& s0, const double* area,
                                      std::size_t begin, std::size_t end) const {
  const double* v = specific_volume();
  double total = 0.0;
  for (std::size_t e = begin; e < end; ++e) {
    const StressInvariants now = invariants(f.sxx[e], f.syy[e], f.szz[e], f.sxy[e]);
    const StressInvariants start = invariants(s0.sxx[e], s0.syy[e], s0.szz[e], s0.sxy[e]);
    const double g = cam_clay_moduli(p_.law, now.p, v[e]).shear;
    const double w = volumetric_energy(p_.law, now.p, v[e]) - volumetric_energy(p_.law, start.p, v[e]) +
                     (now.q * now.q - start.q * start.q) / (6.0 * g);
    total += area[e] * w;
  }
  return total;
}

std::vector<StateVariable> ModifiedCamClay::state_variables() {
  // v per mass: the mass-weighted mean of v is the solid's volume over the mass, as the density.
  std::vector<StateVariable> vars = plastic_.variables();
  vars.push_back({"specific_volume", specific_volume_data(), RemapKind::per_mass});
  vars.push_back({"preconsolidation_pressure", preconsolidation_data(), RemapKind::per_volume});
  return vars;
}

std::size_t ModifiedCamClay::admit_initial_stress(ElementFields& f, std::size_t count) {
  const CamClayParameters& m = p_.law;
  double* pc = preconsolidation_data();
  double bulk = 0.0, shear = 0.0;
  initially_moved_ = 0;
  for (std::size_t e = 0; e < count; ++e) {
    StressInvariants s = invariants(f.sxx[e], f.syy[e], f.szz[e], f.sxy[e]);
    if (!(s.p > 0.0)) {  // no tension in a soil without cohesion: the stress-free state
      initially_moved_ += s.p < 0.0 || s.q > 0.0 ? 1 : 0;
      f.sxx[e] = f.syy[e] = f.szz[e] = f.sxy[e] = 0.0;
      s = {0.0, 0.0};
    }
    const double through = s.p > 0.0 ? preconsolidation_through(m, s.p, s.q) : 0.0;
    pc[e] = std::max(p_.preconsolidation_pressure, p_.overconsolidation_ratio * through);
    const CamClayModuli moduli = cam_clay_moduli(m, s.p, 1.0 + p_.initial_void_ratio);
    bulk += moduli.bulk, shear += moduli.shear;
    step_modulus_data()[e] = constrained_of(s.p, 1.0 + p_.initial_void_ratio);
  }
  if (count > 0) reference_ = {bulk / double(count), shear / double(count)};
  return initially_moved_;
}

std::size_t ModifiedCamClay::return_to_yield_surface(ElementFields& f, std::size_t begin, std::size_t end) {
  // A remapped state outside its surface (an average of states on their own surfaces) takes the
  // surface through it: p_c grows, the stress stays (no energy changes hands). A stress with no
  // mean pressure, which no surface holds with a deviator, goes to the stress-free state. Where
  // the remap left p_c or v out of their range (near a corner of the domain, where a swept region
  // can exceed its element), they are repaired: p_c to at least p_min, v to at least 1 (no void
  // ratio below zero).
  double* pc = preconsolidation_data();
  double* v = specific_volume_data();
  const CamClayParameters& m = p_.law;
  std::size_t moved = 0;
  for (std::size_t e = begin; e < end; ++e) {
    const StressInvariants s = invariants(f.sxx[e], f.syy[e], f.szz[e], f.sxy[e]);
    const bool repair = !(pc[e] >= m.minimum_pressure) || !(v[e] >= 1.0);
    if (repair) pc[e] = std::max(pc[e], m.minimum_pressure), v[e] = std::max(v[e], 1.0);
    if (!repair && cam_clay_yield(m, s.p, s.q, pc[e]) <= 0.0) continue;
    ++moved;
    if (s.p > 0.0)
      pc[e] = std::max(pc[e], preconsolidation_through(m, s.p, s.q));
    else
      f.sxx[e] = f.syy[e] = f.szz[e] = f.sxy[e] = 0.0;
  }
  return moved;
}

std::vector<std::pair<std::string, double>> ModifiedCamClay::derived_quantities() const {
  return {{"critical_state_ratio", p_.law.m},
          {"stable_step_constrained_modulus", stable_step_modulus()},
          {"initially_moved_elements", double(initially_moved_)},
          {"failed_returns", double(failed_returns_.load(std::memory_order_relaxed))}};
}

namespace {

std::unique_ptr<ConstitutiveModel> make_modified_cam_clay(const ParameterValues& v) {
  ModifiedCamClayParameters p;
  p.law = {.lambda = v.number("lambda"),
           .kappa = v.number("kappa"),
           .m = critical_state_ratio(v.number("friction_angle")),
           .poisson = v.number("poisson"),
           .shear_modulus = v.is_word("shear_modulus", "poisson") ? 0.0 : v.number("shear_modulus"),
           .minimum_pressure = v.number("minimum_pressure")};
  p.initial_void_ratio = v.number("initial_void_ratio");
  p.preconsolidation_pressure = v.number("preconsolidation_pressure");
  p.overconsolidation_ratio = v.number("overconsolidation_ratio");
  return std::make_unique<ModifiedCamClay>(p);
}

std::vector<ParameterKey> modified_cam_clay_keys() {
  namespace D = dimensions;
  return {{.name = "lambda",
           .fallback = kLambda,
           .range = Range::positive(),
           .doc = "slope lambda of the virgin compression line, e against ln p' (a lean clay)"},
          {.name = "kappa",
           .fallback = kKappa,
           .range = Range::positive(),
           .doc = "slope kappa of the unloading line, e against ln p', below lambda (lambda / 5)"},
          {.name = "friction_angle",
           .dimension = D::angle,
           .fallback = kFrictionAngle,
           .range = Range{0.0, 0.5 * std::numbers::pi, false, false},
           .doc = "critical-state friction angle phi_cs: M = 6 sin(phi) / (3 - sin(phi))",
           .plain_unit = "deg",
           .plain_factor = kDeg},
          {.name = "poisson",
           .fallback = 0.3,
           .range = Range{-1.0, 0.5, false, false},
           .doc = "Poisson's ratio nu, where shear_modulus = \"poisson\" (G = 3 K (1 - 2 nu) / (2 (1 + nu)))"},
          {.name = "shear_modulus",
           .dimension = D::pressure,
           .fallback = 300.0 * kPsiInPascal,
           .range = Range::positive(),
           .doc = "shear modulus G, constant (soil A's 300 psi); \"poisson\": G from K = v p / kappa and "
                  "poisson",
           .words = {"poisson"}},
          {.name = "initial_void_ratio",
           .fallback = kVoidRatio,
           .range = Range::positive(),
           .doc = "void ratio e_0 at the initial state (soil A's density as dry, G_s = 2.65)"},
          {.name = "preconsolidation_pressure",
           .dimension = D::pressure,
           .fallback = kPreconsolidation,
           .range = Range::non_negative(),
           .doc = "least preconsolidation pressure p_c of every element (the soil's own history; "
                  "4 c_u / M of soil A)"},
          {.name = "overconsolidation_ratio",
           .fallback = 1.0,
           .range = Range{1.0, 1e300, true, true},
           .doc = "R: p_c at least R times the p_c of the surface through the initial stress (1: "
                  "normally consolidated)"},
          {.name = "minimum_pressure",
           .dimension = D::pressure,
           .fallback = 1000.0,
           .range = Range::positive(),
           .doc = "p_min: below this mean stress the elastic moduli are those at p_min"}};
}

const ConstitutiveModelRegistrar registrar{
    {.info = {.name = "modified-cam-clay",
              .doc = "modified Cam-clay: a critical-state soil that compacts and dilates, hardening with "
                     "plastic volume change, pressure-dependent elasticity (model.md 3.3.6)",
              .keys = modified_cam_clay_keys()},
     .make = make_modified_cam_clay}};

}  // namespace

}  // namespace wheelsoil
