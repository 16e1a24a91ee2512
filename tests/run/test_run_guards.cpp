// Run guards (model.md 11): each guard is tripped by a scenario made to trip it, through the
// wheelsoil binary, and the run must stop with exit status 1 and a message naming the step, the
// time, the element or node and the likely cause; history.csv flushed up to the stop, a last field
// snapshot at the stop time in fields.pvd, and summary.json run.status = "stopped: <reason>".
//
// Guards and how they are tripped:
//   inverted element  soil alone under a 50 psi strip load on a soft soil (E2 = 100 psi): an
//                     element of the surface under the load inverts after some 80 steps (binary).
//   safety 4          the reference landing with solver.safety = 4 (accepted with a warning)
//                     stops within the first steps, on energy growth or an inverted element.
//   energy growth     solver.safety = 1.4 on the reference landing: kinetic + strain energy above
//                     10x the energy supplied at step 6, before any element inverts (binary).
//                     The energy-consistent internal work goes negative as the kinetic energy of
//                     a diverging solution grows (their sum stays near the energy supplied), so
//                     the guard counts the positive part of the strain energy only.
//   unsettled contact contact.max_iterations = 1 on the reference landing: the stick-slip
//                     iteration does not settle for 5 consecutive steps (binary).
//   time-step collapse not reachable through a scenario: an element shrinking to 1e-3 of its
//                     stable time step (area ~1e-6 of the initial, since dt ~ sqrt(A) with the
//                     current density) inverts first -- a soil-only strip load with safety
//                     0.005 still ends with an inverted element. RunGuards::check is tested
//                     directly with an initial stable time step made 1e4 times larger.
//   non-finite value  the binary runs that diverge stop on energy growth or inversion first;
//                     RunGuards::check is tested directly with a NaN velocity at one node.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "material/linear_elastic.hpp"
#include "mesh/structured_mesh.hpp"
#include "output/history.hpp"
#include "run/run_guards.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "solver/soil_system.hpp"

#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

struct BinaryRun {
  int status = -1;     // exit status
  std::string output;  // stdout and stderr
  fs::path dir;
};

std::string read_text(const fs::path& file) { return wheelsoil::testing::read_file(file); }

// A fresh run directory of this test process (tests may run in parallel processes).
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_guards_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

BinaryRun run_binary(const std::string& name, const std::string& sets) {
  BinaryRun r;
  r.dir = fresh_dir(name);
  const fs::path log = r.dir.string() + ".log";
  const std::string command = std::string(WHEELSOIL_BINARY) + " run --set output.figures=false " + sets + " -o " +
                              r.dir.string() + " > " + log.string() + " 2>&1";
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.output = read_text(log);
  fs::remove(log);
  return r;
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

using wheelsoil::testing::pvd_times;

// The checks every stopped run must pass; `reason` is a word of the status ("inverted", ...).
// Returns the step named in the message.
long long expect_stopped(const BinaryRun& r, const std::string& reason) {
  EXPECT_EQ(r.status, 1) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(read_text(r.dir / "summary.json"));
  const std::string status = summary["run"]["status"].get<std::string>();
  EXPECT_EQ(status.rfind("stopped: ", 0), 0u) << status;
  EXPECT_NE(status.find(reason), std::string::npos) << status;
  // The message on the terminal and in the summary names the step, the time, the element or node
  // and the likely cause.
  EXPECT_NE(r.output.find(status), std::string::npos) << r.output;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(status, m, std::regex("step [0-9]+, t = [0-9.e+-]+ s"))) << status;
  EXPECT_TRUE(std::regex_search(status, std::regex("(element|node|nodes) [0-9]+"))) << status;
  EXPECT_NE(status.find("likely cause"), std::string::npos) << status;
  std::smatch step_match;
  std::regex_search(status, step_match, std::regex("step ([0-9]+)"));
  const long long step = step_match.empty() ? -1 : std::stoll(step_match[1].str());

  // history.csv: the header, the rows up to the stop, none cut short; the last at the stop time.
  const double end_time = summary["results"]["end_time"].get<double>();
  const auto rows = csv_rows(r.dir / "history.csv");
  EXPECT_GE(rows.size(), 3u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.size(), rows.front().size());
  }
  if (rows.size() >= 2) {
    EXPECT_EQ(rows.front().front(), "time");
    EXPECT_NEAR(std::stod(rows.back().front()), end_time, 1e-8 * end_time);
    for (std::size_t k = 2; k < rows.size(); ++k) EXPECT_LT(std::stod(rows[k - 1][0]), std::stod(rows[k][0]));
  }
  EXPECT_GT(end_time, 0.0);
  // The last field snapshot is the state the run stopped in.
  const std::vector<double> times = pvd_times(r.dir / "fields.pvd");
  EXPECT_GE(times.size(), 2u);
  if (!times.empty()) {
    EXPECT_NEAR(times.back(), end_time, 1e-8 * end_time);
    char name[64];
    std::snprintf(name, sizeof name, "fields/field_%04zu.vtu", times.size() - 1);
    EXPECT_TRUE(fs::exists(r.dir / name)) << name;
  }
  return step;
}

TEST(RunGuards, SafetyFactorFourIsAcceptedWithAWarningAndStopsTheRun) {
  const BinaryRun r = run_binary("safety4", "--set solver.safety=4");
  EXPECT_NE(r.output.find("warning: --set solver.safety"), std::string::npos) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(read_text(r.dir / "summary.json"));
  const std::string status = summary["run"]["status"].get<std::string>();
  // Whichever guard sees it first: an inverted element, a non-finite value or energy growth.
  EXPECT_TRUE(status.find("inverted") != std::string::npos || status.find("non-finite") != std::string::npos ||
              status.find("energy growth") != std::string::npos)
      << status;
  expect_stopped(r, "");
  EXPECT_NE(status.find("solver.safety"), std::string::npos) << status;  // the remedy
  EXPECT_EQ(summary["run"]["warnings"].size(), 1u);
  fs::remove_all(r.dir);
}

TEST(RunGuards, StripLoadOnSoftSoilInvertsAnElement) {
  const BinaryRun r = run_binary(
      "inverted",
      "--set wheel.enabled=false --set soil.E2=\"100 psi\" --set soil.shear_modulus=\"20 psi\" "
      "--set boundaries.surface_load.pressure=\"50 psi\" --set boundaries.surface_load.x_min=1.5 "
      "--set boundaries.surface_load.x_max=2.0 --set solver.end_time=0.3 "
      // The source's bottom: on the default firm base the collapse of the same element (step 111) is
      // caught one step earlier by the energy guard, as its kinetic energy runs away.
      "--set boundaries.firm_base_depth=none");
  const long long step = expect_stopped(r, "is inverted");
  const nlohmann::json summary = nlohmann::json::parse(read_text(r.dir / "summary.json"));
  const std::string status = summary["run"]["status"].get<std::string>();
  // An element of the top two rows (j = 0, 1) under the load (x in [1.5, 2.0] m: i = 18..24 of
  // 44): the soil inverts where the strip load bends the surface (the top row with the source's
  // hour-glass correction, the second with the default Flanagan-Belytschko forces).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(status, m, std::regex("element [0-9]+ \\(i=([0-9]+), j=([0-9]+)\\)"))) << status;
  EXPECT_LE(std::stoi(m[2].str()), 1);
  EXPECT_GE(std::stoi(m[1].str()), 17);
  EXPECT_LE(std::stoi(m[1].str()), 25);
  // Several steps ran before the inversion; their rows are in the history (one per step).
  EXPECT_GT(step, 10);
  EXPECT_EQ(summary["results"]["steps"].get<long long>(), step - 1);  // the failed step is not counted
  // Header, t = 0, steps 1..step-1, and the state the failed step left (its new positions).
  EXPECT_EQ(csv_rows(r.dir / "history.csv").size(), std::size_t(step) + 2);
  fs::remove_all(r.dir);
}

