// End-to-end tests of `wheelsoil sweep` (model.md 12): one row per variant, the Cartesian product of
// several axes, plain overrides with commas inside brackets, validation before any run (bad input
// exits 2 and writes nothing), refusal to overwrite a previous sweep.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_program.hpp"

namespace {

namespace fs = std::filesystem;

using wheelsoil::testing::run_wheelsoil;

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

const std::string kScenario = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/thesis/landing-soil-a.toml";
// A short run (about 17 steps) without field files and figures.
const std::string kShort =
    " --set solver.end_time=0.004 --set output.vtk=false --set output.figures=false";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

// Named wheels ([[wheels]]): a wheel's results are one column per wheel, NAME.COLUMN, read from
// results.wheels.NAME; the run's stay single.
TEST(SweepCommand, NamedWheelsGiveAColumnPerWheel) {
  const fs::path dir = fresh_dir("wheelsoil_test_sweep_wheels");
  const std::string tandem = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/tandem-gear-367-80.toml";
  ASSERT_EQ(run_wheelsoil("sweep " + tandem + " --set output.vtk=false --set output.figures=false"
                          " --set solver.end_time=0.005,0.01 -o " + dir.string() + " --jobs 1 --quiet"),
            0);
  const std::vector<std::string> csv = lines_of(dir / "sweep.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].rfind("variant,solver.end_time,solver.end_time_si,front.mean_drag_ratio,rear.mean_drag_ratio,"
                         "front.peak_drag_ratio_filtered,rear.peak_drag_ratio_filtered,",
                         0),
            0u)
      << csv[0];
  EXPECT_NE(csv[0].find(",rear.max_contact_nodes,energy_balance_error,"), std::string::npos) << csv[0];
  // Both wheels touched down in 10 ms: their contact counts are numbers, not empty cells.
  EXPECT_EQ(csv[2].find(",,"), std::string::npos) << csv[2];
}

TEST(SweepCommand, TwoVariantsGiveOneRowEach) {
  const fs::path dir = fresh_dir("wheelsoil_test_sweep_two");
  ASSERT_EQ(run_wheelsoil("sweep " + kScenario + kShort + " --set wheel.radius=0.5,0.6 -o " +
                          dir.string() + " --jobs 2 --quiet"),
            0);
  const std::vector<std::string> csv = lines_of(dir / "sweep.csv");
  ASSERT_EQ(csv.size(), 3u);  // header + one row per variant
  EXPECT_EQ(
      csv[0].rfind(
          "variant,wheel.radius,wheel.radius_si,mean_drag_ratio,peak_drag_ratio_filtered,peak_drag_ratio,"
          "t_peak_drag,peak_sinkage_ratio,"
          "t_peak_sinkage,max_contact_nodes,energy_balance_error,hourglass_energy_ratio,hourglass_work_ratio,"
          "hourglass_stored_ratio,"
          "peak_hourglass_load_share_filtered,steps,status",
          0),
      0u)
      << csv[0];
  EXPECT_EQ(csv[1].rfind("wheel.radius=0.5,0.5,0.5,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("wheel.radius=0.6,0.6,0.6,", 0), 0u) << csv[2];
  for (std::size_t k = 1; k < csv.size(); ++k)
    EXPECT_NE(csv[k].find(",completed"), std::string::npos) << csv[k];

  std::ifstream json_file(dir / "sweep.json");
  const nlohmann::json sweep = nlohmann::json::parse(json_file);
  ASSERT_EQ(sweep["variants"].size(), 2u);
  EXPECT_EQ(sweep["completed"].get<int>(), 2);
  for (const auto& v : sweep["variants"]) {
    EXPECT_EQ(v["status"], "completed");
    EXPECT_TRUE(v["results"].contains("peak_drag_ratio"));
    EXPECT_TRUE(fs::exists(dir / v["directory"].get<std::string>() / "summary.json"));
    EXPECT_TRUE(fs::exists(dir / v["directory"].get<std::string>() / "history.csv"));
    // Each variant ran its own radius: the run's inputs echo it.
    std::ifstream summary_file(dir / v["directory"].get<std::string>() / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(summary_file);
    EXPECT_DOUBLE_EQ(summary["inputs"]["wheel"]["radius"].get<double>(),
                     v["values_si"]["wheel.radius"].get<double>());
  }
  // A second sweep into the same directory is refused without --overwrite.
  EXPECT_EQ(run_wheelsoil("sweep " + kScenario + kShort + " --set wheel.radius=0.5,0.6 -o " +
                          dir.string() + " --quiet"),
            2);
  EXPECT_EQ(run_wheelsoil("sweep " + kScenario + kShort + " --set wheel.radius=0.5,0.6 -o " +
                          dir.string() + " --quiet --overwrite"),
            0);
  fs::remove_all(dir);
}

TEST(SweepCommand, TwoAxesGiveTheCartesianProductAndBracketsAreNotAxes) {
  const fs::path dir = fresh_dir("wheelsoil_test_sweep_product");
  // output.probes has commas only inside brackets: a plain override of every variant. The
  // radius values carry units with a space; the quoted TOML string and the bare word both work.
  ASSERT_EQ(run_wheelsoil("sweep " + kScenario + kShort + " --set 'wheel.radius=\"20 in\",26 in'" +
                          " --set contact.centripetal=true,false --set 'output.probes=[[1.0, 0.1], "
                          "[2.0, 0.3]]' -o " +
                          dir.string() + " --quiet"),
            0);
  const std::vector<std::string> csv = lines_of(dir / "sweep.csv");
  ASSERT_EQ(csv.size(), 5u);
  std::ifstream json_file(dir / "sweep.json");
  const nlohmann::json sweep = nlohmann::json::parse(json_file);
  ASSERT_EQ(sweep["axes"].size(), 2u);
  EXPECT_EQ(sweep["overrides"].size(), 4u);  // end_time, vtk, figures, probes
  for (const auto& v : sweep["variants"]) {
    const fs::path run = dir / v["directory"].get<std::string>();
    EXPECT_TRUE(fs::exists(run / "probes.csv")) << run;
    EXPECT_EQ(v["status"], "completed");
  }
  EXPECT_TRUE(fs::exists(dir / "wheel.radius=20_in,contact.centripetal=false" / "summary.json"));
  EXPECT_NEAR(sweep["variants"][0]["values_si"]["wheel.radius"].get<double>(), 20 * 0.0254, 1e-12);
  fs::remove_all(dir);
}

TEST(SweepCommand, BadValueInOneVariantExitsTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("wheelsoil_test_sweep_bad");
  EXPECT_EQ(run_wheelsoil("sweep " + kScenario + kShort + " --set 'wheel.radius=0.5,23 kg' -o " +
                          dir.string()),
            2);
  EXPECT_FALSE(fs::exists(dir));
  // A value out of range (a touch-down node beyond the 45 surface nodes): also found before any
  // run.
  EXPECT_EQ(run_wheelsoil("sweep " + kScenario + kShort + " --set wheel.touchdown_node=11,99 -o " +
                          dir.string()),
            2);
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_EQ(
      run_wheelsoil("sweep " + kScenario + kShort + " --set wheel.radius=0.5 -o " + dir.string()),
      2);  // no axis
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_EQ(run_wheelsoil("sweep " + kScenario + kShort + " --set wheel.radius=0.5,,0.6 -o " +
                          dir.string()),
            2);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(SweepCommand, AFailedVariantExitsOneAndIsInTheTable) {
  const fs::path dir = fresh_dir("wheelsoil_test_sweep_failed");
  // A safety factor of 4 is accepted (with a warning) but exceeds the stability limit (model.md 2.6):
  // that variant stops within a few steps; the other completes.
  EXPECT_EQ(run_wheelsoil(
                "sweep " + kScenario +
                " --set solver.end_time=0.03 --set output.vtk=false --set output.figures=false" +
                " --set solver.safety=0.5,4 -o " + dir.string() + " --quiet"),
            1);
  const std::vector<std::string> csv = lines_of(dir / "sweep.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_NE(csv[1].find(",completed"), std::string::npos) << csv[1];
  EXPECT_NE(csv[2].find(",\"stopped: "), std::string::npos) << csv[2];
  fs::remove_all(dir);
}

// Runs WHEELSOIL_BINARY with $WHEELSOIL_SCRIPTS = `scripts` and `arguments`; its exit status, and
// what it printed (standard output and error) in `printed`.
int run_with_scripts(const fs::path& scripts, const std::string& arguments, std::string& printed) {
  const fs::path log = scripts / "printed.txt";
  const std::string command = "WHEELSOIL_SCRIPTS='" + scripts.string() + "' " +
                              std::string(WHEELSOIL_BINARY) + " " + arguments + " > '" +
                              log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  printed = text.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// --quiet silences the comparison script's progress (standard output) but not its warnings and
// errors (standard error); a failing script is a warning that does not change the exit status.
TEST(SweepCommand, QuietKeepsOnlyThePlotScriptsWarnings) {
  const fs::path scripts = fresh_dir("wheelsoil_test_sweep_fake_scripts");
  fs::create_directories(scripts);
  std::ofstream(scripts / "plot_run.py") << "import sys\nsys.exit(0)\n";
  std::ofstream(scripts / "plot_sweep.py")
      << "import sys\nprint('plot progress')\nprint('plot warning', file=sys.stderr)\n"
         "sys.exit(3)\n";
  const std::string sweep = "sweep " + kScenario +
                            " --set solver.end_time=0.004 --set output.vtk=false"
                            " --set output.figures=true --set wheel.radius=0.5,0.6 --jobs 2 -o " +
                            (scripts / "out").string();
  std::string printed;
  ASSERT_EQ(run_with_scripts(scripts, sweep + " --quiet", printed), 0) << printed;
  EXPECT_EQ(printed.find("plot progress"), std::string::npos) << printed;
  EXPECT_NE(printed.find("plot warning"), std::string::npos) << printed;
  EXPECT_NE(printed.find("wheelsoil sweep: warning: plot_sweep.py failed (exit status 3)"),
            std::string::npos)
      << printed;
  ASSERT_EQ(run_with_scripts(scripts, sweep + " --overwrite", printed), 0) << printed;
  EXPECT_NE(printed.find("plot progress"), std::string::npos) << printed;
  fs::remove_all(scripts);
}

}  // namespace
