// The recoverable elastic energy of a model's state (model.md 3.6, material/stored_energy.hpp).
//  - The spring formula: for a state reached by a strain eps from the initial stress sigma_0 of a
//    linear law, w = sigma_0 : eps + eps : C : eps / 2 exactly (an identity: round-off), with an
//    independent shear modulus too, and in plane strain (eps_zz = 0) and out of it.
//  - The viscoelastic soils hold a strain; their stored energy starts as the instantaneous
//    spring's eps : C_2 : eps / 2 and relaxes to the long-term one, eps : C_inf : eps / 2, where
//    the deviatoric moduli are E1/(E1+E2) of the instantaneous ones (model.md 3.2). Held for 30
//    relaxation times the hereditary integral's transient is exp(-30) ~ 1e-13 of it and its
//    trapezoidal rule is exact for a constant strain: tolerance 1e-9. On the way the energy only
//    falls (the dashpot dissipates). For `sls` (an independent G) and `sls-mohr-coulomb` (a
//    numeric shear modulus, whose K comes from E2 and nu), in pure shear and in compression.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "material/sls_mohr_coulomb.hpp"
#include "material/standard_linear_solid.hpp"
#include "material/stored_energy.hpp"
#include "run/simulation.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

// The energy of a linear law C (c11, c12 normal block in plane strain, g for the tensor shear),
// sigma_0 : eps + eps : C : eps / 2 per unit volume.
double spring_energy(double c11, double c12, double g, const std::array<double, 4>& s0, double exx, double eyy,
                     double exy) {
  return s0[0] * exx + s0[1] * eyy + 2.0 * s0[2] * exy +
         0.5 * (c11 * exx * exx + 2.0 * c12 * exx * eyy + c11 * eyy * eyy + 4.0 * g * exy * exy);
}

TEST(StoredEnergy, SpringFormulaIsTheEnergyOfTheLinearLawFromThePrestress) {
  const double e = 20e6, nu = 0.3, c11 = e * (1 - nu) / ((1 + nu) * (1 - 2 * nu)), c12 = e * nu / ((1 + nu) * (1 - 2 * nu));
  for (const double g : {e / (2 * (1 + nu)), 2.0e6}) {  // isotropic, and an independent shear modulus
    const std::array<double, 4> s0{-30e3, -50e3, 4e3, -24e3};  // xx, yy, xy, zz
    const double exx = -2e-3, eyy = 1.5e-3, exy = 0.7e-3;
    // The plane-strain law's stress (eps_zz = 0: szz follows from nu), then the formula.
    double sxx = s0[0] + c11 * exx + c12 * eyy, syy = s0[1] + c12 * exx + c11 * eyy, sxy = s0[2] + 2 * g * exy;
    double szz = s0[3] + nu * (sxx - s0[0] + syy - s0[1]);
    double strain[3] = {exx, eyy, exy};
    ElementFields f{&strain[0], &strain[1], &strain[2], &sxx, &syy, &sxy, &szz};
    const InitialStressFields initial{&s0[0], &s0[1], &s0[2], &s0[3]};
    const double area = 0.37;
    const double w = elastic_stored_energy(f, initial, &area, 0, 1, ElasticModuli::of(c11, nu, g));
    const double expected = area * spring_energy(c11, c12, g, s0, exx, eyy, exy);
    EXPECT_NEAR(w, expected, 1e-12 * std::abs(expected)) << "g = " << g;
  }
}

TEST(StoredEnergy, OutOfPlaneElasticStrainIsCounted) {
  // A uniaxial stress in z alone (an elastic strain eps_zz = s / E, eps_xx = eps_yy = -nu s / E,
  // as plastic flow leaves out of plane): energy s^2 / (2 E).
  const double e = 10e6, nu = 0.25, s = -40e3, area = 1.0;
  const ElasticModuli m{e * nu / ((1 + nu) * (1 - 2 * nu)), e / (2 * (1 + nu)), e / (2 * (1 + nu))};
  double zero = 0.0, szz = s;
  const double none[4] = {0, 0, 0, 0};
  ElementFields f{&zero, &zero, &zero, &zero, &zero, &zero, &szz};
  EXPECT_NEAR(elastic_stored_energy(f, {&none[0], &none[1], &none[2], &none[3]}, &area, 0, 1, m), s * s / (2 * e),
              1e-12 * s * s / e);
}

// One element of a model held at a strain: its stored energy right after the step and after
// `hold` of holding, and whether it ever grew while held.
struct Held {
  double first, relaxed;
  bool monotone = true;
};

