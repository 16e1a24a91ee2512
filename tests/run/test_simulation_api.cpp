// The Simulation API that a test, a script or a binding drives: step() and run_until(t) advance
// the same scheme that run() advances with its outputs. Checked on a short reference landing:
//  - run_until(t) stops at the first step at or after t, and the history record it then gives
//    equals the row run() wrote at that time, to the 9 significant digits of history.csv;
//  - run_until past the end time stops at the end time with the reason "end time reached";
//  - a stopped simulation takes no further step through run_until.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "output/history.hpp"
#include "run/simulation.hpp"
#include "scenario/scenario.hpp"
#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

Scenario short_landing() {
  return parse_scenario("", "api.toml", {"solver.end_time=0.004", "output.figures=false", "output.vtk=false"});
}

// The rows of history.csv whose time matches `time` to 9 digits.
std::vector<std::string> rows_at(const fs::path& file, double time) {
  char t[32];
  std::snprintf(t, sizeof t, "%.9g,", time);
  std::istringstream in(testing::read_file(file));
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(t, 0) == 0) rows.push_back(line);
  return rows;
}

std::string format_row(const HistoryRecord& r) {
  std::string row;
  char v[64];
  std::snprintf(v, sizeof v, "%.9g", r.time());
  row += v;
  for (const HistoryColumn& c : r.columns()) {
    if (c.integer) std::snprintf(v, sizeof v, ",%d", int(c.value));
    else std::snprintf(v, sizeof v, ",%.9g", c.value);
    row += v;
  }
  return row;
}

TEST(SimulationApi, RunUntilReachesTheStateRunWrites) {
  const fs::path dir = fs::temp_directory_path() / ("api_" + std::to_string(getpid()));
  fs::remove_all(dir);
  RunOptions options;
  options.directory = dir;
  options.handle_signals = false;
  Simulation whole(short_landing());
  ASSERT_TRUE(whole.run(options).ok());

  Simulation sim(short_landing());
  const long long taken = sim.run_until(0.002);
  EXPECT_GT(taken, 5);  // dt ~ 2e-4 s on the 45 x 10 grid
  EXPECT_EQ(sim.steps(), taken);
  EXPECT_GE(sim.time(), 0.002 * (1.0 - 1e-12));
  EXPECT_LT(sim.time() - sim.integrator().last_dt(), 0.002);  // the first step at or after t
  EXPECT_FALSE(sim.stop_reason().has_value());
  const std::vector<std::string> rows = rows_at(dir / "history.csv", sim.time());
  ASSERT_EQ(rows.size(), 1u) << "history_every = 1: one row per step";
  EXPECT_EQ(format_row(sim.history_record()), rows[0]);

  sim.run_until(1.0);
  ASSERT_TRUE(sim.stop_reason().has_value());
  EXPECT_EQ(*sim.stop_reason(), "end time reached");
  EXPECT_EQ(sim.steps(), whole.steps());
  EXPECT_EQ(sim.time(), whole.time());
  EXPECT_EQ(sim.run_until(2.0), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheelsoil
