// The surface load in time (model.md 4.2, docs/scenario.md [boundaries.surface_load]):
// - SurfaceLoad::pressure_at: linear between the points of `history`, exact at them, the first
//   and the last pressure held outside them; without a history the step of t_start and t_end;
// - the scenario reader: `history` in SI or with units, echoed in SI; refused with a message
//   naming the key and what it expects for non-increasing or negative times, points that are not
//   two values, fewer than two points, non-finite pressures, a nonzero first pressure after t = 0,
//   and history together with pressure, t_start or t_end;
// - physics: an elastic column in uniaxial strain loaded by a slow linear ramp reaches the
//   static settlement p H / C11, follows the quasi-static solution during the ramp, and the load
//   does the static elastic energy plus the damping's quasi-static dissipation;
// - restart: the history is part of the scenario's inputs (the checkpoint's scenario hash) and a
//   simulation restored mid-ramp continues bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

SurfaceLoad history_load(std::vector<std::array<double, 2>> points) {
  SurfaceLoad load;
  load.enabled = true;
  load.history = std::move(points);
  return load;
}

// The values below are dyadic fractions of small integers, so every interpolation is exact in
// binary floating point: EXPECT_EQ, no tolerance.
TEST(SurfaceLoadHistory, ExactAtThePointsAndLinearBetweenThem) {
  const SurfaceLoad load = history_load({{0.0, 0.0}, {1.0, 1000.0}, {3.0, -500.0}});
  EXPECT_EQ(load.pressure_at(0.0), 0.0);
  EXPECT_EQ(load.pressure_at(1.0), 1000.0);
  EXPECT_EQ(load.pressure_at(3.0), -500.0);
  EXPECT_EQ(load.pressure_at(0.25), 250.0);
  EXPECT_EQ(load.pressure_at(0.5), 500.0);
  EXPECT_EQ(load.pressure_at(2.0), 250.0);   // halfway from 1000 to -500
  EXPECT_EQ(load.pressure_at(2.5), -125.0);  // three quarters of the way
}

// Continuity at an interior point: one ulp before t = 1 the pressure is 1000 to within the slope
// times one ulp (1000 Pa/s * 1.1e-16 s), far below 1e-9 Pa.
TEST(SurfaceLoadHistory, ContinuousAtAnInteriorPoint) {
  const SurfaceLoad load = history_load({{0.0, 0.0}, {1.0, 1000.0}, {3.0, -500.0}});
  EXPECT_NEAR(load.pressure_at(std::nextafter(1.0, 0.0)), 1000.0, 1e-9);
  EXPECT_NEAR(load.pressure_at(std::nextafter(1.0, 2.0)), 1000.0, 1e-9);
}

// The rule of SurfaceLoad itself; the scenario reader refuses this history (a nonzero first
// pressure after t = 0), whose hold would load the soil from t = 0.
TEST(SurfaceLoadHistory, HoldsTheFirstPressureBeforeAndTheLastAfter) {
  const SurfaceLoad load = history_load({{1.0, 200.0}, {2.0, 400.0}});
  EXPECT_EQ(load.pressure_at(0.0), 200.0);
  EXPECT_EQ(load.pressure_at(-1.0), 200.0);
  EXPECT_EQ(load.pressure_at(std::numeric_limits<double>::quiet_NaN()), 200.0);
  EXPECT_EQ(load.pressure_at(2.0), 400.0);
  EXPECT_EQ(load.pressure_at(5.0), 400.0);
  EXPECT_EQ(load.pressure_at(1e300), 400.0);
}

TEST(SurfaceLoadHistory, WithoutAHistoryTheLoadIsTheStep) {
  SurfaceLoad load;
  load.enabled = true;
  load.pressure = 7.0;
  load.t_start = 1.0;
  load.t_end = 2.0;
  EXPECT_EQ(load.pressure_at(std::nextafter(1.0, 0.0)), 0.0);
  EXPECT_EQ(load.pressure_at(1.0), 7.0);  // on at t_start
  EXPECT_EQ(load.pressure_at(1.5), 7.0);
  EXPECT_EQ(load.pressure_at(2.0), 0.0);  // off at t_end
  EXPECT_TRUE(load.active(1.5));
  EXPECT_FALSE(load.active(2.0));
}

TEST(SurfaceLoadHistory, ActiveWhereEnabledAndNonzero) {
  SurfaceLoad load = history_load({{0.0, 0.0}, {1.0, 100.0}, {2.0, 0.0}});
  EXPECT_FALSE(load.active(0.0));  // the ramp starts at zero
  EXPECT_TRUE(load.active(0.5));
  EXPECT_FALSE(load.active(3.0));  // taken off by its last point
  load.enabled = false;
  EXPECT_EQ(load.pressure_at(1.0), 0.0);
  EXPECT_FALSE(load.active(1.0));
}

// --- Scenario reading --------------------------------------------------------------------------

std::string load_section(const std::string& keys) {
  return "[boundaries.surface_load]\n" + keys + "\n";
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_scenario(text, "history.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SurfaceLoadHistory, AValidHistoryParsesInSIAndIsEchoed) {
  const Scenario s = parse_scenario(
      load_section("history = [[0, 0], [\"10 ms\", \"50 kPa\"], [0.05, 5e4]]\nx_max = 2.0"),
      "history.toml");
  const SurfaceLoad& l = s.boundaries.surface_load;
  EXPECT_TRUE(l.enabled);
  // "10 ms" and "50 kPa" convert by exact decimal factors: 0.01 and 5e4 as the parser writes them.
  const std::vector<std::array<double, 2>> expected{{0.0, 0.0}, {0.01, 5e4}, {0.05, 5e4}};
  EXPECT_EQ(l.history, expected);
  EXPECT_EQ(l.x_max, 2.0);
  EXPECT_EQ(l.pressure_at(0.005), 2.5e4);  // halfway up the ramp (0.005/0.01 = 0.5 exactly)
  const nlohmann::json& echo = s.inputs["boundaries"]["surface_load"];
  EXPECT_EQ(echo["history"],
            nlohmann::json::parse("[[0.0, 0.0], [0.01, 50000.0], [0.05, 50000.0]]"));
  // The history replaces the step: its keys are neither read nor echoed.
  EXPECT_FALSE(echo.contains("pressure"));
  EXPECT_FALSE(echo.contains("t_start"));
  EXPECT_FALSE(echo.contains("t_end"));
  // A history that starts later at zero pressure is accepted.
  EXPECT_EQ(error_of(load_section("history = [[0.01, 0], [0.02, 5e4]]")), "");
}

TEST(SurfaceLoadHistory, AHistoryWithSetParses) {
  const Scenario s = parse_scenario("", "history.toml",
                                    {"boundaries.surface_load.history=[[0, 0], [0.1, \"5 kPa\"]]"});
  const std::vector<std::array<double, 2>> expected{{0.0, 0.0}, {0.1, 5e3}};
  EXPECT_EQ(s.boundaries.surface_load.history, expected);
}

// Each refused input: the message names the key (with the file and line) and what it expects.
void expect_refused(const std::string& keys, const std::string& expected,
                    const std::string& found) {
  const std::string m = error_of(load_section(keys));
  SCOPED_TRACE(keys);
  EXPECT_NE(m.find("history.toml:2: key 'boundaries.surface_load.history'"), std::string::npos)
      << m;
  EXPECT_NE(m.find("expected " + expected), std::string::npos) << m;
  EXPECT_NE(m.find("found " + found), std::string::npos) << m;
}

TEST(SurfaceLoadHistory, NonIncreasingTimesAreRefused) {
  expect_refused("history = [[0, 0], [0.02, 1e3], [0.01, 2e3]]", "strictly increasing times t",
                 "point 3, [0.01, 2000] (SI) after point 2, [0.02, 1000] (SI)");
  expect_refused("history = [[0, 0], [0.02, 1e3], [0.02, 2e3]]", "strictly increasing times t",
                 "point 3, [0.02, 2000] (SI) after point 2");
}

TEST(SurfaceLoadHistory, PointsThatAreNotTwoValuesAreRefused) {
  expect_refused("history = [[0, 0], [0.01]]", "points [t, p] of two values", "an array [ 0.01 ]");
  expect_refused("history = [[0, 0], [0.01, 1e3, 2e3]]", "points [t, p] of two values",
                 "an array [ 0.01, 1000.0, 2000.0 ]");
  expect_refused("history = [0, 1e3]", "points [t, p] of two values", "0");
  expect_refused("history = \"ramp\"", "an array of points [[t, p], ...]", "\"ramp\"");
  // A value of the wrong dimension inside a point is named with its dimension.
  expect_refused("history = [[0, 0], [\"5 m\", 1e3]]", "a time", "\"5 m\", which is a length");
}

TEST(SurfaceLoadHistory, NegativeTimesAndNonFinitePressuresAreRefused) {
  expect_refused("history = [[-0.01, 0], [0.01, 1e3]]", "times t >= 0 s",
                 "point 1, [-0.01, 0] (SI)");
  expect_refused("history = [[0, 0], [0.01, nan]]", "finite pressures p", "point 2, [0.01, nan]");
  expect_refused("history = [[0, 0], [0.01, inf]]", "finite pressures p", "point 2, [0.01, inf]");
}

TEST(SurfaceLoadHistory, FewerThanTwoPointsAreRefused) {
  expect_refused("history = [[0, 1e3]]", "at least two points [[t, p], ...]", "1 point");
  expect_refused("history = []", "at least two points [[t, p], ...]", "0 points");
}

TEST(SurfaceLoadHistory, ANonzeroFirstPressureAfterTimeZeroIsRefused) {
  expect_refused("history = [[0.01, 5e4], [0.02, 5e4]]",
                 "a first point at t = 0, or at zero pressure", "point 1, [0.01, 50000] (SI)");
}

TEST(SurfaceLoadHistory, HistoryWithPressureOrStepTimesIsRefused) {
  const std::string expected =
      "either history or pressure, t_start and t_end (history replaces pressure, t_start and "
      "t_end; give one or the other)";
  expect_refused("history = [[0, 0], [0.01, 1e3]]\npressure = 1e3", expected,
                 "both history and pressure");
  expect_refused("history = [[0, 0], [0.01, 1e3]]\nt_start = 0.0", expected,
                 "both history and t_start");
  expect_refused("history = [[0, 0], [0.01, 1e3]]\nt_end = 1.0", expected,
                 "both history and t_end");
  // Also when the history comes with --set onto a file that has a pressure.
  const std::string m = error_of(load_section("pressure = 1e3"),
                                 {"boundaries.surface_load.history=[[0, 0], [0.01, 1e3]]"});
  EXPECT_NE(m.find("--set boundaries.surface_load.history: expected " + expected),
            std::string::npos)
      << m;
}

// --- Physics: a slow ramp on an elastic column --------------------------------------------------
//
// A column of height H in uniaxial strain: rollers on the rear and front sides, a fixed bottom,
// the whole free surface loaded, weightless linear elastic soil with mass-proportional damping c.
// The load rises linearly from 0 at t = 0 to p at T_r (20 wave transit times H/c_d) and is then
// held for T_h (the hold after the last point). Static solution: the surface settles
// u_s = p H / C11, C11 = E(1-nu)/((1+nu)(1-2nu)); the bilinear elements reproduce this uniform
// strain exactly (patch test), and the load on a surface that stays flat and keeps its length is
// p times the width w at any settlement.
//
// During the ramp (rate s' = u_s / T_r, y down from the surface) the continuum has the exact
// particular solution
//   u_q(y, t) = s' t (1 - y/H) + du(y),  C11 du'' = c rho s' (1 - y/H), du'(0) = 0, du(H) = 0,
// the linear quasi-static field moving at a steady velocity (no inertia) plus the deflection by
// the damping force -c rho s' (1 - y/H): du(0) = -s' tau, so the surface lags the static
// settlement of the current load by the time tau = c H^2 / (3 c_d^2). Then the load does the work
// (1/2) p u_s w (1 + 2 tau / T_r): (1/2) p u_s w is stored, the rest is the damping's dissipation
// c rho u_s^2 H w / (3 T_r).
// The start at rest adds a free vibration d = u - u_q (d = -du, d_t = -s' (1 - y/H) at t = 0).
// Its modes, omega_k = (2k - 1) pi c_d / (2H), are all underdamped for c < 2 omega_1 and then all
// decay as exp(-c t / 2) (mass-proportional damping), from an amplitude below
// (tau + 1/omega_1) s' = 0.07 u_s here. It does the work -(p / T_r) w int d(0, t) dt on the ramp
// (p d at T_r has decayed; in the hold p is constant), and integrating the wave equation in time,
// int d dt is the static deflection under the force per volume -rho d_t - c rho d at t = 0:
// int d(0, t) dt = -s' (H^2 / (3 c_d^2)) (1 - (2/5) (c H / c_d)^2), so that
//   W = (1/2) p u_s w [1 + 2 tau / T_r + 2 H^2 / (3 c_d^2 T_r^2) (1 - (2/5) (c H / c_d)^2)].
struct RampResult {
  double settlement_mid;     // surface settlement at the first step at or after T_r / 2, m
  double time_mid;           // that step's time, s
  double settlement_end;     // at the end, T_r + T_h, m
  double load_work;          // work of the surface load on the model's width w, J/m
  double internal_work;      // work of the stresses (the stored elastic energy), J/m
  double static_settlement;  // u_s = p H / C11, m
  double ramp_time;          // T_r, s
  double lag_time;           // tau, s
  double static_energy;      // (1/2) p u_s w, J/m
  double start_work;         // the free vibration's work over (1/2) p u_s w
};

RampResult run_slow_ramp() {
  const double depth = 1.0, e = 1e7, nu = 0.3, rho = 2000.0;
  const int elements_deep = 20;
  const double h = depth / elements_deep, width = 2.0 * h;
  const double c11 = e * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double cd = std::sqrt(c11 / rho);
  const double omega1 = std::numbers::pi * cd / (2.0 * depth);
  const double damping = omega1;  // damping ratio 1/2 of the fundamental mode
  const double ramp = 20.0 * depth / cd, hold = 0.15;
  const double pressure = 1e-4 * c11;  // strain 1e-4
  BoundaryConditions bc;
  bc[BoundarySide::surface] = BoundaryType::free;
  bc[BoundarySide::bottom] = BoundaryType::fixed;
  bc[BoundarySide::rear] = BoundaryType::roller;
  bc[BoundarySide::front] = BoundaryType::roller;
  bc.surface_load = history_load({{0.0, 0.0}, {ramp, pressure}});
  SoilSettings settings = testing::weightless(rho);  // small strain
  settings.damping = damping;
  SoilModel soil(make_rectangular_mesh(width, depth, 3, elements_deep + 1, 0.0, 0.0),
                 testing::elastic(e, nu), settings, bc);
  const std::size_t surface = soil.mesh().node(1, 0);

  SoilSystem system(soil);
  auto integ =
      make_integrator(IntegratorKind::central_difference, TimeStepControl{0.5, std::nullopt});
  integ->initialize(system, 0.0);
  RampResult r{};
  r.time_mid = -1.0;
  while (integ->time() < ramp + hold) {
    integ->step(system);
    if (r.time_mid < 0.0 && integ->time() >= 0.5 * ramp)
      r.time_mid = integ->time(), r.settlement_mid = soil.nodes().uy[surface];
  }
  r.settlement_end = soil.nodes().uy[surface];
  r.load_work = soil.energies().surface_load_work;
  r.internal_work = soil.energies().internal_work;
  r.static_settlement = pressure * depth / c11;
  r.ramp_time = ramp;
  r.lag_time = damping * depth * depth / (3.0 * cd * cd);
  r.static_energy = 0.5 * pressure * r.static_settlement * width;
  const double chd = damping * depth / cd;
  r.start_work = 2.0 * depth * depth / (3.0 * cd * cd * ramp * ramp) * (1.0 - 0.4 * chd * chd);
  return r;
}

// One run for the three tests below (about 1300 steps of 40 elements).
const RampResult& slow_ramp() {
  static const RampResult result = run_slow_ramp();
  return result;
}

// After the hold of 0.15 s the vibration that the end of the ramp starts (from the lag du and the
// ramp's velocity, below 0.07 u_s) has decayed by exp(-c T_h / 2) = 6e-5, to 4e-6 u_s; the static
// settlement itself is exact. Tolerance 1e-4 u_s. (A load that dropped after its last point would
// leave no settlement; a step would have decayed to the same settlement, which the mid-ramp and
// work checks below tell apart.)
TEST(SurfaceLoadHistory, SlowRampEndsAtTheStaticSettlement) {
  const RampResult& r = slow_ramp();
  std::printf("  settlement at the end / (p H / C11) - 1: %.2e\n",
              r.settlement_end / r.static_settlement - 1.0);
  EXPECT_NEAR(r.settlement_end / r.static_settlement, 1.0, 1e-4);
}

// At T_r / 2 (0.12 s) the free vibration of the start has decayed by exp(-c t / 2) = 4e-4, to
// 3e-5 u_s; the lumped-mass grid of 20 elements has the continuum's lag (0.026 u_s) to
// O((h/H)^2) = 2.5e-3 of itself, 7e-5 u_s. Tolerance 3e-4 u_s: below the lag, and below the
// 1e-3 u_s by which a load one time step late would differ.
TEST(SurfaceLoadHistory, SlowRampFollowsTheQuasiStaticSolution) {
  const RampResult& r = slow_ramp();
  const double expected = (r.time_mid - r.lag_time) / r.ramp_time;
  ASSERT_GT(r.lag_time / r.ramp_time, 0.02);  // the lag is large enough to be seen
  std::printf("  settlement at T_r/2 / u_s: %.6f, quasi-static %.6f (lag %.4f)\n",
              r.settlement_mid / r.static_settlement, expected, r.lag_time / r.ramp_time);
  EXPECT_NEAR(r.settlement_mid / r.static_settlement, expected, 3e-4);
}

// The stored energy at the end is (1/2) p u_s w to twice the settlement's error; tolerance 2e-4.
// The load's work, W above, is 1.052 times it (the free vibration's part is 2e-5 here); the
// grid has the lag's share 0.052 to O((h/H)^2), 1.3e-4: tolerance 5e-4 (a step load does twice
// the stored energy, a ramp without the damping's dissipation 1.0 times it).
TEST(SurfaceLoadHistory, SlowRampLoadWorkIsTheElasticEnergyPlusTheQuasiStaticDissipation) {
  const RampResult& r = slow_ramp();
  const double expected = 1.0 + 2.0 * r.lag_time / r.ramp_time + r.start_work;
  std::printf("  stored / (p u_s w / 2) - 1: %.2e; load work / (p u_s w / 2): %.6f, theory %.6f\n",
              r.internal_work / r.static_energy - 1.0, r.load_work / r.static_energy, expected);
  EXPECT_NEAR(r.internal_work / r.static_energy, 1.0, 2e-4);
  EXPECT_NEAR(r.load_work / r.static_energy, expected, 5e-4);
}

// --- Restart ------------------------------------------------------------------------------------

// The soil alone on a small grid (dt about 0.5 ms), loaded up to 20 kPa in 8 ms and down to
// 10 kPa at 16 ms.
std::string ramp_scenario(const std::string& history) {
  return "[domain]\nlength = 2.0\ndepth = 1.0\nnodes_x = 9\nnodes_y = 5\n"
         "[wheel]\nenabled = false\n"
         "[boundaries.surface_load]\nhistory = " +
         history +
         "\n"
         "[solver]\nend_time = 0.1\n"
         "[output]\nfigures = false\nvtk = false\n";
}
const char* const kHistory = "[[0, 0], [\"8 ms\", \"20 kPa\"], [\"16 ms\", \"10 kPa\"]]";

// A restart re-reads the scenario (checkpoint.hpp): a checkpoint is taken up only by a scenario
// with the same inputs, so a changed history must change them.
TEST(SurfaceLoadHistory, TheHistoryIsPartOfTheScenarioHash) {
  const Simulation a(parse_scenario(ramp_scenario(kHistory), "ramp.toml"));
  const Simulation same(parse_scenario(ramp_scenario(kHistory), "ramp.toml"));
  const Simulation other(parse_scenario(
      ramp_scenario("[[0, 0], [\"8 ms\", \"20 kPa\"], [\"16 ms\", \"11 kPa\"]]"), "ramp.toml"));
  EXPECT_EQ(a.scenario_hash(), same.scenario_hash());
  EXPECT_NE(a.scenario_hash(), other.scenario_hash());
}

// The load is a function of the time alone, and the time is in the checkpoint: a simulation
// restored from a state on the ramp continues to the same history row, bit for bit, as the one
// that ran on.
TEST(SurfaceLoadHistory, ARestoredSimulationContinuesTheHistoryBitForBit) {
  const Scenario scenario = parse_scenario(ramp_scenario(kHistory), "ramp.toml");
  Simulation a(scenario);
  while (a.time() < 0.004) a.step();
  ASSERT_LT(a.time(), 0.008);  // the checkpoint is taken on the ramp
  ArchiveWriter writer;
  Archive save(writer);
  a.visit(save);
  int steps = 0;
  for (; a.time() < 0.02; ++steps) a.step();  // past both later points
  Simulation b(scenario);
  ArchiveReader reader(writer.bytes());
  Archive load(reader);
  b.visit(load);
  for (int k = 0; k < steps; ++k) b.step();
  EXPECT_EQ(a.time(), b.time());
  EXPECT_GT(a.soil().energies().surface_load_work, 0.0);
  const HistoryRecord &ra = a.history_record(), &rb = b.history_record();
  ASSERT_EQ(ra.columns().size(), rb.columns().size());
  for (std::size_t c = 0; c < ra.columns().size(); ++c)
    EXPECT_EQ(ra.columns()[c].value, rb.columns()[c].value) << ra.columns()[c].name;
}

}  // namespace
}  // namespace wheelsoil
