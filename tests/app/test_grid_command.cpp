// End-to-end test of `wheelsoil grid` (SPEC 12): files, keys, exit statuses, overwrite refusal.
#include <gtest/gtest.h>
#include <sys/wait.h>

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

}  // namespace
