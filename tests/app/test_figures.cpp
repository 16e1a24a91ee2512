// End-to-end test of the figures (model.md 8, 10, 12): a short reference landing makes
// RUN_DIR/figures/*.png and RUN_DIR/report.html at the end of `wheelsoil run`; `wheelsoil plot`
// redraws them, and refuses (exit status 2) a directory that holds no run.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "test_program.hpp"

namespace {

namespace fs = std::filesystem;

using wheelsoil::testing::pvd_times;
using wheelsoil::testing::run_wheelsoil;

std::string read_text(const fs::path& file) {
  return wheelsoil::testing::read_file(file);
}

bool is_png(const fs::path& file) {
  const std::string bytes = read_text(file);
  return bytes.size() > 1000 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// The figures of a wheel run (model.md 8) and the energies; probes.png only with output.probes.
constexpr const char* kWheelFigures[] = {
    "drag_ratio.png",       "sinkage_ratio.png",     "velocity.png",          "distance.png",
    "angular_velocity.png", "contact_nodes.png",     "contact_angles.png",    "contact_forces.png",
    "deformed_grid.png",    "velocity_contours.png", "velocity_surfaces.png", "energy.png"};

fs::path fresh_directory(const std::string& name) {
  // The process id keeps two builds' test runs (ctest -j) apart.
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(Figures, ShortLandingMakesEveryFigureAndTheReport) {
  const fs::path dir = fresh_directory("wheelsoil_test_figures");
  ASSERT_EQ(run_wheelsoil("run -q -o " + dir.string() +
                          " --set solver.end_time=0.01 --set 'output.snapshot_times=[0.005]'"),
            0);
  const std::string report = read_text(dir / "report.html");
  ASSERT_FALSE(report.empty());
  EXPECT_NE(report.find("<table"), std::string::npos);
  EXPECT_NE(report.find("peak_drag_ratio"), std::string::npos);
  for (const char* name : kWheelFigures) {
    EXPECT_TRUE(is_png(dir / "figures" / name)) << name;
    EXPECT_NE(report.find(std::string("src=\"figures/") + name + "\""), std::string::npos) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "figures" / "probes.png"));  // no probes in this run
  EXPECT_FALSE(fs::exists(dir / "figures" / "strut.png"));   // no landing gear

  // `wheelsoil plot` redraws them at a chosen time (the 0.005 s snapshot).
  fs::remove_all(dir / "figures");
  fs::remove(dir / "report.html");
  ASSERT_EQ(run_wheelsoil("plot " + dir.string() + " --time 0.005 -q"), 0);
  for (const char* name : kWheelFigures) EXPECT_TRUE(is_png(dir / "figures" / name)) << name;
  // The snapshot nearest 0.005 s is the one written at the first step after it (one step is
  // about 2.5e-4 s), named in the report with 4 significant digits.
  double nearest = -1.0;
  for (double t : pvd_times(dir / "fields.pvd"))
    if (std::abs(t - 0.005) < std::abs(nearest - 0.005)) nearest = t;
  EXPECT_GE(nearest, 0.005);
  EXPECT_LT(nearest, 0.0053);
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.4g s", nearest);
  EXPECT_NE(read_text(dir / "report.html").find(shown), std::string::npos) << shown;
  fs::remove_all(dir);
}

TEST(Figures, SoilOnlyRunGetsTheFiguresThatMakeSense) {
  const fs::path dir = fresh_directory("wheelsoil_test_figures_soil");
  ASSERT_EQ(
      run_wheelsoil("run -q -o " + dir.string() +
                    " --set wheel.enabled=false --set boundaries.surface_load.pressure=1e5"
                    " --set boundaries.surface_load.x_min=1.5 --set boundaries.surface_load.x_max=2"
                    " --set 'output.probes=[[1.75, 0.3]]' --set solver.end_time=0.004"
                    " --set 'output.snapshot_times=[0.002]'"),
      0);
  for (const char* name : {"energy.png", "deformed_grid.png", "velocity_contours.png",
                           "velocity_surfaces.png", "probes.png"})
    EXPECT_TRUE(is_png(dir / "figures" / name)) << name;
  EXPECT_FALSE(fs::exists(dir / "figures" / "drag_ratio.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "contact_forces.png"));
  EXPECT_NE(read_text(dir / "report.html").find("soil-only run"), std::string::npos);
  fs::remove_all(dir);
}

// A landing-gear run (docs/landing-gear.md) adds the strut and load-factor figures; other wheel runs
// skip them (the first test: they are not drawn there).
TEST(Figures, LandingGearRunGetsTheStrutFigures) {
  const fs::path dir = fresh_directory("wheelsoil_test_figures_gear");
  ASSERT_EQ(run_wheelsoil("run -q " + std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/landing-gear-367-80.toml -o " +
                          dir.string() + " --set solver.end_time=0.02 --set 'output.snapshot_times=[0.01]'"),
            0);
  for (const char* name : {"strut.png", "load_factor.png", "drag_ratio.png"})
    EXPECT_TRUE(is_png(dir / "figures" / name)) << name;
  EXPECT_NE(read_text(dir / "report.html").find("peak_strut_force"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Figures, PlotRefusesADirectoryWithoutARun) {
  const fs::path dir = fresh_directory("wheelsoil_test_figures_empty");
  fs::create_directories(dir);
  EXPECT_EQ(run_wheelsoil("plot " + dir.string()), 2);  // no summary.json, no history.csv
  std::ofstream(dir / "summary.json") << "{}";
  EXPECT_EQ(run_wheelsoil("plot " + dir.string()), 2);  // no history.csv
  EXPECT_EQ(run_wheelsoil("plot " + (dir / "missing").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

// Runs WHEELSOIL_BINARY with $WHEELSOIL_SCRIPTS = `scripts` and `arguments`; its exit status, and
// what it printed (standard output and error) in `printed`.
int run_with_scripts(const fs::path& scripts, const std::string& arguments, std::string& printed) {
  const fs::path log = fs::temp_directory_path() /
                       ("wheelsoil_test_figures_log_" + std::to_string(getpid()) + ".txt");
  const std::string command = "WHEELSOIL_SCRIPTS='" + scripts.string() + "' " +
                              std::string(WHEELSOIL_BINARY) + " " + arguments + " > '" +
                              log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  printed = read_text(log);
  fs::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Without the script there are no figures: exit status 1 and a message that names the path
// looked at and the variable that changes it.
TEST(Figures, MissingScriptIsNamedWithItsPath) {
  const fs::path dir = fresh_directory("wheelsoil_test_figures_no_script");
  fs::create_directories(dir);
  std::string printed;
  EXPECT_EQ(run_with_scripts(dir / "no-scripts", "plot " + dir.string(), printed), 1);
  EXPECT_NE(printed.find("wheelsoil: error: " + (dir / "no-scripts" / "plot_run.py").string() +
                         " not found (set WHEELSOIL_SCRIPTS to the folder that holds plot_run.py)"),
            std::string::npos)
      << printed;
  fs::remove_all(dir);
}

// The script is started without a shell: a run directory whose name has spaces, quotes and a $
// reaches it as one argument, unchanged; the options follow; its exit status 2 (not a run
// directory) is the command's.
TEST(Figures, ScriptGetsItsArgumentsVerbatimAndItsStatusIsKept) {
  const fs::path scripts = fresh_directory("wheelsoil_test_figures_fake_scripts");
  fs::create_directories(scripts);
  std::ofstream(scripts / "plot_run.py")
      << "import json, pathlib, sys\n"
         "pathlib.Path(sys.argv[1], 'argv.json').write_text(json.dumps(sys.argv[1:]))\n"
         "sys.exit(2)\n";
  const fs::path run_dir = scripts / "it's a \"run\" $HOME";
  fs::create_directories(run_dir);
  std::string quoted = "'";  // the test's own shell needs the name quoted; the program does not
  for (char c : run_dir.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  std::string printed;
  EXPECT_EQ(run_with_scripts(scripts, "plot " + quoted + " --time 0.5 -q", printed), 2) << printed;
  EXPECT_EQ(read_text(run_dir / "argv.json"), "[\"" +
                                                  (scripts / "it's a \\\"run\\\" $HOME").string() +
                                                  "\", \"--time\", \"0.5\", \"--quiet\"]");
  fs::remove_all(scripts);
}

}  // namespace