TEST(RunGuards, SafetyAboveOneStopsOnEnergyGrowth) {
  const BinaryRun r = run_binary("energy", "--set solver.safety=1.4");
  const long long step = expect_stopped(r, "energy growth");
  const nlohmann::json summary = nlohmann::json::parse(read_text(r.dir / "summary.json"));
  EXPECT_EQ(summary["results"]["steps"].get<long long>(), step);
  const std::string status = summary["run"]["status"].get<std::string>();
  EXPECT_NE(status.find("solver.safety"), std::string::npos) << status;
  // The history shows the growth: the last row's kinetic + strain energy is above 10x the supplied.
  const auto rows = csv_rows(r.dir / "history.csv");
  const auto& header = rows.front();
  auto column = [&](const std::string& name) {
    return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const auto& last = rows.back();
  const double energy = std::stod(last[column("ke_soil")]) + std::stod(last[column("ke_wheel")]) +
                        std::max(std::stod(last[column("strain_energy")]), 0.0);
  EXPECT_GT(energy, 10.0 * std::stod(last[column("work_external")]));
  fs::remove_all(r.dir);
}

TEST(RunGuards, OneContactIterationLeavesTheContactUnsettled) {
  const BinaryRun r = run_binary("unsettled", "--set contact.max_iterations=1");
  expect_stopped(r, "contact iterations did not settle");
  const nlohmann::json summary = nlohmann::json::parse(read_text(r.dir / "summary.json"));
  const std::string status = summary["run"]["status"].get<std::string>();
  EXPECT_NE(status.find("5 consecutive steps"), std::string::npos) << status;
  EXPECT_NE(status.find("contact.max_iterations"), std::string::npos) << status;
  EXPECT_GE(summary["results"]["unsettled_stick_slip_steps"].get<int>(), 5);
  // The contact snapshot of the stopped state closes contacts.csv.
  const auto contacts = csv_rows(r.dir / "contacts.csv");
  ASSERT_GE(contacts.size(), 2u);
  EXPECT_NEAR(std::stod(contacts.back().front()), summary["results"]["end_time"].get<double>(), 1e-8 * summary["results"]["end_time"].get<double>());
  fs::remove_all(r.dir);
}

// A small elastic block under gravity, advanced a few steps, for the guards tested directly.
struct Block {
  SoilModel soil{make_rectangular_mesh(1.0, 0.5, 9, 5, 0.0, 0.0),
                 std::make_unique<LinearElastic>(LinearElasticParameters{1e7, 0.3}), SoilSettings{},
                 BoundaryConditions{}};
  SoilSystem system{soil};
  std::unique_ptr<Integrator> integrator = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  Block() {
    integrator->initialize(system, 0.0);
    for (int s = 0; s < 3; ++s) integrator->step(system);
  }
  HistoryRecord row() const { return make_history_record(integrator->time(), system); }
};

TEST(RunGuards, QuietRunPassesEveryGuard) {
  Block b;
  RunGuards guards(GuardLimits{}, b.integrator->stable_dt(), 0.0);
  EXPECT_FALSE(guards.check(3, b.row(), b.soil, *b.integrator, {}).has_value());
}

TEST(RunGuards, TimeStepCollapseNamesTheCriticalElement) {
  Block b;
  // As if the run had started with a stable time step 1e4 times the present one.
  RunGuards guards(GuardLimits{}, 1e4 * b.integrator->stable_dt(), 0.0);
  const auto reason = guards.check(3, b.row(), b.soil, *b.integrator, {});
  ASSERT_TRUE(reason.has_value());
  EXPECT_EQ(reason->rfind("time-step collapse at step 3, t = ", 0), 0u) << *reason;
  const std::size_t e = b.soil.critical_element();
  std::ostringstream element;
  element << "set by element " << e << " (i=" << e % 8 << ", j=" << e / 8 << ")";
  EXPECT_NE(reason->find(element.str()), std::string::npos) << *reason;
  EXPECT_NE(reason->find("likely cause"), std::string::npos) << *reason;
}

TEST(RunGuards, NonFiniteVelocityNamesTheNode) {
  Block b;
  const std::size_t node = 2 * 9 + 4;  // i = 4, j = 2
  b.soil.nodes().vx[node] = std::numeric_limits<double>::quiet_NaN();
  RunGuards guards(GuardLimits{}, b.integrator->stable_dt(), 0.0);
  const auto reason = guards.check(7, b.row(), b.soil, *b.integrator, {});
  ASSERT_TRUE(reason.has_value());
  EXPECT_EQ(reason->rfind("non-finite value at step 7, t = ", 0), 0u) << *reason;
  EXPECT_NE(reason->find("node 22 (i=4, j=2)"), std::string::npos) << *reason;
  EXPECT_NE(reason->find("solver.safety"), std::string::npos) << *reason;
}

// An infinite value (not a NaN) is found too: the scan's vector test multiplies by zero, and
// inf * 0 is NaN. The last node of the grid: the scan covers every node.
TEST(RunGuards, InfiniteAccelerationAtTheLastNodeNamesTheNode) {
  Block b;
  const std::size_t node = b.soil.node_count() - 1;
  b.soil.nodes().ay[node] = -std::numeric_limits<double>::infinity();
  RunGuards guards(GuardLimits{}, b.integrator->stable_dt(), 0.0);
  const auto reason = guards.check(3, b.row(), b.soil, *b.integrator, {});
  ASSERT_TRUE(reason.has_value());
  EXPECT_EQ(reason->rfind("non-finite value at step 3, t = ", 0), 0u) << *reason;
  EXPECT_NE(reason->find("node 44 (i=8, j=4)"), std::string::npos) << *reason;
}

// On a grid the team shares (80 x 60 = 4800 elements, above SoilModel's parallel threshold) and
// two threads, each member scans the node rows of its band: a NaN or an infinity is found in the
// first node, in the rows of either band and in the last node.
TEST(RunGuards, TheScanOfTheTeamCoversEveryBand) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  SoilModel soil(make_rectangular_mesh(2.0, 1.5, 81, 61, 0.0, 0.0),
                 std::make_unique<LinearElastic>(LinearElasticParameters{1e7, 0.3}), SoilSettings{},
                 BoundaryConditions{});
  SoilSystem system(soil);
  const std::unique_ptr<Integrator> integrator = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  integrator->initialize(system, 0.0);
  integrator->step(system);  // the team of two, and its bands
  EXPECT_TRUE(soil.nodes_finite());
  const std::size_t row = 81;
  for (const std::size_t node : {std::size_t(0), 10 * row + 40, 30 * row, 45 * row + 80, soil.node_count() - 1}) {
    for (std::vector<double>* v : {&soil.nodes().ux, &soil.nodes().vy, &soil.nodes().ax}) {
      const double kept = (*v)[node];
      (*v)[node] = std::numeric_limits<double>::quiet_NaN();
      EXPECT_FALSE(soil.nodes_finite()) << "NaN at node " << node;
      (*v)[node] = -std::numeric_limits<double>::infinity();
      EXPECT_FALSE(soil.nodes_finite()) << "infinity at node " << node;
      (*v)[node] = kept;
    }
  }
  EXPECT_TRUE(soil.nodes_finite());
  omp_set_num_threads(threads);
}

TEST(RunGuards, EnergyGrowthFromACraftedHistoryRow) {
  Block b;
  RunGuards guards(GuardLimits{}, b.integrator->stable_dt(), 0.0);
  HistoryRecord row = b.row();
  row.set("work_external", 100.0);  // J/m supplied
  row.set("ke_soil", 600.0), row.set("strain_energy", 399.0);  // 999 J/m: below 10x
  EXPECT_FALSE(guards.check(4, row, b.soil, *b.integrator, {}).has_value());
  row.set("strain_energy", 401.0);  // 1001 J/m: above 10x
  const auto reason = guards.check(5, row, b.soil, *b.integrator, {});
  ASSERT_TRUE(reason.has_value());
  EXPECT_EQ(reason->rfind("energy growth at step 5", 0), 0u) << *reason;
  EXPECT_NE(reason->find("near element " + std::to_string(b.soil.critical_element())), std::string::npos) << *reason;
  // A diverging solution: kinetic energy far above the supplied, internal work as far below it.
  row.set("work_external", 100.0), row.set("ke_soil", 5000.0), row.set("strain_energy", -4900.0);
  const auto diverging = guards.check(6, row, b.soil, *b.integrator, {});
  ASSERT_TRUE(diverging.has_value());
  EXPECT_EQ(diverging->rfind("energy growth at step 6", 0), 0u) << *diverging;
  // Below the floor of 1 J/m supplied, the floor counts: 9 J/m of energy is no growth.
  row.set("work_external", 0.0), row.set("ke_soil", 9.0), row.set("strain_energy", 0.0);
  EXPECT_FALSE(guards.check(6, row, b.soil, *b.integrator, {}).has_value());
}

// A wheel sunk deeper than its diameter (sinkage ratio 2) has gone through the surface between
// contact nodes: the run stops and says so; at 1.9 radii it goes on.
TEST(RunGuards, AWheelBelowItsDiameterHasGoneThroughTheSurface) {
  Block b;
  RunGuards guards(GuardLimits{}, b.integrator->stable_dt(), 0.0);
  HistoryRecord row = b.row();
  row.add("sinkage_ratio", 1.9);
  EXPECT_FALSE(guards.check(4, row, b.soil, *b.integrator, {}).has_value());
  row.set("sinkage_ratio", 2.1);
  const auto reason = guards.check(5, row, b.soil, *b.integrator, {});
  ASSERT_TRUE(reason.has_value());
  EXPECT_EQ(reason->rfind("the wheel went through the soil surface at step 5", 0), 0u) << *reason;
  EXPECT_NE(reason->find("likely cause"), std::string::npos) << *reason;
}

}  // namespace
}  // namespace wheelsoil
