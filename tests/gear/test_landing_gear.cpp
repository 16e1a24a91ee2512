// The landing gear of wheel.motion = "gear" (docs/model.md 5.5): limit cases of the two-mass
// model, the strut equation, the energy balance, and the inputs it refuses.
//  - Towed limit: a very large sprung mass (1e7 kg) keeps v_x (it carries the horizontal
//    inertia) and, with lift balancing all of its weight but the strut's preload P, keeps its
//    sink rate; a constant-force strut (an air volume of 1000 m^3: F_a = P (1 + n A s / V_0)
//    varies by 1e-5 over the stroke; an orifice of 1 m^2: F_h < 1e-3 N) then pushes the wheel
//    down with P, which is the towed wheel with wheel.load = P. The strut is locked until the
//    soil carries P: with the 10 ft/s sink rate it unlocks 3.4 ms after touch-down (with 0.4 m/s
//    only after 0.1 s, when the slowly lowered wheel has reached the towed wheel's sinkage). The
//    locked phase is the only difference, and it fades: asserted, mean drag over 0.05-0.13 s and
//    peak sinkage within 1 % (measured 0.1 % and 0.0 %) on a runway twice the reference length.
//  - Locked strut: below its preload the extended strut does not move (the top-out stop holds it
//    within F / k_e); a very large mass on it, with lift equal to weight and no sink rate, holds
//    the wheel at its height.
//  - Rigid limit: a strut with zero stroke and a very stiff stop (1e10 N/m: its deflection under
//    1e5 N is 1e-5 m) makes one rigid body of both masses: the free wheel of the summed mass with
//    the lift as an upward axle load. Both with the same fixed time step (the stiff stop limits
//    the gear's). Asserted: peak sinkage and mean drag within 1 %.
//  - Drop test on a very stiff elastic soil (E = 10 GPa): the wheel stops within 0.5 ms, so the
//    sprung mass follows the single-degree-of-freedom strut equation m_s s'' = m_s g (1 - K_L) -
//    F(s, s'), s(0) = 0, s'(0) = sink rate, integrated here with RK4. Asserted: largest stroke
//    within 2 % (the soil's deflection under the strut force, 1 cm, shortens it: measured
//    -0.4 %). The impact itself (the first 2 ms) is outside the one-mass equation: the 80 kg
//    wheel rebounds from the stiff soil, the stroke rate overshoots the sink rate and the orifice
//    force peaks 1.4 times the equation's (reported, not compared), which also slows the sprung
//    mass a little more than the equation does. So the force is compared with the equation
//    started from the simulated state at 5 ms, past the impact: largest force and stroke after it
//    within 2 %.
//  - The energy balance closes with the strut's energies (round-off).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "checkpoint_round_trip.hpp"
#include "gear/oleo_strut.hpp"
#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {
namespace {

constexpr double kG = 9.81;
const double kPreload = 9300.0 * 4.4482216152605;  // N, the reference axle load

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The reference landing's soil and grid with the tire of landing-gear-367-80.toml.
std::vector<std::string> tire(const std::string& angle) {
  return {"wheel.mass=80", "wheel.inertia=20", "wheel.speed=42.4", "wheel.angle=" + angle, "solver.end_time=0.05"};
}

// A gear of sprung mass m_s whose strut is the constant force kPreload (see the header).
std::vector<std::string> constant_force_gear(double sprung_mass, double lift_factor) {
  return {"wheel.motion=gear",
          "gear.sprung_mass=" + number(sprung_mass),
          "gear.lift_factor=" + number(lift_factor),
          "gear.strut.stroke=1",
          "gear.strut.piston_area=0.01",
          "gear.strut.air_pressure=" + number(kPreload / 0.01),
          "gear.strut.air_volume=1000",
          "gear.strut.orifice_area=1"};
}

struct Landing {
  std::vector<double> t, drag, sinkage, stroke, stroke_rate, strut_force, y_w;
  double energy_error = 0.0;
};

Landing land(std::vector<std::string> overrides) {
  Simulation sim(parse_scenario("", "gear_test.toml", overrides));
  Landing l;
  const double ke0 = sim.kinetic_energy();
  double supplied = 0.0;
  while (!sim.stop_reason()) {
    sim.step();
    const HistoryRecord& h = sim.history_record();
    l.t.push_back(h.time());
    l.drag.push_back(h.value("drag"));
    l.sinkage.push_back(h.value("sinkage"));
    l.stroke.push_back(h.value("strut_stroke"));
    l.stroke_rate.push_back(h.value("strut_velocity"));
    l.strut_force.push_back(h.value("strut_force"));
    l.y_w.push_back(h.value("y_w"));
    supplied = h.total(ColumnRole::external_work) + ke0;
    l.energy_error = std::max(l.energy_error, std::abs(h.energy_residual(ke0)) / std::abs(supplied));
  }
  return l;
}

double mean_after(const std::vector<double>& t, const std::vector<double>& q, double from) {
  double sum = 0.0, span = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k - 1] >= from) sum += 0.5 * (q[k] + q[k - 1]) * (t[k] - t[k - 1]), span += t[k] - t[k - 1];
  return sum / span;
}

double peak(const std::vector<double>& q) { return *std::max_element(q.begin(), q.end()); }

TEST(LandingGear, HeavyGearOnAConstantForceStrutIsTheTowedWheel) {
  const double ms = 1e7;
  std::vector<std::string> gear = tire("4.11"), towed = tire("4.11");
  for (auto* o : {&gear, &towed})
    for (const char* s : {"domain.length=\"24 ft\"", "domain.nodes_x=89", "solver.end_time=0.14"}) o->push_back(s);
  for (const std::string& s : constant_force_gear(ms, 1.0 - kPreload / (ms * kG))) gear.push_back(s);
  towed.push_back("wheel.motion=towed");
  towed.push_back("wheel.load=[0, " + number(kPreload) + "]");
  const Landing g = land(gear), w = land(towed);
  const double drag_g = mean_after(g.t, g.drag, 0.05), drag_w = mean_after(w.t, w.drag, 0.05);
  std::printf("  mean drag %.2f (gear) %.2f (towed) N/m, peak sinkage %.5f %.5f m, stroke %.4f m\n", drag_g, drag_w,
              peak(g.sinkage), peak(w.sinkage), peak(g.stroke));
  EXPECT_GT(peak(g.stroke), 0.005);  // the strut unlocked and compressed
  EXPECT_NEAR(drag_g / drag_w, 1.0, 0.01);
  EXPECT_NEAR(peak(g.sinkage) / peak(w.sinkage), 1.0, 0.01);
}

TEST(LandingGear, StrutStaysLockedBelowItsPreload) {
  // The reference tire's load on a strut preloaded to 10 times it, landing at 10 ft/s.
  std::vector<std::string> o = tire("4.11");
  for (const std::string& s : constant_force_gear(13600.0, 1.0)) o.push_back(s);
  o.push_back("gear.strut.air_pressure=" + number(10.0 * 13600.0 * kG / 0.01));
  const Landing l = land(o);
  const double preload = 10.0 * 13600.0 * kG, k_stop = 1e8;
  EXPECT_LT(peak(l.strut_force), preload);
  EXPECT_LE(peak(l.stroke), 0.0);  // never compressed
  double least = 0.0;
  for (double s : l.stroke) least = std::min(least, s);
  EXPECT_GE(least, -(preload + 1e5) / k_stop);  // held by the stop: s = (F - preload) / k_e
}

TEST(LandingGear, HugeMassOnALockedStrutHoldsTheWheelAtItsHeight) {
  std::vector<std::string> o = tire("0");
  for (const std::string& s : constant_force_gear(1e9, 1.0)) o.push_back(s);
  const Landing l = land(o);
  double moved = 0.0;
  for (double y : l.y_w) moved = std::max(moved, std::abs(y - l.y_w.front()));
  std::printf("  locked on 1e9 kg: wheel moved %.3g m, peak sinkage %.3g m\n", moved, peak(l.sinkage));
  // The stop's deflection under the largest strut force, F / k_e, is all the wheel may move.
  EXPECT_LT(moved, (kPreload + std::abs(peak(l.strut_force))) / 1e8);
  EXPECT_LT(peak(l.sinkage), 1e-3);
}

