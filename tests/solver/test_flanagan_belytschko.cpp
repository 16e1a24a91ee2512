// Hour-glass forces of Flanagan and Belytschko (model.md 2.7.2).
//
// The checkerboard v_n = a (-1)^(i+j) of a grid of squares is a pure hour-glass mode of every
// element (the pattern h = (+1, -1, +1, -1) with zero mean gradient, so no stress), and an exact
// eigenmode of the hour-glass forces: each element has gamma = h/2 and
// sum_k gamma_k u_k = 2 u_n (-1)^(i+j); a node u_n gets -k_hg u_n from each of its elements, four
// for an interior node of mass rho h^2 (edge and corner nodes: half and a quarter of both), so
//   stiffness form:  rho h^2 u'' = -4 k_hg u,  omega^2 = 4 k_hg / (rho h^2),
//                    k_hg = s C11 (beta = 1 on a square);
//   viscous form:    v' = -lambda v,  lambda = 4 c_hg / (rho h^2),  c_hg = s rho c_d h.
// Without control the mode is free (zero energy): its velocity stays as it was.
// Tolerances: the central-difference period error is (omega dt)^2 / 24 (1e-6 here), the change of
// gamma with the geometry is of the order of the displacement over h (1e-5 here), so the period
// is asserted to 1e-3 (the zero crossings are interpolated linearly between steps, an error of
// order (omega dt)^2). The viscous decay uses the extrapolated integer-step velocity (3.25), a
// first-order error lambda dt (1e-3 here) in the rate: asserted to 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

constexpr double kE = 1e7, kNu = 0.3, kRho = 2000.0, kH = 0.25, kS = 0.1;
constexpr double kC11 = kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu));

SoilModel square_grid(HourglassControl control, double strength = kS) {
  SoilSettings s = testing::weightless(kRho);
  s.hourglass = control;
  s.hourglass_strength = strength;
  return SoilModel(make_rectangular_mesh(8 * kH, 4 * kH, 9, 5, 0.0, 0.0), testing::elastic(kE, kNu), s,
                   testing::all_sides(BoundaryType::free));
}

double checker(const SoilModel& soil, std::size_t n) {
  const std::size_t row = std::size_t(soil.mesh().imax + 1);
  return (n % row + n / row) % 2 == 0 ? 1.0 : -1.0;
}

// Starts the checkerboard in vx with amplitude a, vy = 0.
void start_checkerboard(SoilModel& soil, double a) {
  for (std::size_t n = 0; n < soil.node_count(); ++n) soil.nodes().vx[n] = a * checker(soil, n), soil.nodes().vy[n] = 0.0;
}

// Integrates `steps` constant steps dt and records vx of an interior node after each step.
std::vector<double> integrate(SoilModel& soil, double dt, int steps, std::size_t node) {
  SoilSystem system(soil);
  TimeStepControl control;
  control.fixed_dt = dt;
  auto integ = make_integrator(IntegratorKind::central_difference, control);
  integ->initialize(system, 0.0);
  std::vector<double> v;
  for (int s = 0; s < steps; ++s) {
    integ->step(system);
    v.push_back(soil.nodes().vx[node]);
  }
  return v;
}

// Mean period from the interpolated sign changes of v (samples at t = (k + 1) dt).
double period_from_crossings(const std::vector<double>& v, double dt) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < v.size(); ++k)
    if ((v[k - 1] > 0.0) != (v[k] > 0.0)) crossings.push_back(dt * (double(k) + v[k - 1] / (v[k - 1] - v[k])));
  EXPECT_GE(crossings.size(), 3u);
  return 2.0 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

