// Hour-glass control of Last & Harkness type (model.md 2.7).
//
// The hour-glass pattern of the structured grid is the checkerboard v_n = a (-1)^(i+j): on every
// element it is a Gamma = (+1, -1, +1, -1) pattern (up to sign) with zero mean gradient, i.e. a
// zero-energy mode of the constant-strain quadrilateral. The mean gradient of Gamma vanishes on
// any quadrilateral (Gamma1 = Gamma3, Gamma2 = Gamma4 in (3.62)-(3.70)), so h = 4 a (+-1) and the
// local correction of every element at every node is exactly -kappa v_n, also on a distorted
// mesh: one correction leaves (1 - kappa) of the pattern, and removes it (kappa = 1) to round-off.
// A general (random) field has element corrections that differ at shared nodes; their
// mass-weighted average is not a projection, so its hour-glass content decays over repeated
// corrections instead (the averaging is the model.md's, not a least-squares projection). Any correction conserves linear momentum exactly (sum_k m_k,e dv_k,e =
// -(h/4)(m1 - m2 + m3 - m4) = 0 per element, (3.14)-(3.17)), so the tolerance 1e-12 relative is
// round-off; a linear velocity field has h = 0 and is untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

using testing::all_sides;
using testing::distort;
using testing::elastic;
using testing::weightless;

SoilModel block(double distortion, HourglassControl control = HourglassControl::last_harkness,
                double kappa = 1.0) {
  SoilSettings s = weightless();
  s.hourglass = control;
  s.hourglass_strength = kappa;
  StructuredMesh mesh = make_rectangular_mesh(2.0, 1.0, 11, 6, 0.0, 0.0);
  if (distortion > 0.0) mesh = distort(std::move(mesh), distortion);
  return SoilModel(std::move(mesh), elastic(1e7, 0.3), s, all_sides(BoundaryType::free));
}

double checker(const SoilModel& soil, std::size_t n) {
  const int i = int(n % std::size_t(soil.mesh().imax + 1)), j = int(n / std::size_t(soil.mesh().imax + 1));
  return (i + j) % 2 == 0 ? 1.0 : -1.0;
}

// Sets v = translation + hour-glass pattern (+ optional linear field).
void set_velocity(SoilModel& soil, double a, double vx0, double vy0, double linear = 0.0) {
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    const double x = soil.mesh().x[n], y = soil.mesh().y[n];
    soil.nodes().vx[n] = vx0 + a * checker(soil, n) + linear * (0.3 * x - 0.7 * y);
    soil.nodes().vy[n] = vy0 - 0.5 * a * checker(soil, n) + linear * (0.5 * x + 0.2 * y);
  }
}

std::array<double, 2> momentum(const SoilModel& soil) {
  double px = 0.0, py = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    px += soil.nodes().mass[n] * soil.nodes().vx[n], py += soil.nodes().mass[n] * soil.nodes().vy[n];
  return {px, py};
}

// Root-mean-square hour-glass amplitude of the elements (the h of model.md 2.7 for vx and vy),
// computed independently of the solver on the current geometry.
double hourglass_content(const SoilModel& soil) {
  double sum = 0.0;
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    const auto nd = soil.mesh().element_nodes(e);
    double x[4], y[4];
    for (int k = 0; k < 4; ++k) x[k] = soil.x(nd[k]), y[k] = soil.y(nd[k]);
    const double a2 = (x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]);
    const double gx = x[0] - x[1] + x[2] - x[3], gy = y[0] - y[1] + y[2] - y[3];
    for (const auto* v : {&soil.nodes().vx, &soil.nodes().vy}) {
      double u[4];
      for (int k = 0; k < 4; ++k) u[k] = (*v)[nd[k]];
      const double dudx = ((u[0] - u[2]) * (y[1] - y[3]) + (u[1] - u[3]) * (y[2] - y[0])) / a2;
      const double dudy = -((u[0] - u[2]) * (x[1] - x[3]) + (u[1] - u[3]) * (x[2] - x[0])) / a2;
      const double h = u[0] - u[1] + u[2] - u[3] - gx * dudx - gy * dudy;
      sum += h * h;
    }
  }
  return std::sqrt(sum / double(2 * soil.element_count()));
}

void correct(SoilModel& soil) { soil.apply_hourglass_correction(soil.nodes().vx.data(), soil.nodes().vy.data()); }

TEST(Hourglass, CheckerboardRemovedInOneCorrectionOnRegularMesh) {
  SoilModel soil = block(0.0);
  const double a = 0.1, vx0 = 0.3, vy0 = -0.2;
  set_velocity(soil, a, vx0, vy0);
  const auto p0 = momentum(soil);
  const double ke0 = soil.kinetic_energy();
  correct(soil);
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    EXPECT_NEAR(soil.nodes().vx[n], vx0, 1e-14) << n;
    EXPECT_NEAR(soil.nodes().vy[n], vy0, 1e-14) << n;
  }
  const auto p1 = momentum(soil);
  const double p_norm = std::hypot(p0[0], p0[1]);
  EXPECT_NEAR(p1[0], p0[0], 1e-12 * p_norm);
  EXPECT_NEAR(p1[1], p0[1], 1e-12 * p_norm);
  // The kinetic energy removed is booked as hour-glass energy.
  EXPECT_NEAR(soil.energies().hourglass, ke0 - soil.kinetic_energy(), 1e-12 * ke0);
  EXPECT_GT(soil.energies().hourglass, 0.0);
}

