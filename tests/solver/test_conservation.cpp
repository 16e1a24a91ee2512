// Conservation of momentum and energy (model.md 2.3, 2.5) in an undamped elastic body with free
// boundaries, no gravity, no initial stress, on a distorted mesh, started with a smooth velocity
// field that has a net momentum (a translation plus the lowest vibration modes).
//  - Momentum: the element forces sum to zero (f3 = -f1, f4 = -f2) and the hour-glass correction
//    conserves momentum per element, so sum m v changes by round-off only: 1e-12 relative over
//    2000 steps (about 1e-16 per step and node).
//  - Energy: kinetic energy (of the velocities the solver reports at integer steps) + internal
//    work (SoilEnergies::internal_work: the stress work of the element pass, the stored elastic
//    energy for the linear law) + the kinetic energy removed by hour-glass control
//    (SoilEnergies::hourglass) stays at its initial (kinetic) value to 0.5 % over 2000 steps.
//    Sources of the residual: central difference conserves a modified energy, from which the
//    kinetic energy of the extrapolated integer-step velocities (3.25) differs by O((omega dt)^2)
//    (small for the low modes of a smooth field), and the small-strain kinematics with forces on
//    the current geometry adds O(strain) = 1e-4.
// The initial field has zero angular momentum: the small-strain kinematics is not rotation
// invariant (test_rigid_rotation.cpp), so a spinning body would build up spurious strain energy
// of order theta^2 that has nothing to do with the conservation of the scheme.
//
// Hour-glass control: the Last-Harkness filter of model.md 2.7 is dissipative by design, and the
// mass-weighted averaging of the element corrections is not a mass-orthogonal projection, so it
// also takes energy from smooth motion (bending and Poisson coupling put bilinear content in the
// elements whose amplitude varies from element to element); the loss falls like h^2. The first
// test checks the undamped system itself (hour-glass control `none`: the smooth field excites no
// hour-glass mode, and hour-glass modes receive no force), the second the energy balance with the
// default control on a mesh fine enough for its loss to be small, with that loss booked (over
// 2000 steps the loss is 26 % of the energy at 20 x 10, 6 % at 40 x 20, 0.6 % at 80 x 40; the
// test runs 1000 steps at 80 x 40 to stay fast under the sanitizers).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

constexpr double kLength = 2.0, kDepth = 1.0;

struct ConservationErrors {
  double momentum, energy, hourglass_fraction, booked;
};

