// Momentum of wheel plus soil through a landing (model.md 2.3, 5.1-5.3).
//
// Setup: the reference landing (model.md 8: soil A, geostatic stress, gravity, residual force, the
// light wheel at 42.4 m/s) with every side of the soil free, so that every external force is
// known: the axle load P and the weight W on the wheel, gravity m_k g and the residual force
// -r_k on every soil node, all constant in time. Fixed or roller supports would exert unknown
// reactions and transmitting boundaries velocity-dependent tractions; mass damping is zero.
// The contact forces p_i, the first-contact and after-velocity-update impulses (wheel-soil
// internal, equal and opposite) and the hour-glass correction (momentum-conserving per element,
// m1 + m3 = m2 + m4) must not change the total momentum, so
//     [sum_k m_k v_k + m_w v_w](t) - [same](0) = (P + W + sum_k (m_k g - r_k)) t_impulse
// where t_impulse is the time over which the velocities have been kicked.
//  - central difference: the velocities whose change is exactly an impulse are the half-step
//    velocities v^{n+1/2} = v^{n-1/2} + dt^n a^n (then corrected); the DofBlock arrays hold the
//    extrapolation v^{n+1} = v^{n+1/2} + (dt^{n+1/2}/2) a^n (3.25), so the test keeps a^n of the
//    step and reconstructs v^{n+1/2} = v - (dt/2) a^n, and sums the kick lengths dt^n
//    (dt^0 / 2 for the starting formula (3.24));
//  - newmark-explicit (beta = 0, gamma = 1/2): v is the real velocity, v^{n+1} = v^n +
//    dt (a^n + a^{n+1}) / 2, so with constant external forces the impulse is F t.
// Meaning of the check: the momentum exchanged between wheel and soil is large (the soil gains
// about as much as the axle load delivers, ~1000 N s/m over 0.02 s), nodes enter and leave
// contact (counted), so a contact force not applied equally to both bodies, an impulse given to
// one body only, or a momentum-violating hour-glass correction would show at order 1e-3 or
// more. Tolerance 1e-9 relative to the external impulse: the round-off of summing ~500 nodal
// momenta over ~1000 steps is about 1e-13 relative. On a coarse grid (0.9 m surface edges,
// longer than the rim's diameter) the rim meets edges between their nodes, and the edge points'
// forces and impulses, split between two nodes, must conserve momentum the same way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "test_wheel_helpers.hpp"