Held hold_strain(ConstitutiveModel& model, double exx, double eyy, double exy, double relaxation_time) {
  model.allocate_history(1);
  double strain[3] = {exx, eyy, exy}, stress[4] = {0, 0, 0, 0};
  const double zero[4] = {0, 0, 0, 0};
  ElementFields f{&strain[0], &strain[1], &strain[2], &stress[0], &stress[1], &stress[2], &stress[3]};
  const InitialStressFields s0{&zero[0], &zero[1], &zero[2], &zero[3]};
  const double area = 1.0, dt = relaxation_time / 1000.0;
  double d[3] = {exx, eyy, exy};
  StrainIncrementBlock b{0, 1, &d[0], &d[1], &d[2], nullptr, &area, dt};
  model.update_stress(b, f);
  Held h{model.stored_energy(f, s0, &area, 0, 1), 0.0};
  d[0] = d[1] = d[2] = 0.0;
  double last = h.first;
  for (int step = 0; step < 30000; ++step) {  // 30 relaxation times
    model.update_stress(b, f);
    const double w = model.stored_energy(f, s0, &area, 0, 1);
    h.monotone = h.monotone && w <= last * (1.0 + 1e-14);
    last = w;
  }
  h.relaxed = last;
  return h;
}

// h = (E2/eta1) dt / 2 of hold_strain's step: the share of the strain the hereditary integral takes in it.
double first_step_share(const StandardLinearSolidParameters& p, const StandardLinearSolid& m) {
  return 0.5 * p.e2_over_eta1 * m.relaxation_time() / 1000.0;
}

StandardLinearSolidParameters viscoelastic(std::optional<double> shear) {
  StandardLinearSolidParameters p;
  p.e2 = 12e6, p.poisson_ratio = 0.3, p.shear_modulus = shear, p.e2_over_e1 = 1.5, p.e2_over_eta1 = 50.0;
  return p;
}

TEST(StoredEnergy, ViscoelasticShearRelaxesToTheLongTermSpring) {
  const StandardLinearSolidParameters p = viscoelastic(2.5e6);
  const double relaxed = 1.0 / (1.0 + p.e2_over_e1);  // E1 / (E1 + E2)
  const double exy = 2e-3, g = 2.5e6;
  StandardLinearSolid sls(p);
  SlsMohrCoulomb plastic(p, MohrCoulombSurface{1e9, 0.0, 0.0});  // never yields here
  for (ConstitutiveModel* m : {static_cast<ConstitutiveModel*>(&sls), static_cast<ConstitutiveModel*>(&plastic)}) {
    const Held h = hold_strain(*m, 0.0, 0.0, exy, sls.relaxation_time());
    // Instantaneous: 2 G exy^2, less what the first step's dashpot took: I = h eps after it, with
    // h = (E2/eta1) dt / 2 (3e-4 here), lowers the spring's strain by h and its energy by 2 h.
    EXPECT_NEAR(h.first, 2.0 * g * exy * exy, 2.5 * first_step_share(p, sls) * 2.0 * g * exy * exy) << m->name();
    EXPECT_NEAR(h.relaxed, 2.0 * g * relaxed * exy * exy, 1e-9 * 2.0 * g * exy * exy) << m->name();
    EXPECT_TRUE(h.monotone) << m->name();
  }
}

TEST(StoredEnergy, ViscoelasticCompressionRelaxesItsDeviatoricPartOnly) {
  const StandardLinearSolidParameters p = viscoelastic(std::nullopt);  // isotropic
  const double e2 = p.e2, nu = p.poisson_ratio, relaxed = 1.0 / (1.0 + p.e2_over_e1);
  const double bulk = e2 / (3 * (1 - 2 * nu)), g = e2 / (2 * (1 + nu));
  const double eyy = -1e-3;  // confined compression: tr = eyy, dev = (-1/3, 2/3, -1/3) eyy
  const double dev2 = (1.0 / 9 + 4.0 / 9 + 1.0 / 9) * eyy * eyy;
  const double instantaneous = 0.5 * bulk * eyy * eyy + g * dev2, long_term = 0.5 * bulk * eyy * eyy + g * relaxed * dev2;
  StandardLinearSolid sls(p);
  SlsMohrCoulomb plastic(p, MohrCoulombSurface{1e9, 0.0, 0.0});
  for (ConstitutiveModel* m : {static_cast<ConstitutiveModel*>(&sls), static_cast<ConstitutiveModel*>(&plastic)}) {
    const Held h = hold_strain(*m, 0.0, eyy, 0.0, sls.relaxation_time());
    EXPECT_NEAR(h.first, instantaneous, 2.5 * first_step_share(p, sls) * instantaneous) << m->name();
    EXPECT_NEAR(h.relaxed, long_term, 1e-9 * instantaneous) << m->name();
    EXPECT_TRUE(h.monotone) << m->name();
  }
}

}  // namespace
}  // namespace wheelsoil

