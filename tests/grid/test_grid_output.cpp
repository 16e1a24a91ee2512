// Tests of grid.vtu (model.md 12): the grid of `wheelsoil grid` is an input of later runs, so its
// coordinates must read back bit for bit, and a failed write must never leave half a file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "grid/grid_output.hpp"
#include "grid/grid_spec.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The relaxed sinusoid example: coordinates with all 17 digits in use.
StructuredMesh example_grid() {
  return generate_grid(load_grid_file(fs::path(WHEELSOIL_SOURCE_DIR) / "examples" / "grids" /
                                      "sinusoid-r1-n3.toml"))
      .mesh;
}

fs::path fresh_directory(const std::string& name) {
  // The process id keeps two builds' test runs (ctest -j) apart.
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(GridOutput, CoordinatesReadBackExactly) {
  const StructuredMesh mesh = example_grid();
  const fs::path dir = fresh_directory("wheelsoil_test_grid_vtu_exact");
  write_grid_vtu(mesh, dir / "grid.vtu");
  const std::string text = read_text(dir / "grid.vtu");
  const std::size_t points = text.find("<Points>");
  ASSERT_NE(points, std::string::npos);
  std::istringstream values(text.substr(text.find('>', text.find("<DataArray", points)) + 1));
  std::size_t exact = 0;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    std::string x, y, z;
    values >> x >> y >> z;
    exact += (std::strtod(x.c_str(), nullptr) == mesh.x[n] &&
              std::strtod(y.c_str(), nullptr) == mesh.y[n] && z == "0");
  }
  EXPECT_EQ(exact, mesh.node_count());
  // The grid indices are integers, as ParaView shows them.
  EXPECT_NE(text.find("<DataArray type=\"Int32\" Name=\"i\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(GridOutput, FailedWriteLeavesNoPartialFile) {
  const StructuredMesh mesh = example_grid();
  // Into a folder that does not exist: an error, and no file at all.
  const fs::path dir = fresh_directory("wheelsoil_test_grid_vtu_atomic");
  EXPECT_ANY_THROW(write_grid_vtu(mesh, dir / "missing" / "grid.vtu"));
  EXPECT_FALSE(fs::exists(dir / "missing" / "grid.vtu"));
  // Over a previous grid whose temporary file cannot be made (a folder is in the way; chmod would
  // not stop root): an error, and the previous grid.vtu stays whole.
  write_grid_vtu(mesh, dir / "grid.vtu");
  const std::string previous = read_text(dir / "grid.vtu");
  fs::create_directories(dir / "grid.vtu.tmp");
  EXPECT_ANY_THROW(write_grid_vtu(mesh, dir / "grid.vtu"));
  EXPECT_EQ(read_text(dir / "grid.vtu"), previous);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wheelsoil