TEST(FlanaganBelytschko, StiffnessFormMakesTheHourglassModeOscillateAtItsFrequency) {
  SoilModel soil = square_grid(HourglassControl::flanagan_belytschko);
  const double a = 1e-3;  // m/s: displacement amplitude a / omega = 2e-5 m = 1e-4 h
  start_checkerboard(soil, a);
  const double ke0 = soil.kinetic_energy();
  const double omega = std::sqrt(4.0 * kS * kC11 / (kRho * kH * kH));
  const double dt = 1e-4;  // omega dt = 0.0052
  const int steps = int(2.5 * 2.0 * std::numbers::pi / omega / dt);
  const std::vector<double> v = integrate(soil, dt, steps, soil.mesh().node(3, 2));
  const double period = period_from_crossings(v, dt);
  std::printf("  hour-glass period %.6f s, theory %.6f s (%+.2e)\n", period, 2 * std::numbers::pi / omega,
              period * omega / (2 * std::numbers::pi) - 1.0);
  EXPECT_NEAR(period * omega / (2.0 * std::numbers::pi), 1.0, 1e-3);
  // Bounded: the velocity never exceeds its initial amplitude (beyond the 1e-3 of the above).
  for (double x : v) EXPECT_LE(std::abs(x), a * (1.0 + 1e-3));
  // The energy goes into the hour-glass springs and comes back: KE + energy_hourglass = KE(0),
  // with no stress (the mode has zero mean strain), to the same 1e-3.
  EXPECT_NEAR(soil.kinetic_energy_after_update() + soil.energies().hourglass, ke0, 1e-3 * ke0);
  EXPECT_LT(std::abs(soil.energies().internal_work), 1e-6 * ke0);
}

TEST(FlanaganBelytschko, ViscousFormDampsTheHourglassModeAtItsRate) {
  SoilModel soil = square_grid(HourglassControl::flanagan_belytschko_viscous);
  const double a = 1e-3;
  start_checkerboard(soil, a);
  const double ke0 = soil.kinetic_energy();
  const double lambda = 4.0 * kS * std::sqrt(kC11 / kRho) / kH;  // 1/s
  const double dt = 1e-5;                                         // lambda dt = 1.3e-3
  const int steps = int(1.0 / lambda / dt);                       // one decay time
  const std::vector<double> v = integrate(soil, dt, steps, soil.mesh().node(3, 2));
  const double t = dt * steps;
  const double rate = -std::log(std::abs(v.back()) / a) / t;
  std::printf("  viscous decay rate %.2f 1/s, theory %.2f 1/s\n", rate, lambda);
  EXPECT_NEAR(rate / lambda, 1.0, 0.01);
  // It dissipates what the mode loses: after one decay time 1 - e^-2 of KE(0) (to the 2 % that
  // the 1 % in the rate gives), booked to round-off.
  EXPECT_NEAR(soil.energies().hourglass / ke0, 1.0 - std::exp(-2.0), 0.02);
  const SoilEnergies& e = soil.energies();
  EXPECT_NEAR(soil.kinetic_energy_after_update() + e.internal_work + e.hourglass, ke0, 1e-12 * ke0);
}

TEST(FlanaganBelytschko, WithoutControlTheHourglassModeIsFree) {
  SoilModel soil = square_grid(HourglassControl::none);
  const double a = 1e-3;
  start_checkerboard(soil, a);
  const std::vector<double> v = integrate(soil, 1e-4, 2000, soil.mesh().node(3, 2));
  EXPECT_NEAR(v.back(), v.front(), 1e-9 * a);  // zero-energy mode: no force at all
}

// The booked hour-glass work closes the energy balance of the scheme to round-off for both forms
// (model.md 2.8): KE after the update = KE(0) - internal work - hour-glass work.
TEST(FlanaganBelytschko, HourglassWorkClosesTheBookedBalance) {
  for (HourglassControl c : {HourglassControl::flanagan_belytschko, HourglassControl::flanagan_belytschko_viscous}) {
    SoilModel soil = square_grid(c);
    start_checkerboard(soil, 1e-3);
    for (std::size_t n = 0; n < soil.node_count(); ++n)  // and a smooth field that strains the block
      soil.nodes().vy[n] = 1e-3 * std::sin(std::numbers::pi * soil.mesh().x[n] / (8 * kH));
    const double ke0 = soil.kinetic_energy();
    integrate(soil, 1e-4, 500, 0);
    const SoilEnergies& e = soil.energies();
    EXPECT_GT(e.internal_work, 1e-3 * ke0);
    EXPECT_GT(std::abs(e.hourglass), 1e-3 * ke0);
    EXPECT_NEAR(soil.kinetic_energy_after_update() + e.internal_work + e.hourglass, ke0, 1e-12 * ke0);
  }
}

// Patch test: a linear displacement increment and a linear velocity field on a distorted mesh give
// no hour-glass force (gamma is orthogonal to linear fields on any quadrilateral), so the interior
// nodes carry zero net force, as without control (test_element_geometry.cpp); tolerance round-off
// relative to the element forces sigma h.
TEST(FlanaganBelytschko, PatchTestHoldsWithBothForms) {
  for (HourglassControl c : {HourglassControl::flanagan_belytschko, HourglassControl::flanagan_belytschko_viscous}) {
    SoilSettings s = testing::weightless();
    s.hourglass = c;
    SoilModel soil(testing::distort(make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0), 0.25), testing::elastic(kE, kNu), s,
                   testing::all_sides(BoundaryType::free));
    soil.evaluate_forces(0.0, 0.0);
    auto& nodes = soil.nodes();
    for (std::size_t n = 0; n < soil.node_count(); ++n) {
      const double x = soil.mesh().x[n], y = soil.mesh().y[n];
      nodes.ux[n] = 1e-4 * x + 5e-5 * y, nodes.uy[n] = -2e-4 * y;
      nodes.vx[n] = 0.3 * x - 0.7 * y, nodes.vy[n] = 0.5 * x + 0.2 * y;
    }
    soil.evaluate_forces(1e-4, 1e-4);
    double scale = 0.0;
    for (std::size_t e = 0; e < soil.element_count(); ++e)
      scale = std::max({scale, std::abs(soil.sxx()[e]), std::abs(soil.syy()[e])});
    const auto& mesh = soil.mesh();
    for (int j = 1; j < mesh.jmax; ++j)
      for (int i = 1; i < mesh.imax; ++i) {
        EXPECT_NEAR(nodes.fx[mesh.node(i, j)], 0.0, 1e-12 * scale * 0.25);
        EXPECT_NEAR(nodes.fy[mesh.node(i, j)], 0.0, 1e-12 * scale * 0.25);
      }
  }
}

// The forces of an element sum to zero (sum_k gamma_k = 0): momentum is conserved under any
// motion, here a random field on a distorted mesh (round-off, 1e-12 of the largest force).
TEST(FlanaganBelytschko, HourglassForcesConserveMomentum) {
  SoilSettings s = testing::weightless();
  s.hourglass = HourglassControl::flanagan_belytschko;
  SoilModel soil(testing::distort(make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0), 0.25), testing::elastic(kE, kNu), s,
                 testing::all_sides(BoundaryType::free));
  soil.evaluate_forces(0.0, 0.0);
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    soil.nodes().ux[n] = 1e-4 * std::sin(7.3 * double(n)), soil.nodes().uy[n] = 1e-4 * std::cos(3.1 * double(n));
  soil.evaluate_forces(1e-4, 1e-4);
  double fx = 0.0, fy = 0.0, largest = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    fx += soil.nodes().fx[n], fy += soil.nodes().fy[n];
    largest = std::max({largest, std::abs(soil.nodes().fx[n]), std::abs(soil.nodes().fy[n])});
  }
  EXPECT_GT(largest, 0.0);
  EXPECT_NEAR(fx, 0.0, 1e-12 * largest * double(soil.node_count()));
  EXPECT_NEAR(fy, 0.0, 1e-12 * largest * double(soil.node_count()));
}

}  // namespace
}  // namespace wheelsoil