namespace wheelsoil {
namespace {

// A strip load (50 kPa over 0.4 m) on a damped block brought to rest: the stored energy of the
// state against the stress work the run booked (strain_energy: less the plastic dissipation).
// They are the same energy for an elastic or elasto-plastic soil: the booked work is the exact
// work of the discrete forces, the state's energy that of the stresses, and the two differ by
// the geometric terms of the deformation, first order in the strain p/E = 4.5e-3 (both
// kinematics; the small-strain one integrates forces on the current geometry and strains on the
// initial one). Tolerance p/E of the energy.
double strain_energy_mismatch(const std::vector<std::string>& soil) {
  std::vector<std::string> o = {"wheel.enabled=false", "domain.length=4", "domain.depth=2", "domain.nodes_x=41",
                                "domain.nodes_y=21", "domain.packing_y=0", "soil.density=1218", "soil.damping=200",
                                "boundaries.bottom=fixed", "boundaries.rear=roller", "boundaries.front=roller",
                                "boundaries.firm_base_depth=\"none\"", "boundaries.surface_load.pressure=50e3",
                                "boundaries.surface_load.x_min=1.8", "boundaries.surface_load.x_max=2.2",
                                "solver.end_time=0.3"};
  o.insert(o.end(), soil.begin(), soil.end());
  Simulation sim(parse_scenario("", "strip.toml", o));
  sim.run_until(sim.scenario().solver.end_time);
  const HistoryRecord& h = sim.history_record();
  const double work = h.value("strain_energy"), stored = h.value("stored_elastic_energy");
  std::printf("  %s: stress work %.6g J/m, stored %.6g J/m (%+.2e)%s\n", soil.front().c_str(), work, stored,
              stored / work - 1.0, h.has("energy_plastic") ? " with plastic flow" : "");
  EXPECT_GT(work, 10.0);
  if (h.has("energy_plastic")) {
    EXPECT_GT(h.value("energy_plastic"), 0.1 * work);  // the plastic cases yield
  }
  return std::abs(stored - work) / work;
}

TEST(StoredEnergy, StateEnergyIsTheBookedWorkAtRest) {
  const double strain = 50e3 / 11.03e6;
  const std::string e = "soil.E=11.03e6", nu = "soil.poisson=0.3";
  EXPECT_LT(strain_energy_mismatch({"soil.model=elastic", e, nu}), strain);
  EXPECT_LT(strain_energy_mismatch({"soil.model=elastic", e, nu, "solver.kinematics=small-strain"}), strain);
  EXPECT_LT(strain_energy_mismatch({"soil.model=mohr-coulomb", e, nu, "soil.cohesion=12e3", "soil.friction_angle=0"}),
            strain);
  EXPECT_LT(strain_energy_mismatch({"soil.model=drucker-prager", e, nu, "soil.cohesion=8e3", "soil.friction_angle=10"}),
            strain);
}

// The viscoelastic soil stores less than the work done on it: its dashpot dissipates.
TEST(StoredEnergy, ViscoelasticSoilStoresLessThanTheWorkDoneOnIt) {
  Simulation sim(parse_scenario(
      "", "strip.toml",
      {"wheel.enabled=false", "domain.length=4", "domain.depth=2", "domain.nodes_x=41", "domain.nodes_y=21",
       "domain.packing_y=0", "soil.damping=200", "boundaries.bottom=fixed", "boundaries.rear=roller",
       "boundaries.front=roller", "boundaries.firm_base_depth=\"none\"", "boundaries.surface_load.pressure=50e3",
       "boundaries.surface_load.x_min=1.8", "boundaries.surface_load.x_max=2.2", "soil.E2_over_eta1=100",
       "solver.end_time=0.3"}));
  sim.run_until(sim.scenario().solver.end_time);
  const HistoryRecord& h = sim.history_record();
  EXPECT_LT(h.value("stored_elastic_energy"), h.value("strain_energy"));
  EXPECT_GT(h.value("stored_elastic_energy"), 0.3 * h.value("strain_energy"));
}

}  // namespace
}  // namespace wheelsoil
