// The elasto-plastic soils inside the soil model (model.md 3.3): objectivity of a yielded state
// under updated-Lagrangian kinematics, the viscoelastic-plastic soil's elastic limit, and the
// energy of a dynamic run that yields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "material/elastic_perfectly_plastic.hpp"
#include "material/mohr_coulomb_return.hpp"
#include "material/plastic_state.hpp"
#include "material/sls_mohr_coulomb.hpp"
#include "material/standard_linear_solid.hpp"
#include "material/yield_surface_keys.hpp"
#include "output/history.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

constexpr double kE = 2e7, kNu = 0.3, kC = 10e3, kDeg = std::numbers::pi / 180.0;

std::unique_ptr<ConstitutiveModel> mohr_coulomb(double phi_deg, double c = kC) {
  const IsotropicModuli m = isotropic_moduli(kE, kNu);
  return std::make_unique<ElasticPerfectlyPlastic<MohrCoulombReturn>>(
      "mohr-coulomb", kE, kNu, m, MohrCoulombReturn({c, phi_deg * kDeg, 0.0, 1e300}, m));
}

SoilModel block(Kinematics kinematics, std::unique_ptr<ConstitutiveModel> model) {
  SoilSettings settings = testing::weightless();
  settings.kinematics = kinematics;
  StructuredMesh mesh = testing::distort(make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0), 0.25);
  return SoilModel(std::move(mesh), std::move(model), settings,
                   testing::all_sides(BoundaryType::free));
}

double largest(const double* v, std::size_t n) {
  double m = 0.0;
  for (std::size_t k = 0; k < n; ++k) m = std::max(m, std::abs(v[k]));
  return m;
}

// A stress state on the Mohr-Coulomb surface (phi = 30 deg, with s_xy so that the principal axes
// are inclined) in every element, then a rigid rotation by 90 degrees in 900 increments. With
// updated-Lagrangian kinematics the stress turns with the body and keeps its invariants exactly
// (material/incremental_rotation.hpp): it stays on the surface and does not yield again, so the
// plastic strain stays zero (bound: 1e-13, the round-off of a return triggered by the last bits of
// a stress on the surface is far below it; any real yield would be of order of the yield strain
// c/(2G) = 6.5e-4), and the stress at 90 degrees is the initial one turned (sxx and syy swapped,
// sxy reversed; 1e-9 of the stress).
TEST(PlasticSoil, RigidRotationOfAYieldedStateYieldsNoFurtherWithUpdatedLagrangian) {
  SoilModel soil = block(Kinematics::updated_lagrangian, mohr_coulomb(30.0));
  ElementFields f = soil.fields();
  // s3 = -60 kPa, s1 on F13 = 0, s2 = s_zz midway; principal axes at 30 degrees.
  const double sf = std::sin(30 * kDeg), s3 = -60e3;
  const double s1 = ((1 - sf) * s3 + 2 * kC * std::cos(30 * kDeg)) / (1 + sf);
  const double mean = 0.5 * (s1 + s3), radius = 0.5 * (s1 - s3), angle = 30 * kDeg;
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    f.sxx[e] = mean + radius * std::cos(2 * angle);
    f.syy[e] = mean - radius * std::cos(2 * angle);
    f.sxy[e] = radius * std::sin(2 * angle);
    f.szz[e] = mean;
  }
  const std::vector<double> sxx0(soil.sxx()), syy0(soil.syy()), sxy0(soil.sxy());
  const double dt = 1e-4;
  soil.evaluate_forces(0.0, 0.0);
  const PlasticState& plastic = *soil.constitutive_model().plastic_state();
  EXPECT_EQ(largest(plastic.equivalent_plastic_strain(), soil.element_count()), 0.0);
  for (int s = 1; s <= 900; ++s) {
    testing::rotate_rigidly(soil, 0.5 * std::numbers::pi * s / 900, 1.0, 0.5);
    soil.evaluate_forces(s * dt, dt);
  }
  const double eq = largest(plastic.equivalent_plastic_strain(), soil.element_count());
  std::printf("  largest equivalent plastic strain after the rotation: %.3g\n", eq);
  EXPECT_LT(eq, 1e-13);
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    EXPECT_NEAR(soil.sxx()[e], syy0[e], 1e-9 * 60e3);
    EXPECT_NEAR(soil.syy()[e], sxx0[e], 1e-9 * 60e3);
    EXPECT_NEAR(soil.sxy()[e], -sxy0[e], 1e-9 * 60e3);
  }
}

