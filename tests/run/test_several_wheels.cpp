// Several wheels on one soil ([[wheels]], docs/scenario.md; model.md 5.6):
// - two towed wheels far apart on one long soil, with a fixed time step, each give the history of
//   the same wheel alone on that soil until the waves of one can reach the other;
// - a tandem pair on landing gears (scenarios/tandem-gear-367-80.toml): the rear wheel, rolling in
//   the front one's rut, sinks at least as deep as the front one and its drag differs; the energy
//   balance of the whole system closes;
// - a checkpoint of a run with two wheels restores both, bit for bit;
// - names: duplicates and the mixed forms are refused (exit status 2); the columns, contacts.csv
//   and summary.json carry the names only where there are named wheels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "output/history.hpp"
#include "run/simulation.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "checkpoint_round_trip.hpp"
#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

// A long soil bin of soil A (12 m, elements of 0.083 m at the surface) with a fixed bottom and
// roller ends, and towed wheels of a soil-bin test (12 in, 1000 lbf, 5 m/s).
std::string long_bin(const std::string& wheels, const std::string& dt, const std::string& end_time = "1.0") {
  return R"(
[domain]
length = 12.0
depth = 1.0
nodes_x = 145
nodes_y = 10
[soil]
model = "sls"
E2 = "1600 psi"
poisson = 0.185
shear_modulus = "300 psi"
E2_over_E1 = 1.0
E2_over_eta1 = "0.7 1/s"
density = "1218 kg/m^3"
[boundaries]
bottom = "fixed"
rear = "roller"
front = "roller"
[contact]
friction = 0.33
[solver]
end_time = )" + end_time + "\n" + (dt.empty() ? std::string() : "dt = " + dt + "\n") +
         "[output]\nfigures = false\nvtk = false\n" + wheels;
}

std::string towed_wheel(const std::string& header, const std::string& name, double x) {
  std::string t = header + "\n";
  if (!name.empty()) t += "name = \"" + name + "\"\n";
  char body[400];
  std::snprintf(body, sizeof body,
                "radius = \"12 in\"\nwidth = \"6 in\"\nmass = \"40 lb\"\nload = [\"0 lbf\", \"1000 lbf\"]\n"
                "motion = \"towed\"\nspeed = \"5 m/s\"\nangle = 0.0\nomega = \"16.4 rad/s\"\ntouchdown_x = %.17g\n",
                x);
  return t + body;
}

// The wheel's own columns of the history, by their names without a prefix.
const std::vector<std::string> kWheelColumns = {"x_w",    "y_w",    "vy_w",           "omega",         "drag",
                                                "vertical_force", "sinkage", "torque", "energy_friction",
                                                "energy_impact",  "ke_wheel"};

// Two towed wheels 9 m apart. The explicit scheme carries information at most one element a step:
// each step moves the nodes, computes each element's forces from its own four nodes and gathers
// them at the nodes (docs/architecture.md), and each contact acts on the surface nodes inside its
// own rim. So for as many steps as there are surface elements between the two contact patches
// (each at most a radius on either side of its wheel's centre on this shallow sinkage), nothing of
// one wheel can reach the other: each wheel's columns must equal, bit for bit, those of the same
// wheel alone on the same soil with the same fixed step (the stable step is a minimum over the
// whole soil, so it must be fixed: a wheel alone would take another one). The dilatational wave
// takes four times as many steps to cross the gap (c_d dt is 0.25 of an element here); the
// scheme's precursor ahead of it reaches the other wheel above round-off earlier than that
// (measured: the first difference, 1e-14 of the drag, after 0.55 of an element a step), which is
// why the comparison stops at the strict bound.
TEST(SeveralWheels, FarApartWheelsEachRunAsIfAlone) {
  const double xa = 2.0, xb = 11.0, radius = 0.3048, spacing = 12.0 / 144;
  const std::string both = towed_wheel("[[wheels]]", "a", xa) + towed_wheel("[[wheels]]", "b", xb);
  // The fixed step: half the stable step of the pair's soil (the same soil alone).
  const double stable = Simulation(parse_scenario(long_bin(both, ""), "pair.toml")).integrator().stable_dt();
  char dt[40];
  std::snprintf(dt, sizeof dt, "%.17g", 0.5 * stable);
  Simulation pair(parse_scenario(long_bin(both, dt), "pair.toml"));
  Simulation alone_a(parse_scenario(long_bin(towed_wheel("[wheel]", "", xa), dt), "a.toml"));
  Simulation alone_b(parse_scenario(long_bin(towed_wheel("[wheel]", "", xb), dt), "b.toml"));
  const int gap_elements = int(((xb - xa) - 2 * radius) / spacing);
  int in_contact = 0;
  for (int step = 1; step < gap_elements; ++step) {
    pair.step(), alone_a.step(), alone_b.step();
    const HistoryRecord p = pair.history_record(), a = alone_a.history_record(), b = alone_b.history_record();
    for (const std::string& c : kWheelColumns) {
      ASSERT_EQ(p.value("a." + c), a.value(c)) << c << " of wheel a at step " << step;
      ASSERT_EQ(p.value("b." + c), b.value(c)) << c << " of wheel b at step " << step;
    }
    if (p.value("a.n_contact") > 0 && p.value("b.n_contact") > 0) ++in_contact;
  }
  std::printf("  %d steps compared (%d elements between the patches), both wheels in contact in %d\n",
              gap_elements - 1, gap_elements, in_contact);
  // Both wheels carried their load on the soil for most of the comparison: it compared contacts.
  EXPECT_GT(in_contact, gap_elements / 2);
  EXPECT_GT(gap_elements, 90);
}

// The tandem pair of scenarios/tandem-gear-367-80.toml, each on its own strut with a tire's share
// of the aircraft, to 0.12 s: the rear wheel reaches the front one's touch-down point after
// 1.42 m / 42 m/s = 0.034 s and rolls the rest of the run in its rut.
TEST(SeveralWheels, TheRearWheelOfATandemRollsInTheFrontOnesRut) {
  const std::string file = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/tandem-gear-367-80.toml";
  Simulation sim(load_scenario(file));
  ASSERT_EQ(sim.wheels().size(), 2u);
  const double ke0 = sim.kinetic_energy();
  double front = 0.0, rear = 0.0, worst = 0.0;
  double drag_front = 0.0, drag_rear = 0.0;
  HistoryRecord row;
  while (!sim.stop_reason()) {
    sim.step();
    make_history_record(sim.time(), sim.system(), row);
    front = std::max(front, row.value("front.sinkage"));
    rear = std::max(rear, row.value("rear.sinkage"));
    drag_front += row.value("front.drag"), drag_rear += row.value("rear.drag");
    const double supplied = row.value("work_external") + ke0;
    worst = std::max(worst, std::abs(row.energy_residual(ke0)) / supplied);
  }
  EXPECT_EQ(*sim.stop_reason(), "end time reached");
  std::printf("  peak sinkage front %.4g m, rear %.4g m; summed drag front %.6g, rear %.6g N/m; energy %.3g\n",
              front, rear, drag_front, drag_rear, worst);
  // Sinkage from the initial surface: the rear wheel starts in the depression the front one left.
  EXPECT_GE(rear, front);
  // Its drag is its own (not a copy of the front one's): more than round-off apart.
  EXPECT_GT(std::abs(drag_front - drag_rear), 1e-6 * std::abs(drag_front));
  // The balance of the whole system (soil, both wheels, both struts and sprung masses) closes to
  // round-off: sums of ~10^4 steps of terms up to KE(0) ~ 3e7 J/m (tests/gear/test_landing_gear.cpp).
  EXPECT_LT(worst, 1e-12);
}

// Every wheel's state, its gear's and its contact's, is in the checkpoint under its name: a
// simulation restored from step 100 continues, bit for bit, as the one that ran on.
TEST(SeveralWheels, ACheckpointRestoresEveryWheel) {
  const std::string file = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/tandem-gear-367-80.toml";
  const auto [bytes, ra] = testing::expect_checkpoint_continues(load_scenario(file), 200);
  EXPECT_NE(bytes.find("rear.contact.in_contact"), std::string::npos);
  EXPECT_NE(bytes.find("front.contact.in_contact"), std::string::npos);
  EXPECT_GT(ra.value("front.n_contact"), 0.0);
  EXPECT_GT(ra.value("rear.n_contact"), 0.0);
}

std::string refusal(const std::string& text) {
  try {
    (void)parse_scenario(text, "wheels.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SeveralWheels, NamesAndFormsThatAreRefused) {
  const std::string a = towed_wheel("[[wheels]]", "a", 3.0);
  const std::string twice = refusal(a + towed_wheel("[[wheels]]", "a", 5.0));
  EXPECT_NE(twice.find("a name no other wheel of [[wheels]] has"), std::string::npos) << twice;
  EXPECT_NE(twice.find("wheels.toml:"), std::string::npos) << twice;
  const std::string mixed = refusal(towed_wheel("[wheel]", "", 5.0) + a);
  EXPECT_NE(mixed.find("[wheel] and [[wheels]] together"), std::string::npos) << mixed;
  const std::string gear = refusal(a + "[gear]\nsprung_mass = \"1000 kg\"\n");
  EXPECT_NE(gear.find("[wheels.gear]"), std::string::npos) << gear;
  const std::string dotted = refusal(towed_wheel("[[wheels]]", "a.b", 3.0));
  EXPECT_NE(dotted.find("a word of letters, digits"), std::string::npos) << dotted;
  // Default names by position; the inputs echo each wheel with its name.
  const Scenario s = parse_scenario(towed_wheel("[[wheels]]", "", 3.0) + towed_wheel("[[wheels]]", "", 1.5), "w.toml");
  ASSERT_EQ(s.wheels.size(), 2u);
  EXPECT_EQ(s.wheels[0].instance.name(), "wheel1");
  EXPECT_EQ(s.wheels[1].instance.name(), "wheel2");
  EXPECT_EQ(s.inputs["wheels"][1]["name"], "wheel2");
  EXPECT_DOUBLE_EQ(s.inputs["wheels"][1]["touchdown_x"].get<double>(), 1.5);
}

// Through the program: a duplicate name is exit status 2; a run with named wheels writes the
// named columns, contacts.csv's `body` and results.wheels; one [wheel] keeps today's names.
TEST(SeveralWheels, TheProgramNamesEveryWheelInItsOutputs) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_wheels_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    const fs::path f = dir / name;
    std::FILE* out = std::fopen(f.c_str(), "w");
    std::fputs(text.c_str(), out);
    std::fclose(out);
    return f;
  };
  const std::string pair = towed_wheel("[[wheels]]", "front", 4.0) + towed_wheel("[[wheels]]", "rear", 3.0);
  const fs::path twice = write("twice.toml", long_bin(towed_wheel("[[wheels]]", "x", 4.0) + towed_wheel("[[wheels]]", "x", 3.0), ""));
  EXPECT_EQ(testing::run_wheelsoil("run " + twice.string() + " -o " + (dir / "twice").string() + " --quiet"), 2);
  EXPECT_FALSE(fs::exists(dir / "twice" / "history.csv"));
  const fs::path run = write("run.toml", long_bin(pair, "", "0.02"));
  ASSERT_EQ(testing::run_wheelsoil("run " + run.string() + " -o " + (dir / "pair").string() + " --quiet"), 0);
  const std::string history = testing::read_file(dir / "pair" / "history.csv");
  const std::string header = history.substr(0, history.find('\n'));
  EXPECT_NE(header.find(",front.drag_ratio,"), std::string::npos) << header;
  EXPECT_NE(header.find(",rear.sinkage,"), std::string::npos) << header;
  EXPECT_EQ(header.find(",drag_ratio,"), std::string::npos) << header;
  const std::string contacts = testing::read_file(dir / "pair" / "contacts.csv");
  EXPECT_EQ(contacts.substr(0, contacts.find('\n')), kContactsHeaderWithBody);
  EXPECT_NE(contacts.find(",front\n"), std::string::npos);
  EXPECT_NE(contacts.find(",rear\n"), std::string::npos);
  const nlohmann::json summary = nlohmann::json::parse(testing::read_file(dir / "pair" / "summary.json"));
  EXPECT_TRUE(summary["results"]["wheels"]["front"].contains("peak_sinkage"));
  EXPECT_TRUE(summary["results"]["wheels"]["rear"]["final"].contains("x_w"));
  EXPECT_FALSE(summary["results"].contains("peak_sinkage"));
  EXPECT_EQ(summary["inputs"]["wheels"][1]["name"], "rear");
  // One [wheel]: no body column, no prefix, no results.wheels.
  const fs::path one = write("one.toml", long_bin(towed_wheel("[wheel]", "", 4.0), "", "0.02"));
  ASSERT_EQ(testing::run_wheelsoil("run " + one.string() + " -o " + (dir / "one").string() + " --quiet"), 0);
  const std::string one_contacts = testing::read_file(dir / "one" / "contacts.csv");
  EXPECT_EQ(one_contacts.substr(0, one_contacts.find('\n')), kContactsHeader);
  const nlohmann::json one_summary = nlohmann::json::parse(testing::read_file(dir / "one" / "summary.json"));
  EXPECT_FALSE(one_summary["results"].contains("wheels"));
  EXPECT_TRUE(one_summary["results"].contains("peak_sinkage"));
  EXPECT_TRUE(one_summary["results"]["final"].contains("x_w"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheelsoil
