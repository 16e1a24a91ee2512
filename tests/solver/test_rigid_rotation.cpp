// Rigid-body rotation and the two kinematic formulations (model.md 2.2).
//
// The displacement field of a rigid rotation by theta about the block centre,
// u = (R(theta) - 1)(X - Xc), is imposed in many small increments, with evaluate_forces(t, dt)
// after each one, as a time integrator would do.
//  - updated-lagrangian: the strain increment is sym grad(du) on the mid-step configuration. For
//    a rotation increment R0 -> R1, du = (R1 - R0)((R1 + R0)/2)^-1 x_mid, and
//    (R1 - R0)(R1 + R0)^-1 = tan(dtheta/2) [[0, -1], [1, 0]] is skew: the increment is exactly
//    zero (the mean gradient is exact for linear fields), so the stress stays zero to round-off,
//    for any number of increments.
//  - small-strain: eps = sym(R - 1) = (cos theta - 1) 1, i.e. -1 at 90 degrees: a large spurious
//    stress -(C11 + C12).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

using testing::all_sides;
using testing::distort;
using testing::elastic;
using testing::weightless;

constexpr double kE = 1e7, kNu = 0.3;
constexpr double kC11 = kE * (1 - kNu) / ((1 + kNu) * (1 - 2 * kNu));
constexpr double kC12 = kE * kNu / ((1 + kNu) * (1 - 2 * kNu));

SoilModel block(Kinematics kinematics, SoilSettings settings = weightless()) {
  settings.kinematics = kinematics;
  StructuredMesh mesh = distort(make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0), 0.25);
  return SoilModel(std::move(mesh), elastic(kE, kNu), settings, all_sides(BoundaryType::free));
}

void rotate(SoilModel& soil, double theta) { testing::rotate_rigidly(soil, theta, 1.0, 0.5); }

// Rotates to `angle` in `increments` equal steps; calls `check(theta)` after each evaluation.
template <class Check>
void rotate_in_increments(SoilModel& soil, double angle, int increments, Check check) {
  const double dt = 1e-4;
  soil.evaluate_forces(0.0, 0.0);
  for (int s = 1; s <= increments; ++s) {
    const double theta = angle * s / increments;
    rotate(soil, theta);
    soil.evaluate_forces(s * dt, dt);
    check(theta);
  }
}

double max_abs_stress(const SoilModel& soil) {
  double m = 0.0;
  for (std::size_t e = 0; e < soil.element_count(); ++e)
    m = std::max({m, std::abs(soil.sxx()[e]), std::abs(soil.syy()[e]), std::abs(soil.sxy()[e]),
                  std::abs(soil.szz()[e])});
  return m;
}

// 90 degrees in 900 increments: zero stress with updated-lagrangian (round-off: 1e-9 of C11,
// against a stress of order C11 with small strain), -(C11 + C12) in both normal components with
// small strain.
TEST(RigidBodyMotion, NinetyDegreeRotationGivesZeroStressOnlyWithUpdatedLagrangian) {
  const double quarter = 0.5 * std::numbers::pi;
  SoilModel ul = block(Kinematics::updated_lagrangian);
  double worst = 0.0;
  rotate_in_increments(ul, quarter, 900, [&](double) { worst = std::max(worst, max_abs_stress(ul)); });
  std::printf("  updated-lagrangian: largest |stress| during the rotation %.3g Pa (C11 = %.3g Pa)\n", worst, kC11);
  EXPECT_LT(worst, 1e-9 * kC11);
  // The elements really have turned: the element edges 1 -> 2 now point along +y.
  const auto nd = ul.mesh().element_nodes(0, 0);
  EXPECT_NEAR(ul.x(nd[1]) - ul.x(nd[0]), -(ul.mesh().y[nd[1]] - ul.mesh().y[nd[0]]), 1e-12);
  EXPECT_GT(ul.y(nd[1]) - ul.y(nd[0]), 0.1);

  SoilModel ss = block(Kinematics::small_strain);
  rotate_in_increments(ss, quarter, 900, [](double) {});
  for (std::size_t e = 0; e < ss.element_count(); ++e) {
    EXPECT_NEAR(ss.exx()[e], -1.0, 1e-12);  // cos(90 deg) - 1
    EXPECT_NEAR(ss.eyy()[e], -1.0, 1e-12);
    EXPECT_NEAR(ss.sxx()[e], -(kC11 + kC12), 1e-9 * kC11);
  }
}

