// The three explicit integrators of model.md 2.5 on a smooth problem: a damped (viscoelastic)
// vibration of a block fixed at the bottom, free elsewhere, started from a smooth velocity field,
// integrated with fixed steps dt = 0.4, 0.2, 0.1 ms (the stability limit of the distorted mesh is 0.78 ms) to
// t = 80 ms, about one period of the lowest mode. The damping comes from the standard linear
// solid (T = 50 ms, E2/E1 = 1: strongly dissipative at this frequency), whose forces depend on the
// strain history only.
// All three schemes are second order, so their differences fall as dt^2: the ratio of the
// differences at dt and dt/2 is 4 (accepted 3-5, the band for the higher-order terms).
// Observations the tests also pin down:
//  - central difference with half-step velocities and explicit Newmark (beta = 0, gamma = 1/2)
//    are the same scheme at constant dt when no force depends on velocity (d^{n+1} = d^n +
//    dt v^n + dt^2 a^n / 2 in both): they agree to round-off, so the dt^2 check is made against
//    the predictor-corrector with beta = 1/4, a different second-order member of the family;
//  - hour-glass control is off here: the Last-Harkness filter acts once per step, not per unit
//    time, so it is not part of the time discretisation (with it on, the schemes differ by an
//    amount that does not vanish with dt).
// With mass-proportional damping (a velocity-dependent force) central difference stays second
// order thanks to the extrapolated velocity (3.25) (second test). Newmark-explicit and the
// predictor-corrector evaluate such forces with the predictor v~ = v^n + (1 - gamma) dt a^n, as
// model.md 2.5 prescribes, which lags v^{n+1} by half a step: they are first order there (measured
// ratio 2.0), so they are not compared with damping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "material/standard_linear_solid.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

constexpr double kEndTime = 0.08;

struct Scheme {
  IntegratorKind kind;
  double beta;
};

std::vector<double> displacement_at_end(Scheme scheme, double dt, double mass_damping = 0.0) {
  SoilSettings settings = testing::weightless(2000.0);
  settings.hourglass = HourglassControl::none;
  settings.damping = mass_damping;
  StandardLinearSolidParameters p;
  p.e2 = 1e7;
  p.poisson_ratio = 0.3;
  p.shear_modulus = std::nullopt;
  p.e2_over_e1 = 1.0;
  p.e2_over_eta1 = 10.0;  // T = eta1/(E1+E2) = 50 ms
  BoundaryConditions bc = testing::all_sides(BoundaryType::free);
  bc[BoundarySide::bottom] = BoundaryType::fixed;
  SoilModel soil(testing::distort(make_rectangular_mesh(2.0, 1.0, 21, 11, 0.0, 0.0), 0.2),
                 std::make_unique<StandardLinearSolid>(p), settings, bc);
  auto& nodes = soil.nodes();
  const double pi = std::numbers::pi;
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    const double x = soil.mesh().x[n], y = soil.mesh().y[n];
    nodes.vx[n] = 0.01 * std::cos(0.5 * pi * y);
    nodes.vy[n] = 0.005 * std::cos(0.5 * pi * y) * std::sin(0.5 * pi * x);
  }
  SoilSystem system(soil);
  auto integ = make_integrator(scheme.kind, TimeStepControl{0.5, dt}, scheme.beta, 0.5);
  integ->initialize(system, 0.0);
  EXPECT_GT(integ->stable_dt(), 1.5 * dt);  // well inside the stability limit
  const int steps = int(std::lround(kEndTime / dt));
  for (int s = 0; s < steps; ++s) integ->step(system);
  EXPECT_NEAR(integ->time(), kEndTime, 1e-12);
  std::vector<double> u(nodes.ux);
  u.insert(u.end(), nodes.uy.begin(), nodes.uy.end());
  return u;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}
double max_abs(const std::vector<double>& a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

TEST(Integrators, AgreeOnDampedVibrationWithDifferencesFallingAsDtSquared) {
  const Scheme cd{IntegratorKind::central_difference, 0.0}, nm{IntegratorKind::newmark_explicit, 0.0},
      pc{IntegratorKind::predictor_corrector, 0.25};
  const double dts[] = {4e-4, 2e-4, 1e-4};
  double d_cd_pc[3], d_nm_pc[3];
  for (int k = 0; k < 3; ++k) {
    const auto a = displacement_at_end(cd, dts[k]), b = displacement_at_end(nm, dts[k]),
               c = displacement_at_end(pc, dts[k]);
    const double scale = max_abs(a);
    EXPECT_GT(scale, 1e-5);  // the block has moved: amplitude ~ 1e-4 m
    // Central difference and explicit Newmark: the same scheme here (round-off).
    EXPECT_LT(max_difference(a, b), 1e-12 * scale) << "dt " << dts[k];
    d_cd_pc[k] = max_difference(a, c);
    d_nm_pc[k] = max_difference(b, c);
    // The schemes agree: differences a small fraction of the motion (they are O((omega dt)^2)).
    EXPECT_LT(d_cd_pc[k], 1e-2 * scale);
    std::printf("  dt = %.1e s: |CD - NM| = %.2e, |CD - PC(beta 1/4)| = %.3e, |NM - PC| = %.3e (max |u| %.3e m)\n",
                dts[k], max_difference(a, b), d_cd_pc[k], d_nm_pc[k], scale);
  }
  for (int k = 1; k < 3; ++k) {
    EXPECT_GT(d_cd_pc[k - 1] / d_cd_pc[k], 3.0);
    EXPECT_LT(d_cd_pc[k - 1] / d_cd_pc[k], 5.0);
    EXPECT_GT(d_nm_pc[k - 1] / d_nm_pc[k], 3.0);
    EXPECT_LT(d_nm_pc[k - 1] / d_nm_pc[k], 5.0);
  }
}

// Mass-proportional damping c = 20 1/s on top of the viscoelastic damping: central difference
// converges at second order to a reference solution at dt = 25 us (error ratio 4, accepted 3-5).
TEST(Integrators, CentralDifferenceStaysSecondOrderWithMassDamping) {
  const Scheme cd{IntegratorKind::central_difference, 0.0};
  const auto reference = displacement_at_end(cd, 2.5e-5, 20.0);
  const double e1 = max_difference(displacement_at_end(cd, 4e-4, 20.0), reference);
  const double e2 = max_difference(displacement_at_end(cd, 2e-4, 20.0), reference);
  std::printf("  mass damping: central-difference error %.3e (0.4 ms) %.3e (0.2 ms)\n", e1, e2);
  EXPECT_GT(e1 / e2, 3.0);
  EXPECT_LT(e1 / e2, 5.0);
}

}  // namespace
}  // namespace wheelsoil
