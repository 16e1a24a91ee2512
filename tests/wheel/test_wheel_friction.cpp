// Friction limits of the Mohr-Coulomb interface (model.md 5.3).
//  - mu = 0, no adhesion: the interface strength C_a l_i + mu p_n is zero, so every contact
//    node slips with p_t = zeta (0 + 0 p_n) = 0 exactly, the wheel's rotation equation is
//    I alpha = T - r sum p_t = 0, and a free wheel (T = 0) landing without spin keeps omega = 0.
//    Checked in the reference landing, every step; tolerances at round-off (1e-12 of the normal
//    force, 1e-12 rad/s against the ~70 rad/s a rolling wheel would reach).
//  - mu very large (1e3): the strength exceeds any tangential force the stick equations ask
//    for (at touch-down the largest ratio |p_t|/p_n is ~40: the node is brought to the 41 m/s
//    surface speed in one step while the normal force only stops a 10 m/s approach), so no
//    node ever slips. Checked in the reference landing (free wheel, soft soil A).
//  - A towed wheel (motion = "towed": v_x held at 41.16 m/s, vertical motion and rotation free)
//    with mu = 1e3 reaches rolling without slip: omega jumps from 0 to the rolling speed at
//    touch-down and slip = (r omega - v_x)/(r omega) stays near 0. It is not exactly 0 on a
//    deformable soil: in stick, v_i.t_i = v_w.t_i + r omega at the contact node, so with
//    t_i = (-sin theta, cos theta)
//        r omega - v_x = v_i.t_i - v_x (1 - sin theta) - v_y cos theta,
//    i.e. the slip is set by the soil surface velocity along the wheel and by the wheel's
//    vertical velocity times the angular offset of the contact node from the bottom. On a stiff
//    soil (elastic, E = 1 GPa: sinkage 2 mm, one or two contact nodes within 4 degrees of the
//    bottom, the wheel bouncing with |v_y| < 3 m/s) the estimate, evaluated every step from the
//    contact nodes' velocities, bounds |slip|: the contact node vibrates with ~1-2 m/s
//    tangential velocity after the impacts of the bouncing wheel. So after the spin-up |slip|
//    stays below the estimate (measured 5.4 % against 5.7 % with the defaults, updated-Lagrangian
//    kinematics and Flanagan-Belytschko hour-glass forces; 2.4 % against 2.6 % with the source's Last-Harkness correction, which
//    damps the surface vibration), well below the 10 % that separates rolling from skidding,
//    and its time average, where the vibration cancels, within 0.2 % of zero (measured 2e-3 and
//    4e-5). On soil A the soil under the wheel moves backward at ~1 m/s steadily and the same
//    towed wheel shows 1-5 % slip.
//    The test also checks that v_x stays at its prescribed value (to 1e-12 relative).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_wheel_helpers.hpp"

namespace wheelsoil {
namespace {

TEST(WheelFriction, FrictionlessInterfaceHasNoTangentialForceAndNoSpin) {
  Simulation sim(testing::wheel_scenario({"contact.friction=0", "contact.adhesion=0", "solver.end_time=0.03"}));
  const RigidWheel& w = *sim.wheel();
  const SoilContactInterface& contact = *sim.contact();
  int contact_steps = 0;
  double max_pt = 0.0, max_pn = 0.0, max_omega = 0.0;
  while (!sim.stop_reason()) {
    sim.step();
    for (const ContactNodeReport& c : contact.contact_nodes()) {
      max_pt = std::max(max_pt, std::abs(c.tangential_force));
      max_pn = std::max(max_pn, c.normal_force);
    }
    contact_steps += contact.observables().n_contact > 0;
    max_omega = std::max({max_omega, std::abs(w.omega()), std::abs(w.alpha()) * sim.integrator().last_dt()});
  }
  std::printf("  mu = 0: %d steps in contact, max |p_t| = %.3g N/m (max p_n %.3g N/m), max |omega| = %.3g rad/s, "
              "friction energy %.3g J/m\n",
              contact_steps, max_pt, max_pn, max_omega, contact.energies().friction);
  EXPECT_GT(contact_steps, 100);
  EXPECT_GT(max_pn, 1e4);  // the wheel does press on the soil
  EXPECT_LE(max_pt, 1e-12 * max_pn);
  EXPECT_LE(max_omega, 1e-12);
  EXPECT_LE(std::abs(contact.energies().friction), 1e-12 * max_pn);
}

TEST(WheelFriction, VeryLargeFrictionNoNodeSlips) {
  Simulation sim(testing::wheel_scenario({"contact.friction=1000", "solver.end_time=0.03"}));
  const RigidWheel& w = *sim.wheel();
  const SoilContactInterface& contact = *sim.contact();
  int slip_steps = 0, contact_steps = 0;
  double max_ratio = 0.0;  // |p_t| / p_n: how far from the limit the stick nodes are
  while (!sim.stop_reason()) {
    sim.step();
    slip_steps += contact.observables().n_slip > 0;
    contact_steps += contact.observables().n_contact > 0;
    for (const ContactNodeReport& c : contact.contact_nodes())
      if (c.normal_force > 0.0) max_ratio = std::max(max_ratio, std::abs(c.tangential_force) / c.normal_force);
  }
  std::printf("  mu = 1000: %d steps in contact, %d with slip nodes, max |p_t|/p_n = %.3g, omega %.2f rad/s\n",
              contact_steps, slip_steps, max_ratio, w.omega());
  EXPECT_GT(contact_steps, 100);
  EXPECT_EQ(slip_steps, 0);
  EXPECT_LT(max_ratio, 1000.0);
  EXPECT_GT(w.omega(), 0.5 * w.vx() / w.radius());  // it rolls
}

TEST(WheelFriction, TowedWheelReachesRollingWithoutSlip) {
  Simulation sim(testing::wheel_scenario({"contact.friction=1000", "wheel.motion=towed", "soil.model=elastic",
                                                 "soil.E=1e9", "solver.end_time=0.04"}));
  const RigidWheel& w = *sim.wheel();
  const SoilContactInterface& contact = *sim.contact();
  const double vx0 = w.vx();
  double max_slip = 0.0, mean_slip = 0.0, max_dvx = 0.0, max_estimate = 0.0;
  int rows = 0, slip_steps = 0;
  while (!sim.stop_reason()) {
    sim.step();
    slip_steps += contact.observables().n_slip > 0;
    max_dvx = std::max(max_dvx, std::abs(w.vx() - vx0) / vx0);
    if (sim.time() < 0.005) continue;  // the spin-up at touch-down
    const double s = w.slip();
    ASSERT_TRUE(std::isfinite(s));
    max_slip = std::max(max_slip, std::abs(s));
    // The kinematic estimate of the comment, from the contact nodes' velocities.
    double estimate = 0.0;
    for (const ContactNodeReport& c : contact.contact_nodes()) {
      const std::size_t n = sim.soil().mesh().node(c.i, 0);
      const double th = c.angle_deg * M_PI / 180.0;
      const double vt = -sim.soil().nodes().vx[n] * std::sin(th) + sim.soil().nodes().vy[n] * std::cos(th);
      estimate = std::max(estimate, std::abs(vt) + w.vx() * (1.0 - std::sin(th)) + std::abs(w.vy() * std::cos(th)));
    }
    max_estimate = std::max(max_estimate, estimate / (w.radius() * w.omega()));

    mean_slip += s;
    ++rows;
  }
  mean_slip /= rows;
  std::printf("  towed, mu = 1000, E = 1 GPa: max |slip| %.4f, mean slip %.5f over %d steps, omega %.2f rad/s "
              "(v_x/r = %.2f), |v_x - v_x0| <= %.2g v_x0; kinematic estimate <= %.4f\n",
              max_slip, mean_slip, rows, w.omega(), vx0 / w.radius(), max_dvx, max_estimate);
  EXPECT_EQ(slip_steps, 0);
  EXPECT_LE(max_slip, max_estimate * (1.0 + 1e-9));  // the kinematic identity in stick
  EXPECT_LT(max_slip, 0.10);                          // rolling: measured 0.054 (estimate 0.057)
  EXPECT_LT(std::abs(mean_slip), 0.005);              // measured 0.002
  EXPECT_LT(max_dvx, 1e-12);
}

TEST(WheelFriction, TowedWheelKeepsItsPrescribedSpeedOnSoftSoil) {
  // Regression for the after-velocity-update impulses, which used to change v_x of a towed wheel
  // (20 % lost over 0.06 s of the reference landing).
  Simulation sim(testing::wheel_scenario({"wheel.motion=towed", "solver.end_time=0.03"}));
  const double vx0 = sim.wheel()->vx();
  double max_dvx = 0.0;
  while (!sim.stop_reason()) {
    sim.step();
    max_dvx = std::max(max_dvx, std::abs(sim.wheel()->vx() - vx0) / vx0);
  }
  EXPECT_LT(max_dvx, 1e-12);
  EXPECT_GT(sim.contact()->observables().sinkage, 0.01);  // it did plough into the soil
}

// The slip (model.md 5.1) is defined for every state of the wheel: the landing wheel of the
// reference case touches down sliding without turning (omega = 0): slip -1 exactly, where
// (r omega - v_x) / (r omega) was undefined; a driven wheel held at wheel.slip = s turns at
// r omega = v_x / (1 - s) and reads back s to round-off; a wheel at rest reads 0.
TEST(WheelSlip, IsDefinedForASlidingADrivenAndAResting) {
  {
    Simulation sim(testing::wheel_scenario({"wheel.omega=0"}));
    EXPECT_EQ(sim.wheel()->slip(), -1.0);
  }
  {
    Simulation sim(testing::wheel_scenario({"wheel.motion=driven", "wheel.slip=0.2"}));
    EXPECT_NEAR(sim.wheel()->slip(), 0.2, 1e-14);
  }
  {
    Simulation sim(testing::wheel_scenario({"wheel.speed=0", "wheel.omega=0", "wheel.angle=0"}));
    EXPECT_EQ(sim.wheel()->slip(), 0.0);
  }
}

}  // namespace
}  // namespace wheelsoil