ConservationErrors run(int nx, int ny, int steps, HourglassControl control, bool coupled_field) {
  SoilSettings settings = testing::weightless(2000.0);
  settings.hourglass = control;
  SoilModel soil(testing::distort(make_rectangular_mesh(kLength, kDepth, nx + 1, ny + 1, 0.0, 0.0), 0.2),
                 testing::elastic(1e7, 0.3), settings, testing::all_sides(BoundaryType::free));
  auto& nodes = soil.nodes();
  const double pi = std::numbers::pi;
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    const double x = soil.mesh().x[n], y = soil.mesh().y[n];
    if (coupled_field) {
      nodes.vx[n] = 0.01 + 0.02 * std::sin(pi * x / kLength) * std::cos(pi * y / kDepth);
      nodes.vy[n] = -0.005 + 0.015 * std::cos(pi * x / kLength) + 0.01 * std::sin(2 * pi * y / kDepth);
    } else {
      nodes.vx[n] = 0.01 + 0.02 * std::cos(pi * x / kLength);
      nodes.vy[n] = -0.005 + 0.01 * std::cos(pi * y / kDepth);
    }
  }
  // Remove the rigid rotation (zero angular momentum about the centre of mass).
  double mass = 0.0, xc = 0.0, yc = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    mass += nodes.mass[n], xc += nodes.mass[n] * soil.mesh().x[n], yc += nodes.mass[n] * soil.mesh().y[n];
  xc /= mass, yc /= mass;
  double ang = 0.0, inertia = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    const double rx = soil.mesh().x[n] - xc, ry = soil.mesh().y[n] - yc;
    ang += nodes.mass[n] * (rx * nodes.vy[n] - ry * nodes.vx[n]);
    inertia += nodes.mass[n] * (rx * rx + ry * ry);
  }
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    nodes.vx[n] += ang / inertia * (soil.mesh().y[n] - yc);
    nodes.vy[n] -= ang / inertia * (soil.mesh().x[n] - xc);
  }
  double px0 = 0.0, py0 = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n) px0 += nodes.mass[n] * nodes.vx[n], py0 += nodes.mass[n] * nodes.vy[n];
  const double p0 = std::hypot(px0, py0);

  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  const double e0 = soil.kinetic_energy();  // before the first update
  integ->initialize(system, 0.0);
  ConservationErrors err{0.0, 0.0, 0.0, 0.0};
  for (int s = 0; s < steps; ++s) {
    integ->step(system);
    double px = 0.0, py = 0.0;
    for (std::size_t n = 0; n < soil.node_count(); ++n) px += nodes.mass[n] * nodes.vx[n], py += nodes.mass[n] * nodes.vy[n];
    err.momentum = std::max(err.momentum, std::hypot(px - px0, py - py0) / p0);
    const SoilEnergies& en = soil.energies();
    // Physical energy: the kinetic energy at the step (integer-step velocities) plus the elastic
    // energy stored by the constitutive law, sum A0/2 (sxx exx + syy eyy + 2 sxy exy) (no
    // initial stress, plane strain), plus what the hour-glass control removed. (The booked
    // internal work closes the balance to round-off by construction; the stored energy checks
    // that the work of the element forces on the current geometry is the energy of the
    // small-strain law.)
    double stored = 0.0;
    for (std::size_t e = 0; e < soil.element_count(); ++e)
      stored += 0.5 * soil.initial_area()[e] *
                (soil.sxx()[e] * soil.exx()[e] + soil.syy()[e] * soil.eyy()[e] + 2.0 * soil.sxy()[e] * soil.exy()[e]);
    err.energy = std::max(err.energy, std::abs(soil.kinetic_energy() + stored + en.hourglass - e0) / e0);
    err.booked = std::max(err.booked, std::abs(soil.kinetic_energy_after_update() + en.internal_work + en.hourglass - e0) / e0);
  }
  err.hourglass_fraction = soil.energies().hourglass / e0;
  // The run covers more than one and a half periods of the lowest modes (2 L / c_d).
  EXPECT_GT(integ->time(), 1.5 * 2.0 * kLength / soil.dilatational_wave_speed());
  // A good part of the energy is elastic at the end (the body vibrates).
  EXPECT_GT(soil.energies().internal_work, 0.05 * e0);
  std::printf("  %d x %d, hour-glass %s: momentum error %.3g, energy error %.3g (booked %.3g), hour-glass loss %.3g, t = %.3f s\n",
              nx, ny, control == HourglassControl::none ? "none" : "last-harkness", err.momentum, err.energy,
              err.booked, err.hourglass_fraction, integ->time());
  return err;
}

TEST(Conservation, UndampedElasticBodyConservesMomentumAndEnergy) {
  const ConservationErrors e = run(40, 20, 2000, HourglassControl::none, true);
  EXPECT_LT(e.momentum, 1e-12);
  EXPECT_LT(e.energy, 5e-3);
  EXPECT_LT(e.booked, 1e-10);  // the booked works: the scheme's energy statement, round-off
  EXPECT_EQ(e.hourglass_fraction, 0.0);
}

TEST(Conservation, EnergyBalanceHoldsWithHourglassControl) {
  const ConservationErrors e = run(80, 40, 1000, HourglassControl::last_harkness, false);
  EXPECT_LT(e.momentum, 1e-12);
  EXPECT_LT(e.energy, 5e-3);
  EXPECT_LT(e.hourglass_fraction, 0.02);  // small at this resolution (h^2)
}

}  // namespace
}  // namespace wheelsoil