TEST(LandingGear, ZeroStrokeStiffStrutMakesOneRigidBody) {
  const double ms = 200.0, lift = 0.5 * ms * kG;
  std::vector<std::string> gear = tire("4.11"), rigid = tire("4.11");
  for (const char* s : {"wheel.motion=gear", "gear.sprung_mass=200", "gear.lift_factor=0.5", "gear.strut.stroke=0",
                               "gear.strut.piston_area=0.01", "gear.strut.air_pressure=1e6", "gear.strut.air_volume=0.01",
                               "gear.strut.orifice_area=1e-4", "gear.strut.end_stop_stiffness=1e10"})
    gear.push_back(s);
  rigid.push_back("wheel.mass=" + number(80.0 + ms));
  gear.push_back("solver.dt=5e-5");
  rigid.push_back("solver.dt=5e-5");
  rigid.push_back("wheel.load=[0, " + number(-lift) + "]");
  const Landing g = land(gear), r = land(rigid);
  const double drag_g = mean_after(g.t, g.drag, 0.01), drag_r = mean_after(r.t, r.drag, 0.01);
  std::printf("  mean drag %.2f (gear) %.2f (rigid) N/m, peak sinkage %.5f %.5f m\n", drag_g, drag_r, peak(g.sinkage),
              peak(r.sinkage));
  EXPECT_NEAR(drag_g / drag_r, 1.0, 0.01);
  EXPECT_NEAR(peak(g.sinkage) / peak(r.sinkage), 1.0, 0.01);
}

// The single-degree-of-freedom strut equation, RK4 with a step far below its time scales.
struct StrutPeaks {
  double stroke = 0.0, force = 0.0;
};

// Peaks of the stroke, and of the force after `after` seconds.
StrutPeaks strut_equation(const StrutParameters& p, double sprung_mass, double lift_factor, double s0,
                          double sink_rate) {
  const OleoStrut strut(p);
  auto accel = [&](double s, double v) {
    return kG * (1.0 - lift_factor) - strut.force(s, v).total() / sprung_mass;
  };
  double s = s0, v = sink_rate;
  const double h = 1e-6;
  StrutPeaks out;
  for (int k = 0; k < 400000 && v > -1e-9; ++k) {
    const double k1s = v, k1v = accel(s, v);
    const double k2s = v + 0.5 * h * k1v, k2v = accel(s + 0.5 * h * k1s, v + 0.5 * h * k1v);
    const double k3s = v + 0.5 * h * k2v, k3v = accel(s + 0.5 * h * k2s, v + 0.5 * h * k2v);
    const double k4s = v + h * k3v, k4v = accel(s + h * k3s, v + h * k3v);
    s += h / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    out.stroke = std::max(out.stroke, s);
    out.force = std::max(out.force, strut.force(s, v).total());
  }
  return out;
}

TEST(LandingGear, DropTestOnStiffSoilFollowsTheStrutEquation) {
  StrutParameters p;
  p.stroke = 0.5, p.piston_area = 0.01154, p.air_pressure = 4.4e6, p.air_volume = 7.29e-3;
  p.polytropic_exponent = 1.0, p.orifice_area = 191e-6, p.discharge_coefficient = 0.69, p.oil_density = 800.0;
  const double ms = 13600.0, sink = 3.05;
  const StrutPeaks ode = strut_equation(p, ms, 1.0, 0.0, sink);
  const Landing l = land({"soil.model=elastic", "soil.E=1e10", "domain.length=2", "domain.depth=1", "domain.nodes_x=21",
                          "domain.nodes_y=6", "domain.packing_y=0", "wheel.touchdown_x=1", "wheel.mass=80",
                          "wheel.inertia=20", "wheel.speed=" + number(sink), "wheel.angle=90", "solver.end_time=0.3",
                          "wheel.motion=gear",
                          "gear.sprung_mass=13600", "gear.strut.stroke=0.5", "gear.strut.piston_area=0.01154",
                          "gear.strut.air_pressure=4.4e6", "gear.strut.air_volume=7.29e-3",
                          "gear.strut.polytropic_exponent=1.0", "gear.strut.orifice_area=191e-6",
                          "gear.strut.discharge_coefficient=0.69", "gear.strut.oil_density=800"});
  // The equation from the simulated state just after 5 ms.
  std::size_t k1 = 0;
  while (l.t[k1] < 0.005) ++k1;
  const StrutPeaks later = strut_equation(p, ms, 1.0, l.stroke[k1], l.stroke_rate[k1]);
  double force_after = 0.0;
  for (std::size_t k = k1; k < l.t.size(); ++k) force_after = std::max(force_after, l.strut_force[k]);
  std::printf("  drop test: stroke %.5f m (ODE %.5f; from 5 ms %.5f), strut force after 5 ms %.0f N (ODE from 5 ms "
              "%.0f), at the impact %.0f N (ODE %.0f), wheel moved %.2g m\n",
              peak(l.stroke), ode.stroke, later.stroke, force_after, later.force, peak(l.strut_force), ode.force,
              peak(l.y_w) - l.y_w.front());
  EXPECT_NEAR(peak(l.stroke) / ode.stroke, 1.0, 0.02);
  EXPECT_NEAR(peak(l.stroke) / later.stroke, 1.0, 0.02);
  EXPECT_NEAR(force_after / later.force, 1.0, 0.02);
}