namespace wheelsoil {
namespace {

struct MomentumResult {
  double error = 0.0;          // max over steps of |dP - impulse| / |impulse|
  double soil_gain = 0.0;      // |soil momentum change| / |external impulse| at the end
  int entered = 0, left = 0;   // contact transitions of surface nodes
  int max_contact = 0;
  int edge_points = 0;         // evaluations times edge points in contact
};

// Every side free, as the reference landing's own overrides below.
constexpr const char* kFreeSides[] = {"boundaries.bottom=free", "boundaries.rear=free", "boundaries.front=free",
                                      "solver.end_time=0.02"};

MomentumResult run_scenario(const Scenario& scenario, const std::string& integrator);

MomentumResult run(const std::string& integrator, std::vector<std::string> overrides = {}) {
  for (const char* o : kFreeSides) overrides.push_back(o);
  overrides.push_back("solver.integrator=" + integrator);
  return run_scenario(testing::wheel_scenario(overrides), integrator);
}

// Every wheel of the run (model.md 5.6): their momenta and external forces add up.
MomentumResult run_scenario(const Scenario& scenario, const std::string& integrator) {
  Simulation sim(scenario);
  const bool central = integrator == "central-difference";
  SoilModel& soil = sim.soil();
  const NodalState& s = soil.nodes();
  const std::size_t nn = soil.node_count();
  const int imax = soil.mesh().imax;
  const double g = soil.settings().gravity;
  // Constant external force, per unit width.
  double fx_ext = 0.0, fy_ext = 0.0;
  for (const WheelInstance& w : sim.wheels())
    fx_ext += w.wheel->load_x_per_width(), fy_ext += w.wheel->load_y_per_width() + w.wheel->mass() * g;
  for (std::size_t n = 0; n < nn; ++n) {
    fx_ext += soil.residual_force_x()[n];
    fy_ext += s.mass[n] * g + soil.residual_force_y()[n];
  }
  std::vector<double> ax_old(nn), ay_old(nn);
  std::vector<double> awx_old(sim.wheels().size(), 0.0), awy_old(sim.wheels().size(), 0.0);
  // Momentum of the velocities whose change is impulse; `dt_extra` is the extrapolation step.
  auto momentum = [&](double dt_extra, double& px, double& py, double& psx, double& psy) {
    psx = psy = 0.0;
    for (std::size_t n = 0; n < nn; ++n) {
      psx += s.mass[n] * (s.vx[n] - 0.5 * dt_extra * ax_old[n]);
      psy += s.mass[n] * (s.vy[n] - 0.5 * dt_extra * ay_old[n]);
    }
    px = psx, py = psy;
    for (std::size_t k = 0; k < sim.wheels().size(); ++k) {
      const RigidWheel& wheel = *sim.wheels()[k].wheel;
      px += wheel.mass() * (wheel.vx() - 0.5 * dt_extra * awx_old[k]);
      py += wheel.mass() * (wheel.vy() - 0.5 * dt_extra * awy_old[k]);
    }
  };
  double px0, py0, psx0, psy0;
  momentum(0.0, px0, py0, psx0, psy0);  // v^0, before any kick
  double kicked = 0.0;
  std::vector<std::uint8_t> was(sim.wheels().size() * std::size_t(imax + 1), 0);
  MomentumResult res;
  int steps = 0;
  while (!sim.stop_reason()) {
    // Length of the coming kick (central difference: dt^0/2, then (dt^{n-1/2} + dt^{n+1/2})/2).
    const double next = sim.integrator().next_dt();
    kicked += central ? (steps == 0 ? 0.5 * next : 0.5 * (sim.integrator().last_dt() + next)) : next;
    for (std::size_t n = 0; n < nn; ++n) ax_old[n] = s.ax[n], ay_old[n] = s.ay[n];
    for (std::size_t k = 0; k < sim.wheels().size(); ++k)
      awx_old[k] = sim.wheels()[k].wheel->ax(), awy_old[k] = sim.wheels()[k].wheel->ay();
    sim.step();
    ++steps;
    double px, py, psx, psy;
    // Central difference: half-step velocities; Newmark: v itself. The Newmark velocity at the
    // end of a step has received dt (a^n + a^{n+1})/2: with constant external forces that is
    // the full step, which `kicked` already counts.
    momentum(central ? sim.integrator().last_dt() : 0.0, px, py, psx, psy);
    const double ix = fx_ext * kicked, iy = fy_ext * kicked;
    res.error = std::max(res.error, std::hypot(px - px0 - ix, py - py0 - iy) / std::hypot(ix, iy));
    res.soil_gain = std::hypot(psx - psx0, psy - psy0) / std::hypot(ix, iy);
    for (std::size_t k = 0; k < sim.wheels().size(); ++k) {
      const SoilContactInterface& contact = *sim.wheels()[k].contact;
      for (int i = 0; i <= imax; ++i) {
        const bool now = contact.in_contact(i);
        std::uint8_t& before = was[k * std::size_t(imax + 1) + std::size_t(i)];
        if (now && !before) ++res.entered;
        if (!now && before) ++res.left;
        before = now;
      }
      res.max_contact = std::max(res.max_contact, contact.observables().n_contact);
      for (const ContactNodeReport& c : contact.contact_nodes()) res.edge_points += c.edge != 0.0 ? 1 : 0;
    }
  }
  std::printf("  %s: %d steps, momentum error %.3g of the external impulse, soil gained %.3f of it, "
              "%d contact entries, %d separations, up to %d contact points, %d edge points\n",
              integrator.c_str(), steps, res.error, res.soil_gain, res.entered, res.left, res.max_contact,
              res.edge_points);
  return res;
}

TEST(WheelMomentum, LandingConservesMomentumCentralDifference) {
  const MomentumResult r = run("central-difference");
  EXPECT_LT(r.error, 1e-9);
  EXPECT_GT(r.soil_gain, 0.3);  // the soil took a large share: the check is not trivial
  EXPECT_GE(r.entered, 5);
  EXPECT_GE(r.left, 2);
}

TEST(WheelMomentum, LandingConservesMomentumNewmarkExplicit) {
  const MomentumResult r = run("newmark-explicit");
  EXPECT_LT(r.error, 1e-9);
  EXPECT_GT(r.soil_gain, 0.3);
  EXPECT_GE(r.entered, 5);
  EXPECT_GE(r.left, 2);
}

TEST(WheelMomentum, LandingOnLongEdgesConservesMomentum) {
  const MomentumResult r = run("central-difference", {"domain.nodes_x=5", "domain.nodes_y=4", "wheel.touchdown_x=1.3"});
  EXPECT_LT(r.error, 1e-9);
  EXPECT_GT(r.soil_gain, 0.3);
  EXPECT_GT(r.edge_points, 10);  // the edges held the rim
}

// Two free wheels landing 1.5 m apart on the free-sided reference soil (the reference tire, the
// second touching down at 1.2 ft): each contact's forces and impulses are equal and opposite
// between its wheel and the soil, so the momentum of soil and both wheels changes by the external
// impulse alone, to the same round-off as one wheel's.
TEST(WheelMomentum, TwoWheelsLandingTogetherConserveMomentum) {
  std::string text = "[boundaries]\nbottom = \"free\"\nrear = \"free\"\nfront = \"free\"\n"
                     "[solver]\nend_time = 0.02\n";
  for (const auto& [name, x] : {std::pair{"front", "2.4"}, std::pair{"rear", "0.9"}})
    text += std::string("[[wheels]]\nname = \"") + name + "\"\ntouchdown_x = " + x + "\n";
  const MomentumResult r = run_scenario(parse_scenario(text, "two.toml"), "central-difference");
  EXPECT_LT(r.error, 1e-9);
  EXPECT_GT(r.soil_gain, 0.3);
  EXPECT_GE(r.entered, 10);  // both wheels' nodes entered contact
  EXPECT_GE(r.left, 2);
}

}  // namespace
}  // namespace wheelsoil
