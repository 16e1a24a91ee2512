// A soil domain that follows the wheel (domain.follow_wheel, model.md 2.11):
//  - the keys' refusals (exit 2 with the reason);
//  - a soil at rest under gravity shifted 100 times stays at rest to round-off, and the shifts
//    take out no kinetic energy beyond round-off;
//  - a shift with the wheel inside the window changes nothing the wheel sees;
//  - a towed wheel's run with more than 50 shifts equals the same run on a long fixed domain;
//  - a rough strip's entering columns carry its profile and start at rest;
//  - a flat `line` surface gives exactly the rectangle's run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "checkpoint_round_trip.hpp"
#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

constexpr const char* kRestScenario = R"(
[domain]
length = 5.0
depth = 2.0
nodes_x = 51
nodes_y = 11
follow_wheel = true
runway_length = 20.0
[boundaries]
firm_base_depth = 4.0
[wheel]
enabled = false
)";

double largest_speed(const Simulation& sim) {
  const NodalState& s = sim.soil().nodes();
  double vmax = 0.0;
  for (std::size_t n = 0; n < sim.soil().node_count(); ++n) vmax = std::max({vmax, std::abs(s.vx[n]), std::abs(s.vy[n])});
  return vmax;
}

std::string refusal(const std::string& text) {
  try {
    Simulation sim(parse_scenario(text, "refused.toml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FollowingWindow, RefusesWhatCannotShiftByWholeColumns) {
  const std::string base = "[domain]\nfollow_wheel = true\nrunway_length = 10.0\n";
  EXPECT_NE(refusal(base + "packing_x = 1.0\n").find("'domain.packing_x'"), std::string::npos);
  EXPECT_NE(refusal("[domain]\nrunway_length = 10.0\n").find("follow_wheel = true"), std::string::npos);
  EXPECT_NE(refusal("[domain]\nfollow_wheel = true\n").find("'domain.runway_length'"), std::string::npos);
  // The lead defaults to the depth (4 ft); a window no longer than it keeps nothing behind.
  EXPECT_NE(refusal(base + "length = 1.0\n").find("'domain.depth'"), std::string::npos);
  EXPECT_NE(refusal(base + "window_lead = 5.0\n").find("'domain.window_lead'"), std::string::npos);
  EXPECT_NE(refusal(base + "[domain.surface]\ntype = \"line\"\nfrom = [0.0, 0.0]\nto = [5.0, 0.0]\n")
                .find("to at least x = 13.6576"),
            std::string::npos);
  EXPECT_NE(refusal(base + "[domain.surface]\ntype = \"line\"\nfrom = [0.0, 0.0]\nto = [20.0, 0.0]\n"
                           "[soil]\nmodel = \"modified-cam-clay\"\n")
                .find("modified-cam-clay"),
            std::string::npos);
}

// The residual force (3.18) holds the geostatic state at rest to round-off (accelerations ~1e-12
// m/s^2, tests/grid/test_uneven_surface.cpp); a shift keeps each node's force as it was (the cut's
// constant force is what the leaving elements exerted) and the entering column is the start's, so
// the shifted soil must stay at rest to the same bound of 1e-8 m/s. The kinetic energy the shifts
// take out is then at most 100 columns of mass m_col at that speed, 100 m_col (1e-8)^2 / 2.
TEST(FollowingWindow, ASoilAtRestShiftedAHundredTimesStaysAtRest) {
  Simulation still(parse_scenario(kRestScenario, "rest.toml"));
  Simulation shifted(parse_scenario(kRestScenario, "rest.toml"));
  for (int k = 0; k < 2000; ++k) {
    still.step();
    shifted.step();
    if (k % 20 == 0) {
      ASSERT_TRUE(shifted.shift_window());
    }
  }
  EXPECT_EQ(shifted.window()->shifts(), 100);
  EXPECT_LT(largest_speed(still), 1e-8);
  EXPECT_LT(largest_speed(shifted), 1e-8);
  double column_mass = 0.0;
  for (int j = 0; j <= shifted.soil().mesh().jmax; ++j)
    column_mass += shifted.soil().nodes().mass[shifted.soil().mesh().node(25, j)];
  EXPECT_LT(std::abs(shifted.soil().energies().window), 100.0 * 0.5 * column_mass * 1e-16);
  // Runway coordinates: the window's rear has moved by 100 columns of 0.1 m.
  EXPECT_NEAR(shifted.soil().mesh().x[0], 10.0, 1e-12);
  EXPECT_NEAR(shifted.soil().mesh().x[shifted.soil().mesh().node(50, 3)], 15.0, 1e-12);
}

// A towed wheel on elastic soil A at 10 m/s; `window`: the domain keys of the window or the long
// fixed domain (both of one spacing, 0.05 m, and the same boundaries: transmitting sides, a firm
// base). Every 5th history row: time, drag ratio, sinkage.
struct Sample {
  double t, drag_ratio, sinkage;
};
std::string towed_scenario(const std::string& window, double touchdown_x = 1.0) {
  return "[domain]\ndepth = 1.2\nnodes_y = 10\n" + window + R"(
[boundaries]
firm_base_depth = 3.0
[soil]
model = "elastic"
[wheel]
radius = 0.3
width = 0.15
mass = 20.0
load = [0.0, 4000.0]
motion = "towed"
speed = 10.0
omega = 33.333
touchdown_x = )" + std::to_string(touchdown_x) + R"(
[solver]
end_time = 0.62
)";
}
std::vector<Sample> towed_run(Simulation& sim) {
  std::vector<Sample> out;
  while (!sim.stop_reason()) {
    sim.step();
    const HistoryRecord r = sim.history_record();
    out.push_back({sim.time(), r.value("drag_ratio"), r.value("sinkage")});
  }
  return out;
}
double mean_of(const std::vector<Sample>& s, double from, double to, double Sample::* field) {
  double sum = 0.0;
  int n = 0;
  for (const Sample& x : s)
    if (x.t >= from && x.t < to) sum += x.*field, ++n;
  return n ? sum / n : NAN;
}

// Inside the window both runs solve the same equations; they differ only where the window ends:
// its transmitting front 4 m ahead of the contact patch and its rear, which cuts the soil 4 m
// behind it, against 3-9 m of the long domain. At that distance the wheel's field of a 0.3 m
// wheel on 1.2 m of soil has decayed, and what the ends reflect changes the wheel's sinkage by
// less than 2 % in every 10 ms (measured: 0.3 % with 61 shifts) and the mean drag ratio over the
// common travel by less than 2 % (measured 0.5 %). The 10 ms means of the drag ratio carry the ripple of the
// nodes passing under the rim (a node every 5 ms), of +-0.01 about a mean of 0.009 in both runs:
// they must agree within 0.02 (2 % of the load; measured: 0.014).
TEST(FollowingWindow, ATowedWheelOnTheWindowEqualsTheSameRunOnALongFixedDomain) {
  Simulation follow(parse_scenario(
      towed_scenario("length = 8.0\nnodes_x = 161\nfollow_wheel = true\nrunway_length = 6.0\nwindow_lead = 4.0\n"),
      "follow.toml"));
  Simulation fixed(parse_scenario(towed_scenario("length = 10.0\nnodes_x = 201\n"), "fixed.toml"));
  const std::vector<Sample> a = towed_run(follow), b = towed_run(fixed);
  EXPECT_GE(follow.window()->shifts(), 50);
  const double end = std::min(a.back().t, b.back().t);
  for (double t = 0.05; t + 0.01 < end; t += 0.01) {
    const double sa = mean_of(a, t, t + 0.01, &Sample::sinkage), sb = mean_of(b, t, t + 0.01, &Sample::sinkage);
    EXPECT_NEAR(sa, sb, 0.02 * std::abs(sb)) << "sinkage, 10 ms from t = " << t;
    EXPECT_NEAR(mean_of(a, t, t + 0.01, &Sample::drag_ratio), mean_of(b, t, t + 0.01, &Sample::drag_ratio), 0.02)
        << "drag ratio, 10 ms from t = " << t;
  }
  const double da = mean_of(a, 0.05, end, &Sample::drag_ratio), db = mean_of(b, 0.05, end, &Sample::drag_ratio);
  EXPECT_NEAR(da, db, 0.02 * std::abs(db));
  // The window's energy balance stays exact: the kinetic energy its shifts take out is booked.
  const HistoryRecord r = follow.history_record();
  EXPECT_GT(r.value("energy_window"), 0.0);
}

// Shifts with the wheel in the middle of a 6 m window: they move what the wheel sees with it, so
// its sinkage 150 steps later is that of the run without them to within what moving both window
// ends by 30 columns (1.5 m; the rear stays 1.5 m behind the patch, the front 4 m ahead) changes,
// by the argument of the test above 2 % at most (measured 2e-5).
TEST(FollowingWindow, ShiftsChangeNothingTheWheelSees) {
  const std::string text = towed_scenario(
      "length = 6.0\nnodes_x = 121\nfollow_wheel = true\nrunway_length = 4.0\nwindow_lead = 0.5\n", 3.0);
  Simulation plain(parse_scenario(text, "plain.toml")), shifted(parse_scenario(text, "shifted.toml"));
  for (int k = 0; k < 300; ++k) {
    plain.step();
    shifted.step();
    if (k >= 150 && k % 5 == 0) {
      ASSERT_TRUE(shifted.shift_window());
    }
  }
  EXPECT_EQ(plain.window()->shifts(), 0);
  EXPECT_EQ(shifted.window()->shifts(), 30);
  const double s0 = plain.contact()->observables().sinkage, s1 = shifted.contact()->observables().sinkage;
  EXPECT_NEAR(s1, s0, 0.02 * s0);
}

// A checkpoint written between shifts, read into a new simulation, continues to the history of
// the run that was not interrupted, bit for bit: the window's offset (the soil's reference
// coordinates), its record of the departed surface and the contact's shifted state are in it.
TEST(FollowingWindow, RestartAcrossShiftsIsBitIdentical) {
  // A Lagrangian soil, and an ALE one remapped every 10 steps (its mesh motion shifts too). The
  // window shifts from the first steps on (the lead reaches behind the wheel's start): by the
  // checkpoint at step 150 and after it.
  for (const char* motion : {"", "[solver]\nmesh_motion = \"ale\"\n"}) {
    SCOPED_TRACE(motion);
    std::string text = towed_scenario(
        "length = 6.0\nnodes_x = 121\nfollow_wheel = true\nrunway_length = 4.0\nwindow_lead = 5.5\n");
    if (*motion) text.replace(text.find("[solver]\n"), 9, motion);
    const Scenario scenario = parse_scenario(text, "restart.toml");
    Simulation halfway(scenario);
    for (int s = 0; s < 150; ++s) halfway.step();
    ASSERT_GT(halfway.window()->shifts(), 5);
    const auto [saved, last] = testing::expect_checkpoint_continues(scenario, 150);
    EXPECT_GT(last.value("window_x"), halfway.soil().mesh().x[0]);
  }
}

// A rough strip (ISO 8608 class D) over the whole runway: the entering columns are meshed on the
// profile at their runway x, and the soil stays at rest through the shifts to the bound above.
TEST(FollowingWindow, ARoughStripsEnteringColumnsCarryItsProfileAndStartAtRest) {
  Simulation sim(parse_scenario(R"(
[domain]
length = 10.0
depth = 4.0
nodes_x = 101
nodes_y = 11
packing_y = 0.4
follow_wheel = true
runway_length = 30.0
[domain.surface]
type = "iso8608"
from = [0.0, 0.0]
to = [45.0, 0.0]
class = "D"
seed = 5
[boundaries]
firm_base_depth = 6.0
[wheel]
enabled = false
)", "rough.toml"));
  const FollowingWindow& window = *sim.window();
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    if (k % 20 == 0) {
      ASSERT_TRUE(sim.shift_window());
    }
  }
  EXPECT_LT(largest_speed(sim), 1e-8);
  const StructuredMesh& mesh = sim.soil().mesh();
  // The surface nodes are the runway profile's, 100 columns on.
  for (int i : {0, 37, mesh.imax}) {
    EXPECT_NEAR(mesh.x[mesh.node(i, 0)], 10.0 + 0.1 * i, 1e-9);
    EXPECT_DOUBLE_EQ(mesh.y[mesh.node(i, 0)], window.runway().y(std::size_t(100 + i)));
  }
  EXPECT_NE(mesh.y[mesh.node(mesh.imax, 0)], 0.0);  // the profile, not a flat column
  EXPECT_EQ(mesh.y[mesh.node(mesh.imax, mesh.jmax)], 4.0);  // the flat bottom
}

// Two tires on one soil (scenarios/tandem-gear-367-80.toml, 1.42 m apart): the window follows the
// front one's patch and keeps the rear one's inside; the run ends after the first wheel's runway.
TEST(FollowingWindow, AWindowKeepsBothTiresOfATandemInside) {
  Simulation sim(load_scenario(std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/tandem-gear-367-80.toml",
                               {"domain.follow_wheel=true", "domain.runway_length=8", "domain.window_lead=2.0",
                                "solver.end_time=0.3", "output.vtk=false", "output.figures=false"}));
  sim.run_until(sim.scenario().solver.end_time);
  ASSERT_TRUE(sim.stop_reason().has_value());
  EXPECT_EQ(sim.stop_reason()->rfind("the wheel travelled the runway", 0), 0u) << *sim.stop_reason();
  // The front patch reaches 2 m from the 9.1 m window's front after 4.8 of the 8 m: some 3.3 m of
  // shifts, 40 columns of 8.3 cm.
  EXPECT_GT(sim.window()->shifts(), 30);
  for (const SoilContactInterface* c : sim.contacts()) {
    ASSERT_GT(c->observables().n_contact, 0);
    EXPECT_GT(c->observables().first_node, 1);
    EXPECT_LT(c->observables().last_node, sim.soil().mesh().imax);
  }
}

// The plastic rut at 30 m/s (scenarios/plastic-speed-sweep.toml, plastic soil A, the ALE soil of
// docs/large-deformation.md) on a 3 m window with a 1 m lead against the scenario's 6.1 m domain,
// both over 2.9 m of travel: the two solve the same equations inside the window, which differ
// only at its ends (1 m ahead of the patch, 2 m behind it, where the plastic rut has settled), and
// the mean drag ratio agrees within 2 % (measured 0.4 %, 28 shifts), the rut behind the tire within
// 5 % (measured 2.8 %: the window keeps each column's surface as it leaves, 2 m behind the patch,
// where the soil has recovered all but the last of its elastic part).
TEST(FollowingWindow, AnAleWindowCarriesThePlasticRutOfTheFixedDomain) {
  const std::string file = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/plastic-speed-sweep.toml";
  const std::vector<std::string> at30{"wheel.speed=30", "wheel.omega=81.45", "solver.end_time=0.1",
                                      "solver.mesh_motion=\"ale\"", "output.vtk=false", "output.figures=false"};
  std::vector<std::string> windowed = at30;
  for (const char* o : {"domain.length=3.048", "domain.nodes_x=41", "domain.follow_wheel=true",
                        "domain.runway_length=2.9", "domain.window_lead=1.0"})
    windowed.push_back(o);
  Simulation fixed(load_scenario(file, at30)), window(load_scenario(file, windowed));
  const std::vector<Sample> a = towed_run(window), b = towed_run(fixed);
  EXPECT_GT(window.window()->shifts(), 20);
  EXPECT_GT(window.ale_record()->remaps, 100u);
  const double end = std::min(a.back().t, b.back().t);
  const double da = mean_of(a, 0.01, end, &Sample::drag_ratio), db = mean_of(b, 0.01, end, &Sample::drag_ratio);
  EXPECT_NEAR(da, db, 0.02 * db);
  auto rut = [](const Simulation& sim, double from, double to) {
    double sum = 0.0;
    int n = 0;
    for (const SurfaceNodeState& s : sim.surface_state())
      if (s.x0 >= from && s.x0 <= to) sum += s.uy, ++n;
    return sum / n;
  };
  // The stretch both have left behind them: from one contact length after the touch-down to one
  // before the rear of the patch at the end.
  const double from = 1.0, to = window.wheel()->x() - 0.5;
  EXPECT_NEAR(rut(window, from, to), rut(fixed, from, to), 0.05 * rut(fixed, from, to));
}

// The column mesher on a flat surface is the rectangle: a `line` surface runs bit for bit as the
// rectangle does.
TEST(FollowingWindow, AFlatLineSurfaceGivesExactlyTheFlatResult) {
  const std::string window = "length = 6.0\nnodes_x = 121\nfollow_wheel = true\nrunway_length = 1.0\nwindow_lead = 5.5\n";
  Simulation flat(parse_scenario(towed_scenario(window), "flat.toml"));
  Simulation line(parse_scenario(
      towed_scenario(window) + "[domain.surface]\ntype = \"line\"\nfrom = [0.0, 0.0]\nto = [8.0, 0.0]\n", "line.toml"));
  for (int k = 0; k < 200; ++k) flat.step(), line.step();
  EXPECT_GT(flat.window()->shifts(), 5);
  EXPECT_EQ(flat.soil().nodes().uy, line.soil().nodes().uy);
  EXPECT_EQ(flat.wheel()->y(), line.wheel()->y());
}

}  // namespace
}  // namespace wheelsoil