// The thrust on the sprung mass (horizontal_force) and a braking torque on the wheel are external
// work like the lift and the weights: the balance still closes, and the thrust carries the whole
// gear forward (a larger v_x at the end than without it).
TEST(LandingGear, ThrustAndBrakeKeepTheBalanceAndMoveTheGear) {
  const std::string file = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/landing-gear-367-80.toml";
  auto final_vx = [&](const std::vector<std::string>& overrides, double& worst) {
    Simulation sim(load_scenario(file, overrides));
    const double ke0 = sim.kinetic_energy();
    worst = 0.0;
    while (!sim.stop_reason()) {
      sim.step();
      const HistoryRecord& h = sim.history_record();
      worst = std::max(worst, std::abs(h.energy_residual(ke0)) / (h.total(ColumnRole::external_work) + ke0));
    }
    return sim.wheel()->vx();
  };
  double e0 = 0.0, e1 = 0.0;
  const double plain = final_vx({"solver.end_time=0.04"}, e0);
  const double pushed = final_vx({"solver.end_time=0.04", "gear.horizontal_force=1e5", "wheel.torque=-2000"}, e1);
  EXPECT_LT(e0, 1e-12);
  EXPECT_LT(e1, 1e-12);
  // 100 kN on 13.7 t for 0.04 s is 0.29 m/s; the brake's drag takes a little of it back.
  EXPECT_GT(pushed - plain, 0.1);
  EXPECT_LT(pushed - plain, 0.3);
}

TEST(LandingGear, EnergyBalanceClosesWithTheStrutTerms) {
  Simulation sim(load_scenario(std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/landing-gear-367-80.toml"));
  const double ke0 = sim.kinetic_energy();
  double worst = 0.0;
  while (!sim.stop_reason()) {
    sim.step();
    const HistoryRecord& h = sim.history_record();
    worst = std::max(worst, std::abs(h.energy_residual(ke0)) / (h.total(ColumnRole::external_work) + ke0));
  }
  const HistoryRecord& h = sim.history_record();
  EXPECT_LT(worst, 1e-12);  // round-off of sums of order KE(0) = 3e7 J/m
  EXPECT_GT(h.value("energy_strut_air"), 0.0);
  EXPECT_GT(h.value("energy_orifice"), 0.0);
  EXPECT_GT(h.value("strut_stroke"), 0.01);
}

// The sprung mass and the strut are in the checkpoint: a simulation restored from the state at
// step 100 continues to the same history row, bit for bit, as the one that ran on.
TEST(LandingGear, CheckpointRestoresTheGear) {
  const std::string file = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/landing-gear-367-80.toml";
  const HistoryRecord ra = testing::expect_checkpoint_continues(load_scenario(file), 100).second;
  EXPECT_GT(ra.value("strut_stroke"), 0.0);
}

TEST(LandingGear, InputsItRefuse) {
  auto refused = [](const std::vector<std::string>& overrides, const std::string& words) {
    try {
      parse_scenario("", "gear.toml", overrides);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  std::vector<std::string> gear = constant_force_gear(13600.0, 1.0);
  std::vector<std::string> with_load = gear;
  with_load.push_back("wheel.load=[0, 1000]");
  refused(with_load, "wheel.load");
  // Named by the option that made the table, not blamed on a file.
  refused({"gear.sprung_mass=1000"}, "--set gear.sprung_mass: [gear] is read only with wheel.motion = \"gear\"");
  refused({"wheel.motion=gear"}, "sprung_mass");
  std::vector<std::string> no_stroke = {"wheel.motion=gear", "gear.sprung_mass=1000"};
  refused(no_stroke, "stroke");
}

}  // namespace
}  // namespace wheelsoil
