// The wing lift of a ground roll (gear.lift_law = "speed-squared", docs/model.md 5.5): the lift
// on the sprung mass is K_L m_s g (v_x / v_x0)^2, falling as the aircraft slows.
//  - On the gear landing braked hard (300 kN on its 13.7 t share: 22 m/s^2), the history's `lift`
//    is K_L m_s g / b (v_x / v_x0)^2 with the row's v_x. The lift is taken at the force
//    evaluation and the row after the step's kick, which moves v_x by a_x dt = 22 m/s^2 x
//    2.4e-4 s = 5e-3 m/s (1.3e-4 of v_x, 2.6e-4 of its square): asserted within 1e-3.
//  - The energy balance closes with the lift's work (round-off, as with a constant lift).
//  - The constant law's runs are those of today (every other gear test); the speed-squared law
//    is refused for a wheel that starts without a forward speed.
//  - A checkpoint continues the run bit for bit (the lift is a function of the state).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "checkpoint_round_trip.hpp"
#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

const std::string kGear = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/landing-gear-367-80.toml";

std::vector<std::string> braked_roll() {
  return {"gear.lift_law=speed-squared", "gear.horizontal_force=-3e5", "solver.end_time=0.04"};
}

TEST(LiftLaw, SpeedSquaredLiftFollowsTheAxleSpeedAndKeepsTheBalance) {
  const Scenario s = load_scenario(kGear, braked_roll());
  const GearParameters& g = s.wheels.front().gear;
  const double b = s.wheels.front().wheel.width, gravity = s.soil.gravity;
  const double lift0 = g.lift_factor * g.sprung_mass * gravity / b;
  Simulation sim(s);
  const double vx0 = sim.wheel()->vx(), ke0 = sim.kinetic_energy();
  double worst_lift = 0.0, worst_balance = 0.0, vx_end = vx0;
  while (!sim.stop_reason()) {
    sim.step();
    const HistoryRecord h = sim.history_record();
    const double vx = h.value("vx_w");
    worst_lift = std::max(worst_lift, std::abs(h.value("lift") / (lift0 * (vx / vx0) * (vx / vx0)) - 1.0));
    worst_balance =
        std::max(worst_balance, std::abs(h.energy_residual(ke0)) / (h.total(ColumnRole::external_work) + ke0));
    vx_end = vx;
  }
  EXPECT_LT(worst_lift, 1e-3);
  EXPECT_LT(worst_balance, 1e-12);  // round-off of sums of order KE(0) = 3e7 J/m
  // 300 kN for 0.04 s on 13.7 t takes about 0.9 m/s: the lift has fallen by about 4 %.
  EXPECT_LT(vx_end, vx0 - 0.5);
  EXPECT_LT(sim.sprung_mass()->lift(), lift0 * 0.98);
}

TEST(LiftLaw, ConstantLawHasNoLiftColumn) {
  Simulation sim(load_scenario(kGear, {"solver.end_time=0.001"}));
  EXPECT_FALSE(sim.history_record().has("lift"));
  EXPECT_DOUBLE_EQ(sim.sprung_mass()->lift(), sim.scenario().wheels.front().gear.lift_factor *
                                                   sim.scenario().wheels.front().gear.sprung_mass *
                                                   sim.scenario().soil.gravity / sim.wheel()->width());
}

TEST(LiftLaw, SpeedSquaredNeedsAForwardSpeed) {
  try {
    load_scenario(kGear, {"gear.lift_law=speed-squared", "wheel.angle=90"});
    ADD_FAILURE() << "accepted a straight-down start";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("without a forward speed"), std::string::npos) << e.what();
  }
  try {
    load_scenario(kGear, {"gear.lift_law=speed-squared", "wheel.speed=0"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lift_law"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("without a forward speed"), std::string::npos) << e.what();
  }
}

TEST(LiftLaw, CheckpointContinuesTheRoll) {
  const HistoryRecord row = testing::expect_checkpoint_continues(load_scenario(kGear, braked_roll()), 100).second;
  EXPECT_TRUE(row.has("lift"));
}

}  // namespace
}  // namespace wheelsoil
