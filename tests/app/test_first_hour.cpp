// What a new user meets first (README, "The two commands"; docs/model.md 12):
// - the demo, the gear landing on the grid refined twice, completes with no warning: its
//   hour-glass energy, hour-glass load share, mesh quality and bottom settlement all pass the
//   program's own checks (model.md 2.7, 2.9, 4.5), and its settlement behind the tire is a
//   residual depression (a viscoelastic soil);
// - the default thread count follows the mesh size: one thread below the soil step's parallel
//   threshold (3168 elements here), all cores from it;
// - `info` prints every quantity with its unit and four significant digits, and estimates the
//   steps and the run time; `info --models` prints defaults with units, the same 1600 psi for
//   every model's E, and no range before a choice of words.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "program_output.hpp"
#include "run/thread_count.hpp"
#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

const std::string kGear = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/landing-gear-367-80.toml";

bool has(const std::string& text, const std::string& pattern) { return std::regex_search(text, std::regex(pattern)); }

TEST(FirstHour, TheDemoRunsWithoutAWarning) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_demo_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const auto r = testing::run_wheelsoil_output("run " + kGear + " --set domain.refine=2 --set output.figures=false "
                                               "--set output.vtk=false -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const nlohmann::json s = nlohmann::json::parse(testing::read_file(dir / "summary.json"));
  EXPECT_TRUE(s["run"]["warnings"].empty()) << s["run"]["warnings"].dump();
  EXPECT_EQ(s["results"]["end_reason"], "end time reached");
  EXPECT_EQ(s["results"]["rut_kind"], "residual depression");
  EXPECT_TRUE(s["results"]["rut_depth"].is_number());
  EXPECT_EQ(s["derived"]["elements"], 3168);
  EXPECT_EQ(s["run"]["threads"], 1);  // below SoilModel::kParallelThreshold
  fs::remove_all(dir);
}

TEST(FirstHour, TheDefaultThreadCountFollowsTheMeshSize) {
  EXPECT_EQ(default_thread_count(SoilModel::kParallelThreshold - 1, 2), 1);
  EXPECT_EQ(default_thread_count(SoilModel::kParallelThreshold, 2), 2);
  EXPECT_EQ(default_thread_count(100000, 1), 1);
}

TEST(FirstHour, InfoPrintsUnitsAndAnEstimate) {
  const auto r = testing::run_wheelsoil_output("info " + kGear);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, R"(\n  soil\.E2 +11\.03 MPa\n)")) << r.output;
  EXPECT_TRUE(has(r.output, R"(\n  wheel\.radius +0\.5842 m\n)")) << r.output;
  EXPECT_TRUE(has(r.output, R"(\n  gear\.strut\.hydraulic_area +0\.01154 m\^2\n)")) << r.output;
  EXPECT_TRUE(has(r.output, R"(\n  output\.snapshot_times +\[0\.02 s, 0\.06 s\]\n)")) << r.output;
  EXPECT_TRUE(has(r.output, R"(\n  c_d +99\.44 m/s\n)")) << r.output;
  EXPECT_TRUE(has(r.output, R"(\n  steps +[0-9]+ \()")) << r.output;
  EXPECT_TRUE(has(r.output, R"(\n  run time +[0-9.e+-]+ s on 1 thread)")) << r.output;
  EXPECT_FALSE(has(r.output, R"([0-9]\.[0-9]{8})")) << "17-digit values: " << r.output;

  // A run of a few steps is timed whole (within the 0.2 s of timing, also under the sanitizers):
  // the estimate is its exact step count, the one summary.json gives of the same run.
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_info_" + std::to_string(getpid()));
  const std::string short_run = kGear + " --set solver.end_time=0.005";
  const auto run = testing::run_wheelsoil_output("run " + short_run + " --set output.figures=false -o " + dir.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const long long steps = nlohmann::json::parse(testing::read_file(dir / "summary.json"))["results"]["steps"];
  fs::remove_all(dir);
  const auto s = testing::run_wheelsoil_output("info " + short_run);
  EXPECT_TRUE(has(s.output, "\n  steps +" + std::to_string(steps) + R"( \(the whole run, timed here\)\n)")) << s.output;

  const auto j = testing::run_wheelsoil_output("info " + kGear + " --json");
  ASSERT_EQ(j.status, 0) << j.output;
  const nlohmann::json info = nlohmann::json::parse(j.output);
  EXPECT_EQ(info["units"]["wheel.radius"], "m");
  EXPECT_EQ(info["units"]["soil.E2"], "Pa");
  EXPECT_EQ(info["units"]["wheel.angle"], "rad");
}

TEST(FirstHour, InfoModelsPrintsDefaultsWithUnits) {
  const auto r = testing::run_wheelsoil_output("info --models");
  ASSERT_EQ(r.status, 0) << r.output;
  // elastic, mohr-coulomb and drucker-prager: E is soil A's 1600 psi = 11.0316 MPa in each.
  std::size_t count = 0;
  for (std::size_t at = 0; (at = r.output.find("soil.E [pressure, Pa] default 11.03 MPa,", at)) != std::string::npos; ++at)
    ++count;
  EXPECT_EQ(count, 3u) << r.output;
  EXPECT_TRUE(has(r.output, R"(soil\.match \[word\] default "plane-strain", one of "plane-strain", "outer", "inner":)"))
      << r.output;
  EXPECT_EQ(r.output.find("finite or \""), std::string::npos) << r.output;
  EXPECT_FALSE(has(r.output, R"([0-9]\.[0-9]{8})")) << r.output;
}

}  // namespace
}  // namespace wheelsoil