// With an initial (geostatic) stress the updated-lagrangian stress turns with the body: after a
// rotation by theta the stress is R sigma0 R^T. The objective update of Hughes and Winget
// (material/incremental_rotation.hpp) turns by alpha with tan(alpha/2) = w/2, and the mid-step
// spin of a rigid rotation by dtheta is w = 2 tan(dtheta/2): each increment is exact, so the
// error is round-off (1e-10 of the stress over 900 and 1800 increments; the first-order Jaumann
// update it replaced was 1 % off at 900). Checked at every increment up to 90 degrees (45 degrees
// shows the sign of the rotation in sxy, 90 degrees the swap of sxx and syy).
TEST(RigidBodyMotion, UpdatedLagrangianStressRotatesWithTheBody) {
  auto run = [](int increments) {
    SoilSettings settings;  // geostatic initial stress, K0 = nu/(1-nu)
    settings.density = 2000.0;
    SoilModel soil = block(Kinematics::updated_lagrangian, settings);
    std::vector<double> sxx0(soil.sxx()), syy0(soil.syy());
    double scale = 0.0;
    for (double v : syy0) scale = std::max(scale, std::abs(v));
    double err = 0.0;
    rotate_in_increments(soil, 0.5 * std::numbers::pi, increments, [&](double theta) {
      const double c = std::cos(theta), s = std::sin(theta);
      for (std::size_t e = 0; e < soil.element_count(); ++e) {
        const double a = sxx0[e], b = syy0[e];  // sxy0 = 0
        err = std::max({err, std::abs(soil.sxx()[e] - (a * c * c + b * s * s)),
                        std::abs(soil.syy()[e] - (a * s * s + b * c * c)),
                        std::abs(soil.sxy()[e] - (a - b) * c * s)});
      }
    });
    return err / scale;
  };
  const double e1 = run(900), e2 = run(1800);
  std::printf("  objective rotation error: %.3g (900 increments) %.3g (1800)\n", e1, e2);
  EXPECT_LT(e1, 1e-10);
  EXPECT_LT(e2, 1e-10);
}

// Small deformation: for a homogeneous deformation u = s H X, s: 0 -> 1 (a general gradient H of
// size e, stretch, shear and some rotation), the two kinematics differ by geometric terms of
// second order: |sigma_UL - sigma_SS| = O(C11 e^2) while sigma = O(C11 e). Checked by the ratio of
// the differences at e = 1e-3 and 1e-4 (100 for a quadratic term; 70-130 accepted, the rest
// being the O(e^3) terms and round-off) and by the size of the difference (below 5 C11 e^2).
TEST(Kinematics, SmallStrainAndUpdatedLagrangianAgreeToSecondOrder) {
  auto difference = [](double strain) {
    const double h[2][2] = {{1.0 * strain, 0.6 * strain}, {-0.2 * strain, -0.8 * strain}};
    SoilModel ss = block(Kinematics::small_strain), ul = block(Kinematics::updated_lagrangian);
    const int increments = 50;
    for (SoilModel* soil : {&ss, &ul}) {
      soil->evaluate_forces(0.0, 0.0);
      for (int k = 1; k <= increments; ++k) {
        const double s = double(k) / increments;
        for (std::size_t n = 0; n < soil->node_count(); ++n) {
          const double X = soil->mesh().x[n], Y = soil->mesh().y[n];
          soil->nodes().ux[n] = s * (h[0][0] * X + h[0][1] * Y);
          soil->nodes().uy[n] = s * (h[1][0] * X + h[1][1] * Y);
        }
        soil->evaluate_forces(k * 1e-4, 1e-4);
      }
    }
    double diff = 0.0, size = 0.0;
    for (std::size_t e = 0; e < ss.element_count(); ++e) {
      diff = std::max({diff, std::abs(ss.sxx()[e] - ul.sxx()[e]), std::abs(ss.syy()[e] - ul.syy()[e]),
                       std::abs(ss.sxy()[e] - ul.sxy()[e])});
      size = std::max({size, std::abs(ss.sxx()[e]), std::abs(ss.syy()[e])});
    }
    EXPECT_GT(size, 0.5 * kC11 * strain);
    return diff;
  };
  const double d3 = difference(1e-3), d4 = difference(1e-4);
  std::printf("  |sigma_UL - sigma_SS| / C11: %.3g (e = 1e-3) %.3g (e = 1e-4)\n", d3 / kC11, d4 / kC11);
  EXPECT_LT(d3, 5.0 * kC11 * 1e-6);
  EXPECT_GT(d3 / d4, 70.0);
  EXPECT_LT(d3 / d4, 130.0);
}

// Every hour-glass control leaves a rigid rotation alone (model.md 2.7): with updated-Lagrangian
// kinematics the body turns by 90 degrees with zero stress and zero nodal force. The
// Flanagan-Belytschko forces vanish because the displacement increments of a rotation are linear
// in x (gamma is orthogonal to them), and the Last-Harkness correction because the velocity of a
// rigid rotation is linear (its h = 0). Tolerance the round-off of the test above: forces below
// 1e-9 C11 h, velocities unchanged to 1e-12.
TEST(RigidBodyMotion, NinetyDegreeRotationIsUntouchedByEveryHourglassControl) {
  for (HourglassControl control : {HourglassControl::flanagan_belytschko, HourglassControl::flanagan_belytschko_viscous,
                                   HourglassControl::last_harkness}) {
    SoilSettings settings = weightless();
    settings.hourglass = control;
    settings.hourglass_strength = default_hourglass_strength(control);
    SoilModel soil = block(Kinematics::updated_lagrangian, settings);
    const double omega = 10.0;  // rad/s of the velocity field, for the viscous form and the correction
    double force = 0.0, stress = 0.0, velocity_change = 0.0;
    rotate_in_increments(soil, 0.5 * std::numbers::pi, 900, [&](double theta) {
      auto& nodes = soil.nodes();
      for (std::size_t n = 0; n < soil.node_count(); ++n) {
        // v = omega x (x - xc), the velocity of the rotation at angle theta
        const double X = soil.mesh().x[n] - 1.0, Y = soil.mesh().y[n] - 0.5;
        const double x = std::cos(theta) * X - std::sin(theta) * Y, y = std::sin(theta) * X + std::cos(theta) * Y;
        nodes.vx[n] = -omega * y, nodes.vy[n] = omega * x;
        force = std::max({force, std::abs(nodes.fx[n]), std::abs(nodes.fy[n])});
      }
      std::vector<double> vx(nodes.vx), vy(nodes.vy);
      soil.apply_hourglass_correction(vx.data(), vy.data());
      for (std::size_t n = 0; n < soil.node_count(); ++n)
        velocity_change = std::max({velocity_change, std::abs(vx[n] - nodes.vx[n]), std::abs(vy[n] - nodes.vy[n])});
      stress = std::max(stress, max_abs_stress(soil));
    });
    // The forces of the last evaluation used the velocities set after the one before it; one more
    // evaluation with the final velocities checks the viscous form as well.
    soil.evaluate_forces(1.0, 1e-4);
    for (std::size_t n = 0; n < soil.node_count(); ++n)
      force = std::max({force, std::abs(soil.nodes().fx[n]), std::abs(soil.nodes().fy[n])});
    EXPECT_LT(stress, 1e-9 * kC11) << int(control);
    EXPECT_LT(force, 1e-9 * kC11 * 0.25) << int(control);
    EXPECT_LT(velocity_change, 1e-12 * omega) << int(control);
  }
}

}  // namespace
}  // namespace wheelsoil