// Far from yield (cohesion 1e6 times any stress of the path) sls-mohr-coulomb is the `sls` model
// with an isotropic shear modulus: the same increments, so the same stresses to round-off
// (1e-12 of the stress scale), here under a homogeneous deformation that stretches, shears and
// turns the block over time with updated-Lagrangian kinematics (history rotation included).
TEST(PlasticSoil, ViscoelasticPlasticSoilFarFromYieldIsTheViscoelasticSoil) {
  StandardLinearSolidParameters p;
  p.shear_modulus.reset();  // isotropic
  SoilModel sls = block(Kinematics::updated_lagrangian, std::make_unique<StandardLinearSolid>(p));
  SoilModel plastic = block(Kinematics::updated_lagrangian,
                            std::make_unique<SlsMohrCoulomb>(p, MohrCoulombSurface{1e12, 0.0, 0.0, 1e300}));
  const double dt = 2e-3;
  for (SoilModel* soil : {&sls, &plastic}) {
    soil->evaluate_forces(0.0, 0.0);
    for (int k = 1; k <= 400; ++k) {
      const double t = k * dt, a = 2e-3 * std::sin(10 * t), b = 1e-3 * t, w = 0.3 * t;
      for (std::size_t n = 0; n < soil->node_count(); ++n) {
        const double X = soil->mesh().x[n] - 1.0, Y = soil->mesh().y[n] - 0.5;
        const double c = std::cos(w), s = std::sin(w);
        const double x = (1 + a) * X + b * Y, y = -0.5 * a * Y;  // stretch and shear, then turn
        soil->nodes().ux[n] = c * x - s * (Y + y) - X;
        soil->nodes().uy[n] = s * x + c * (Y + y) - Y;
      }
      soil->evaluate_forces(t, dt);
    }
  }
  double scale = 0.0, difference = 0.0;
  for (std::size_t e = 0; e < sls.element_count(); ++e) {
    scale = std::max({scale, std::abs(sls.sxx()[e]), std::abs(sls.syy()[e]), std::abs(sls.sxy()[e])});
    difference = std::max({difference, std::abs(sls.sxx()[e] - plastic.sxx()[e]),
                           std::abs(sls.syy()[e] - plastic.syy()[e]),
                           std::abs(sls.sxy()[e] - plastic.sxy()[e]),
                           std::abs(sls.szz()[e] - plastic.szz()[e])});
  }
  std::printf("  sls vs sls-mohr-coulomb far from yield: %.3g Pa of %.3g Pa\n", difference, scale);
  EXPECT_GT(scale, 1e3);
  EXPECT_LT(difference, 1e-12 * scale);
}

// A strip load twice the Tresca bearing capacity (2 + pi) c, stepped on at t = 0, on a weightless
// Tresca soil with transmitting sides and bottom: the soil under it yields. Energy:
//  - the plastic dissipation of every element grows in every step (sigma : d(eps_p) >= 0; bound:
//    round-off of the cumulative sum);
//  - the balance of model.md 2.8 with the plastic column closes to round-off (1e-12 of the
//    surface-load work): the plastic dissipation is the part of the booked stress work that
//    strain_energy no longer holds;
//  - the dissipation is a substantial part of the work (the load exceeds the collapse load).
TEST(PlasticSoil, PlasticDissipationGrowsInEveryElementAndTheBalanceCloses) {
  SoilSettings settings = testing::weightless(1800.0);
  settings.hourglass = HourglassControl::flanagan_belytschko;
  settings.hourglass_strength = 0.1;
  settings.kinematics = Kinematics::updated_lagrangian;
  BoundaryConditions bc = testing::all_sides(BoundaryType::transmitting);
  bc[BoundarySide::surface] = BoundaryType::free;
  bc.surface_load.enabled = true;
  bc.surface_load.pressure = 2.0 * (2.0 + std::numbers::pi) * kC;
  bc.surface_load.x_min = 0.8, bc.surface_load.x_max = 1.2;
  SoilModel soil(make_rectangular_mesh(2.0, 1.0, 41, 21, 0.0, 0.0), mohr_coulomb(0.0), settings, bc);
  SoilSystem system(soil);
  auto integrator = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  integrator->initialize(system, 0.0);
  const PlasticState& plastic = *soil.constitutive_model().plastic_state();
  std::vector<double> last(plastic.dissipation(), plastic.dissipation() + soil.element_count());
  double worst_decrease = 0.0;
  for (int s = 0; s < 600; ++s) {
    integrator->step(system);
    for (std::size_t e = 0; e < soil.element_count(); ++e) {
      const double w = plastic.dissipation()[e];
      worst_decrease = std::max(worst_decrease, (last[e] - w) - 1e-14 * std::abs(w));
      last[e] = w;
    }
  }
  const HistoryRecord r = make_history_record(integrator->time(), system);
  const double work = soil.energies().surface_load_work;
  std::printf("  plastic dissipation %.4g J/m of %.4g J/m load work, balance residual %.3g\n",
              r.value("energy_plastic"), work, r.energy_residual(0.0));
  EXPECT_LE(worst_decrease, 0.0);
  EXPECT_GT(r.value("energy_plastic"), 0.1 * work);
  EXPECT_LT(std::abs(r.energy_residual(0.0)), 1e-12 * work);
}

}  // namespace
}  // namespace wheelsoil