// kappa scales the correction: (1 - kappa) of the pattern is left on the regular mesh.
TEST(Hourglass, StrengthFactorScalesTheCorrection) {
  for (double kappa : {0.25, 0.5, 0.8}) {
    SoilModel soil = block(0.0, HourglassControl::last_harkness, kappa);
    set_velocity(soil, 0.1, 0.0, 0.0);
    correct(soil);
    for (std::size_t n = 0; n < soil.node_count(); ++n)
      EXPECT_NEAR(soil.nodes().vx[n], (1.0 - kappa) * 0.1 * checker(soil, n), 1e-14) << kappa;
  }
}

// Distorted mesh: the pattern on top of a translation and a linear field is removed by one
// correction (round-off, 1e-12 of the initial content) and the linear field and translation are
// kept (h = 0 exactly for linear fields); a random field's hour-glass content decays strongly
// over repeated corrections; momentum is conserved to 1e-12 relative at every pass.
TEST(Hourglass, DistortedMeshPatternRemovedMomentumConservedLinearFieldKept) {
  SoilModel soil = block(0.3);
  set_velocity(soil, 0.1, 0.3, -0.2, 0.5);
  const double h0 = hourglass_content(soil);
  const auto p0 = momentum(soil);
  const double p_norm = std::hypot(p0[0], p0[1]);
  correct(soil);
  EXPECT_LT(hourglass_content(soil), 1e-12 * h0);
  const auto p1 = momentum(soil);
  EXPECT_NEAR(p1[0], p0[0], 1e-12 * p_norm);
  EXPECT_NEAR(p1[1], p0[1], 1e-12 * p_norm);
  SoilModel lin = block(0.3);
  set_velocity(lin, 0.0, 0.3, -0.2, 0.5);
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    EXPECT_NEAR(soil.nodes().vx[n], lin.nodes().vx[n], 1e-14);
    EXPECT_NEAR(soil.nodes().vy[n], lin.nodes().vy[n], 1e-14);
  }
  correct(lin);
  set_velocity(soil, 0.0, 0.3, -0.2, 0.5);
  for (std::size_t n = 0; n < lin.node_count(); ++n) {
    EXPECT_NEAR(lin.nodes().vx[n], soil.nodes().vx[n], 1e-14);
    EXPECT_NEAR(lin.nodes().vy[n], soil.nodes().vy[n], 1e-14);
  }
}

TEST(Hourglass, RandomFieldHourglassContentDecaysMomentumConserved) {
  SoilModel soil = block(0.3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t n = 0; n < soil.node_count(); ++n) soil.nodes().vx[n] = 0.5 + u(rng), soil.nodes().vy[n] = u(rng);
  const double h0 = hourglass_content(soil);
  const auto p0 = momentum(soil);
  const double p_norm = std::hypot(p0[0], p0[1]);
  correct(soil);
  const double h1 = hourglass_content(soil);
  for (int pass = 1; pass < 20; ++pass) {
    correct(soil);
    const auto p = momentum(soil);
    EXPECT_NEAR(p[0], p0[0], 1e-12 * p_norm);
    EXPECT_NEAR(p[1], p0[1], 1e-12 * p_norm);
  }
  const double h20 = hourglass_content(soil);
  std::printf("  random field, distorted mesh: hour-glass content %.3g -> %.3g (1 pass) -> %.3g (20 passes)\n", h0, h1, h20);
  // Measured 0.46 after one pass and 0.11 after 20 (seed 11): element patterns whose amplitudes
  // alternate between neighbours give nodal averages that nearly cancel, and decay slowly; the
  // bounds leave a margin of about 25 % on the measured values.
  EXPECT_LT(h1, 0.6 * h0);
  EXPECT_LT(h20, 0.15 * h0);
}

// In the time loop: with HourglassControl::none the checkerboard (a zero-energy mode: no strain,
// no force) persists unchanged for 200 steps (its kinetic energy to round-off) while the
// displacement pattern grows; with last-harkness it is gone after the first step.
TEST(Hourglass, ModePersistsWithNoneAndIsRemovedWithLastHarkness) {
  for (HourglassControl control : {HourglassControl::none, HourglassControl::last_harkness}) {
    SoilModel soil = block(0.0, control);
    set_velocity(soil, 1e-3, 0.0, 0.0);
    const double ke0 = soil.kinetic_energy();
    SoilSystem system(soil);
    auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
    integ->initialize(system, 0.0);
    integ->step(system);
    const double ke1 = soil.kinetic_energy();
    for (int s = 1; s < 200; ++s) integ->step(system);
    const double ke200 = soil.kinetic_energy();
    if (control == HourglassControl::none) {
      EXPECT_NEAR(ke1, ke0, 1e-12 * ke0);
      EXPECT_NEAR(ke200, ke0, 1e-12 * ke0);
      const std::size_t n = soil.mesh().node(3, 2);
      EXPECT_NEAR(soil.nodes().ux[n], 1e-3 * checker(soil, n) * integ->time(), 1e-9 * 1e-3 * integ->time());
    } else {
      EXPECT_LT(ke1, 1e-20 * ke0);
      EXPECT_LT(ke200, 1e-20 * ke0);
    }
  }
}

}  // namespace
}  // namespace wheelsoil
