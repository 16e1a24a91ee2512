// A run's mesh quality in its summary (model.md 2.9, 11): results.min_corner_angle,
// max_corner_angle, max_aspect_ratio and min_scaled_jacobian over the run, and run.mesh_quality.
//  - The reference landing keeps its elements near their shape: "good", no warning about the mesh.
//  - The towed 29 x 11.0-10 tire at 30 m/s on plastic soil A (scenarios/plastic-speed-sweep.toml)
//    folds its top row: from about 0.021 s corners pass 170 deg (an element inverts at 0.025 s).
//    Stopped at 0.024 s the run completes, and its summary must say "degraded" and warn, naming
//    an element of the top row (j = 0) near the wheel. Only the sign of the verdict is asserted:
//    the tangle's time moves with the numerics. The hour-glass forces of the folding elements
//    carry more than 10 % of the tire's load (results.peak_hourglass_load_share_filtered), which
//    the run warns about; on the reference landing they carry none.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "program_output.hpp"
#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_summary(const std::string& name, const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_quality_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const auto r = testing::run_wheelsoil_output("run " + arguments + " --set output.figures=false --set output.vtk=false -o " +
                                              dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  nlohmann::json summary = nlohmann::json::parse(testing::read_file(dir / "summary.json"), nullptr, false);
  fs::remove_all(dir);
  return summary;
}

bool warns_about_the_mesh(const nlohmann::json& summary) {
  for (const auto& w : summary["run"]["warnings"])
    if (w.get<std::string>().find("the mesh degraded") != std::string::npos) return true;
  return false;
}

TEST(MeshQualityRun, TheReferenceLandingKeepsAGoodMesh) {
  const nlohmann::json s = run_summary("reference", std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/thesis/landing-soil-a.toml");
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["run"]["mesh_quality"], "good");
  EXPECT_FALSE(warns_about_the_mesh(s));
  const nlohmann::json& r = s["results"];
  EXPECT_GT(r["min_corner_angle"].get<double>(), 10.0);
  EXPECT_LT(r["max_corner_angle"].get<double>(), 170.0);
  EXPECT_LT(r["max_aspect_ratio"].get<double>(), 100.0);
  // sin of the smallest angle or of the largest, whichever is nearer 0 or 180 deg.
  EXPECT_GT(r["min_scaled_jacobian"].get<double>(), std::sin(10.0 * 3.14159265358979 / 180.0));
  // The free wheel does not ride on hour-glass forces (the source's Last-Harkness control has none:
  // its share is 0).
  EXPECT_LT(r["peak_hourglass_load_share_filtered"].get<double>(), 0.1);
}

TEST(MeshQualityRun, AFoldingTopRowIsReportedAsDegraded) {
  const nlohmann::json s =
      run_summary("plastic30", std::string(WHEELSOIL_SOURCE_DIR) +
                                   "/scenarios/plastic-speed-sweep.toml --set wheel.speed=30 --set wheel.omega=81.45 "
                                   "--set solver.end_time=0.024");
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["run"]["status"], "completed");
  EXPECT_EQ(s["run"]["mesh_quality"], "degraded");
  ASSERT_TRUE(warns_about_the_mesh(s));
  const double largest = s["results"]["max_corner_angle"].get<double>(), smallest = s["results"]["min_corner_angle"].get<double>();
  EXPECT_TRUE(largest > 170.0 || smallest < 10.0) << smallest << " " << largest;
  // The folding slivers' hour-glass forces carry a part of the tire's load that the summary shows
  // and warns about (measured 0.29 at the peak, 0.15 on average).
  EXPECT_GT(s["results"]["peak_hourglass_load_share_filtered"].get<double>(), 0.1);
  bool warned = false;
  for (const auto& w : s["run"]["warnings"])
    warned = warned || w.get<std::string>().find("hour-glass forces of the contact nodes carry") != std::string::npos;
  EXPECT_TRUE(warned);
  for (const auto& w : s["run"]["warnings"]) {
    const std::string text = w.get<std::string>();
    std::smatch m;
    if (!std::regex_search(text, m, std::regex("element [0-9]+ \\(i=[0-9]+, j=([0-9]+)\\) at t = [0-9.e-]+ s, ([0-9.e-]+) m")))
      continue;
    EXPECT_EQ(m[1].str(), "0") << text;                     // the top row
    EXPECT_LT(std::stod(m[2].str()), 1.0) << text;          // within a metre of the wheel's centre
  }
}

}  // namespace
}  // namespace wheelsoil
