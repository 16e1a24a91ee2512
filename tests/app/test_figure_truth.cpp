// The figures tell what the run's files say (model.md 2.8, 12):
//  - summary.json has `results.initial_kinetic_energy`, KE(0) before the first step: for the
//    reference landing the wheel's 1/2 m v^2 per unit width (the soil starts at rest), which the
//    first history row (after the first update) does not equal;
//  - the energy figure's balance residual, with that KE(0) and the summary's terms, stays below
//    1e-6 of the energy supplied (the summary's energy_balance_error is ~1e-16: round-off, and
//    the history's 9 significant digits give ~1e-9);
//  - the figure time is output.plot_time when given, `plot --time` with units overrides it, and a
//    time of the wrong dimension is refused with exit status 2;
//  - by default a towed soil-bin run's field figures show a snapshot after t = 0 (soil moving,
//    grid deformed), not the t = 0 one of the soil at rest.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "test_program.hpp"
#include "vtu_reading.hpp"

namespace {

namespace fs = std::filesystem;

using wheelsoil::testing::read_file;
using wheelsoil::testing::run_wheelsoil;

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

// The first capture of `pattern` in `text`, "" when it does not match.
std::string capture(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : std::string();
}

// Deformed-grid caption: "Deformed grid at t = T s (snapshot NAME, nearest to ...".
const char* const kGridTime = R"(Deformed grid at t = ([0-9.e+-]+) s \(snapshot)";
const char* const kGridSnapshot =
    R"(Deformed grid at t = [0-9.e+-]+ s \(snapshot ([A-Za-z0-9_.]+),)";

TEST(FigureTruth, EnergyResidualAndFigureTimeOfALanding) {
  const fs::path dir = fresh_directory("wheelsoil_test_figure_truth");
  ASSERT_EQ(run_wheelsoil("run -q -o " + dir.string() +
                          " --set solver.end_time=0.01 --set 'output.snapshot_times=[0.003, 0.008]'"
                          " --set 'output.plot_time=8 ms'"),
            0);
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  const nlohmann::json& wheel = summary["inputs"]["wheel"];
  const double ke0 = summary["results"]["initial_kinetic_energy"].get<double>();
  const double expected = 0.5 * wheel["mass"].get<double>() / wheel["width"].get<double>() *
                          std::pow(wheel["speed"].get<double>(), 2);
  EXPECT_NEAR(ke0, expected,
              1e-12 * expected);  // omega_0 = 0, soil at rest: the wheel's translation only

  std::string report = read_file(dir / "report.html");
  const std::string relative =
      capture(report, R"(max \|supplied - accounted\| = [0-9.e+-]+ J/m, ([0-9.e+-]+) of)");
  ASSERT_FALSE(relative.empty()) << "no balance residual in the energy caption";
  EXPECT_LT(std::stod(relative), 1e-6);
  EXPECT_NE(report.find("from summary.json initial_kinetic_energy"), std::string::npos);
  // output.plot_time = 8 ms picks the snapshot of 0.008 s (taken at the first step after it).
  EXPECT_NEAR(std::stod(capture(report, kGridTime)), 0.008, 3e-4);  // within a time step (~2e-4 s)
  EXPECT_NE(report.find("(output.plot_time)"), std::string::npos);

  // plot --time with units overrides it; a time of another dimension is refused.
  ASSERT_EQ(run_wheelsoil("plot " + dir.string() + " --time '3 ms' -q"), 0);
  report = read_file(dir / "report.html");
  EXPECT_NEAR(std::stod(capture(report, kGridTime)), 0.003, 3e-4);
  EXPECT_NE(report.find("(requested with --time)"), std::string::npos);
  EXPECT_EQ(run_wheelsoil("plot " + dir.string() + " --time '3 kg' -q"), 2);
  EXPECT_EQ(run_wheelsoil("plot " + dir.string() + " --time=-1 -q"), 2);
  fs::remove_all(dir);
}

// The largest |v| of the point array "velocity" (3 components) of a VTU snapshot, m/s.
double largest_speed(const fs::path& vtu) {
  const std::vector<double> v =
      wheelsoil::testing::float64_array(read_file(vtu), "Name=\"velocity\"");
  if (v.empty()) return -1.0;
  double largest = 0.0;
  for (std::size_t k = 0; k + 2 < v.size(); k += 3)
    largest = std::max(largest, std::hypot(v[k], v[k + 1]));
  return largest;
}

TEST(FigureTruth, TowedSoilBinFiguresShowTheSoilMoving) {
  const fs::path dir = fresh_directory("wheelsoil_test_figure_truth_towed");
  // Snapshots at t = 0, 0.1 s (of the file's 0.1, 0.25, 0.5 s) and the end: the middle of the run
  // is 0.06 s, whose nearest snapshot after t = 0 is the 0.1 s one.
  ASSERT_EQ(run_wheelsoil("run " + std::string(WHEELSOIL_SOURCE_DIR) +
                          "/scenarios/towed-soil-bin.toml -q -o " + dir.string() +
                          " --set solver.end_time=0.12"),
            0);
  const std::string report = read_file(dir / "report.html");
  const std::string time = capture(report, kGridTime), snapshot = capture(report, kGridSnapshot);
  ASSERT_FALSE(time.empty()) << "no deformed-grid caption";
  EXPECT_NEAR(std::stod(time), 0.1, 1e-3);  // the first step at or after 0.1 s (dt ~ 1.8e-4 s)
  // The soil at rest has v = 0 exactly; a towed wheel at 5 m/s sets it moving at ~0.1-1 m/s.
  EXPECT_GT(largest_speed(dir / "fields" / snapshot), 1e-2) << snapshot;
  const std::string umax = capture(report, R"(the largest displacement is ([0-9.e+-]+) m)");
  ASSERT_FALSE(umax.empty());
  EXPECT_GT(std::stod(umax), 1e-3);  // the rut: sinkage ~0.03 r = 9 mm (summary sinkage_ratio)
  fs::remove_all(dir);
}

}  // namespace
