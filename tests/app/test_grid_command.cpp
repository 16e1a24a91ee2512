// End-to-end test of `wheelsoil grid` (model.md 12): files, keys, exit statuses, overwrite refusal.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test_program.hpp"

namespace {

using wheelsoil::testing::run_wheelsoil;

TEST(GridCommand, WritesVtuAndJsonAndRefusesToOverwrite) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "wheelsoil_test_grid_command";
  std::filesystem::remove_all(dir);
  const std::string grid =
      std::string(WHEELSOIL_SOURCE_DIR) + "/examples/grids/sinusoid-r1-n3.toml";
  ASSERT_EQ(run_wheelsoil("grid " + grid + " -o " + dir.string() + " --no-plot"), 0);

  std::ifstream json_file(dir / "grid.json");
  const nlohmann::json report = nlohmann::json::parse(json_file);
  for (const char* key : {"iterations", "converged", "final_change", "scale_factor",
                          "max_orthogonality_deviation_deg", "mean_orthogonality_deviation_deg",
                          "min_cell_area", "inverted_cells"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_TRUE(report["converged"].get<bool>());
  EXPECT_EQ(report["inverted_cells"].get<int>(), 0);

  std::ifstream vtu(dir / "grid.vtu");
  const std::string text((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(text.find("NumberOfPoints=\"264\" NumberOfCells=\"231\""),
            std::string::npos);  // 22 x 12 nodes

  EXPECT_EQ(run_wheelsoil("grid " + grid + " -o " + dir.string() + " --no-plot"),
            2);  // holds grid.json
  EXPECT_EQ(run_wheelsoil("grid " + grid + " -o " + dir.string() + " --no-plot --overwrite"), 0);
  EXPECT_EQ(run_wheelsoil("grid /nonexistent/grid.toml -o " + dir.string() + " --no-plot"), 2);
  std::filesystem::remove_all(dir);
}

// Runs WHEELSOIL_BINARY with `environment` ("NAME=value ...", shell words) and `arguments`; its
// exit status, and what it printed (standard output and error) in `printed`.
int run_capturing(const std::string& environment, const std::string& arguments,
                  std::string& printed) {
  const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                    ("wheelsoil_test_grid_log_" + std::to_string(getpid()));
  const std::string command = environment + " " + std::string(WHEELSOIL_BINARY) + " " + arguments +
                              " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  printed = wheelsoil::testing::read_file(log);
  std::filesystem::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kTriangle = std::string(WHEELSOIL_SOURCE_DIR) + "/examples/grids/triangle.toml";

// The picture is an extra: without plot_grid.py the grid files are written all the same, the
// exit status is that of the grid (0), and the warning names the script's path.
TEST(GridCommand, MissingPlotScriptIsAWarningThatNamesIt) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("wheelsoil_test_grid_no_script_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::string printed;
  EXPECT_EQ(run_capturing("WHEELSOIL_SCRIPTS='" + (dir / "no-scripts").string() + "'",
                          "grid " + kTriangle + " -o " + dir.string(), printed),
            0);
  EXPECT_TRUE(std::filesystem::exists(dir / "grid.vtu"));
  EXPECT_NE(printed.find("wheelsoil grid: warning: " + (dir / "no-scripts/plot_grid.py").string() +
                         " not found (set WHEELSOIL_SCRIPTS"),
            std::string::npos)
      << printed;
  EXPECT_FALSE(std::filesystem::exists(dir / "grid.png"));
  std::filesystem::remove_all(dir);
}

// The plot script is started without a shell, so an output directory with spaces and quotes in
// its name gets its grid.png.
TEST(GridCommand, PlotIsDrawnIntoADirectoryWithQuotesInItsName) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("wheelsoil test 'grid' \"plot\" " + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::string quoted = "'";
  for (char c : dir.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  std::string printed;
  ASSERT_EQ(run_capturing("", "grid " + kTriangle + " -o " + quoted, printed), 0) << printed;
  const std::string png = wheelsoil::testing::read_file(dir / "grid.png");
  EXPECT_EQ(png.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0) << printed;
  EXPECT_EQ(printed.find("warning"), std::string::npos) << printed;
  std::filesystem::remove_all(dir);
}

}  // namespace
