// The Simulation API that a test, a script or a binding drives: step() and run_until(t) advance
// the same scheme that run() advances with its outputs. Checked on a short reference landing:
//  - run_until(t) stops at the first step at or after t, and the history record it then gives
//    equals the row run() wrote at that time, to the 9 significant digits of history.csv;
//  - run_until past the end time stops at the end time with the reason "end time reached";
//  - a stopped simulation takes no further step through run_until;
//  - a SteppedRun (the Python API's) keeps the rows run() writes, every one of them, with a row
//    every history_every steps, at the snapshot times and at the end (the same schedule), and its
//    summary's results are run()'s.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "output/history.hpp"
#include "run/simulation.hpp"
#include "run/stepped_run.hpp"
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

// The rows of a stepped run as history.csv prints them.
std::vector<std::string> format_rows(const HistoryColumns& h) {
  std::vector<std::string> rows;
  for (std::size_t r = 0; r < h.rows(); ++r) {
    HistoryRecord record;
    record.clear(h.values[0][r]);
    for (std::size_t k = 1; k < h.names.size(); ++k) record.add(h.names[k].c_str(), h.values[k][r]);
    std::string row = format_row(record);
    rows.push_back(row);
  }
  return rows;
}

TEST(SimulationApi, ASteppedRunKeepsTheRowsAndResultsOfRun) {
  // history_every = 7 with a snapshot at 1.5 ms between two due rows, and an end time that is
  // not a multiple of 7 steps: every rule of the schedule is exercised.
  const std::vector<std::string> overrides{"solver.end_time=0.004", "output.figures=false", "output.vtk=false",
                                           "output.history_every=7", "output.snapshot_times=[0.0015]"};
  const fs::path dir = fs::temp_directory_path() / ("stepped_" + std::to_string(getpid()));
  fs::remove_all(dir);
  RunOptions options;
  options.directory = dir;
  options.handle_signals = false;
  Simulation whole(parse_scenario("", "api.toml", overrides));
  ASSERT_TRUE(whole.run(options).ok());

  Simulation sim(parse_scenario("", "api.toml", overrides));
  SteppedRun stepped(sim, 1);
  int calls = 0;
  while (stepped.advance(5, 1.0, {}) > 0) ++calls;
  EXPECT_GT(calls, 2);
  ASSERT_TRUE(stepped.stop_reason().has_value());
  EXPECT_EQ(*stepped.stop_reason(), "end time reached");

  std::istringstream file(testing::read_file(dir / "history.csv"));
  std::string header;
  std::getline(file, header);
  std::vector<std::string> written;
  for (std::string line; std::getline(file, line);) written.push_back(line);
  // Integer columns print as integers in history.csv; format the stepped rows' doubles alike.
  std::vector<std::string> kept = format_rows(stepped.history());
  ASSERT_EQ(kept.size(), written.size());
  const HistoryRecord last = sim.history_record();
  for (std::size_t r = 0; r < kept.size(); ++r) {
    std::istringstream a(kept[r]), b(written[r]);
    std::size_t k = 0;
    for (std::string x, y; std::getline(a, x, ',') && std::getline(b, y, ','); ++k) {
      const bool integer = k > 0 && last.columns()[k - 1].integer;
      EXPECT_EQ(integer ? std::to_string(int(std::stod(x))) : x, y) << "row " << r << ", column " << k;
    }
  }
  const nlohmann::json summary = nlohmann::json::parse(testing::read_file(dir / "summary.json"));
  EXPECT_EQ(stepped.summary()["results"], summary["results"]);
  EXPECT_EQ(stepped.summary()["run"]["status"], "completed");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheelsoil
