// surface.csv and results.rut_depth (output/surface_rut.hpp, model.md 10).
#include <gtest/gtest.h>

#include <algorithm>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/surface_rut.hpp"
#include "run/simulation.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

// The stretch leaves one contact length out at each end and averages uy over the nodes inside,
// exactly (arithmetic of five nodes).
TEST(SurfaceRut, TheRutIsTheMeanSettlementBetweenOneContactLengthFromEachEnd) {
  std::vector<SurfaceNodeState> s;
  for (int i = 0; i <= 10; ++i) s.push_back({0.1 * i, 0.1 * i, 0.0, 0.001 * i, 0.0});
  // Touch-down at 0.2, rear of the patch at 0.9, contact length 0.15: nodes 0.4 .. 0.7.
  const auto rut = measure_rut(s, 0.2, 0.9, 0.15);
  ASSERT_TRUE(rut.has_value());
  EXPECT_EQ(rut->nodes, 4);
  EXPECT_NEAR(rut->depth, 0.001 * (4 + 5 + 6 + 7) / 4.0, 1e-15);
  EXPECT_DOUBLE_EQ(rut->x_from, 0.35);
  EXPECT_DOUBLE_EQ(rut->x_to, 0.75);
  EXPECT_FALSE(measure_rut(s, 0.2, 0.45, 0.15).has_value());  // not yet two contact lengths
}

// A rut that cannot be measured says why: the wheel has not yet left two contact lengths behind
// its touch-down point (0.25 m of travel against 2 x 0.15 m); and what the settlement is: a rut
// on a soil that yields, a residual depression on one that recovers.
TEST(SurfaceRut, AMissingRutSaysWhyAndAMeasuredOneSaysWhatItIs) {
  const std::string why = rut_missing_reason(0.2, 0.45, 0.15);
  EXPECT_NE(why.find("no stretch behind the wheel"), std::string::npos) << why;
  EXPECT_NE(why.find("0.25 m past the touch-down point"), std::string::npos) << why;
  EXPECT_NE(why.find("2 x 0.15 m"), std::string::npos) << why;
  EXPECT_EQ(std::string(rut_kind(true)), "rut");
  EXPECT_EQ(std::string(rut_kind(false)), "residual depression");
}

// A towed wheel on plastic soil A: the run writes surface.csv (one row per surface node), and
// results.rut_depth is the mean of its uy over results.rut_stretch and results.rut_depth_max its
// largest (to the 10 digits of the file); y0, the initial elevation, is 0 on the flat bin. The soil yields and keeps a rut: a positive settlement behind the wheel, below the
// wheel's own sinkage.
TEST(SurfaceRut, ATowedWheelOnPlasticSoilLeavesARutThatSurfaceCsvShows) {
  const fs::path dir = fs::temp_directory_path() / ("rut_" + std::to_string(getpid()));
  fs::remove_all(dir);
  Scenario s = load_scenario(fs::path(WHEELSOIL_SOURCE_DIR) / "scenarios/towed-soil-bin.toml",
                              {"soil.model=sls-mohr-coulomb", "soil.shear_modulus=\"300 psi\"",
                               "wheel.speed=\"10 m/s\"", "wheel.omega=\"32.8 rad/s\"",
                               "solver.end_time=0.12", "output.figures=false", "output.vtk=false"});
  RunOptions options;
  options.directory = dir;
  options.handle_signals = false;
  Simulation sim(std::move(s));
  ASSERT_TRUE(sim.run(options).ok());
  std::ifstream summary_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  const nlohmann::json& results = summary["results"];
  ASSERT_TRUE(results["rut_depth"].is_number()) << results.dump();
  EXPECT_EQ(results["rut_kind"], "rut");
  const double rut = results["rut_depth"].get<double>();
  const double from = results["rut_stretch"][0].get<double>(), to = results["rut_stretch"][1].get<double>();
  std::ifstream csv(dir / "surface.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "i,x0,x,ux,uy,y0");
  int rows = 0, inside = 0;
  double sum = 0.0, deepest = -1e300;
  while (std::getline(csv, line)) {
    std::istringstream in(line);
    std::string field;
    std::vector<double> v;
    while (std::getline(in, field, ',')) v.push_back(std::stod(field));
    ASSERT_EQ(v.size(), 6u);
    EXPECT_EQ(v[5], 0.0);
    ++rows;
    if (v[1] >= from && v[1] <= to) sum += v[4], deepest = std::max(deepest, v[4]), ++inside;
  }
  EXPECT_EQ(rows, 81);  // nodes_x of the bin
  ASSERT_GT(inside, 0);
  EXPECT_NEAR(rut, sum / inside, 1e-9 * std::abs(rut));
  EXPECT_NEAR(results["rut_depth_max"].get<double>(), deepest, 1e-9 * std::abs(deepest));
  EXPECT_GE(deepest, rut);
  const double sinkage = results["peak_sinkage_ratio"].get<double>() * 12 * 0.0254;
  std::printf("  rut %.4g m over [%.3f, %.3f] m (%d nodes), peak sinkage %.4g m\n", rut, from, to, inside, sinkage);
  EXPECT_GT(rut, 0.0);
  EXPECT_LT(rut, sinkage);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheelsoil
