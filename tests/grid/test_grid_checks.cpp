// The checks of a soil grid before a run (model.md 6.1): cells below 1e-3 of the mean cell size,
// inverted cells and cells with a corner below 5 deg are refused with exit status 2, and the
// message names the keys and a packing that passes; a bad domain.grid path names the key and
// says what it is relative to.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "grid/soil_mesh.hpp"
#include "mesh/grid_quality.hpp"
#include "grid/grid_spec.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "test_program.hpp"

namespace {

using namespace wheelsoil;
namespace fs = std::filesystem;

const std::string kScenario = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/thesis/landing-soil-a.toml";

std::string error_of(const std::vector<std::string>& sets) {
  try {
    load_scenario(kScenario, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GridChecks, ReferenceGridPasses) {
  const GridCellCheck c = check_grid_cells(build_mesh(load_scenario(kScenario)));
  EXPECT_TRUE(c.passes()) << c.problem();
  EXPECT_EQ(c.inverted_cells, 0);
  EXPECT_NEAR(c.smallest_angle_deg, 90.0, 1e-9);  // a rectangle
}

TEST(GridChecks, ThinTopCellOfThePerLinePackingIsFound) {
  // B = 0.3 per line on 41 lines (the old meaning of packing_y): top cell
  // depth sinh(0.3) / sinh(12) = 4.56 um (1 % for the three digits quoted).
  const StructuredMesh m = make_rectangular_mesh(12 * 0.3048, 4 * 0.3048, 181, 41, 0.0, 0.3);
  const GridCellCheck c = check_grid_cells(m);
  EXPECT_NEAR(c.smallest_size, 4 * 0.3048 * std::sinh(0.3) / std::sinh(12.0), 1e-12);
  EXPECT_NEAR(c.smallest_size, 4.56e-6, 0.01 * 4.56e-6);
  EXPECT_EQ(c.smallest_j, 0);
  EXPECT_TRUE(c.too_small());
  EXPECT_FALSE(c.passes());
}

StructuredMesh unit_square() {
  return make_rectangular_mesh(1.0, 1.0, 2, 2, 0.0, 0.0);
}

// The parallelogram (0, 0), (1, 0), (1 - cos a, sin a), (-cos a, sin a) (y down): corners of
// `deg` degrees at local nodes 2 and 4, 180 - deg at 1 and 3; convex, not inverted.
StructuredMesh corner_of(double deg) {
  StructuredMesh m = unit_square();
  const double a = deg * M_PI / 180.0;
  m.x[m.node(1, 1)] = 1.0 - std::cos(a);
  m.y[m.node(1, 1)] = std::sin(a);
  m.x[m.node(0, 1)] = -std::cos(a);
  m.y[m.node(0, 1)] = std::sin(a);
  return m;
}

TEST(GridChecks, CornerAngleBelowFiveDegreesIsNearlyDegenerate) {
  const GridCellCheck sharp = check_grid_cells(corner_of(3.0));
  EXPECT_NEAR(sharp.smallest_angle_deg, 3.0, 1e-9);
  EXPECT_TRUE(sharp.too_sharp());
  EXPECT_EQ(sharp.inverted_cells, 0);
  EXPECT_NE(sharp.problem().find("nearly degenerate"), std::string::npos) << sharp.problem();
  const GridCellCheck fine = check_grid_cells(corner_of(10.0));
  EXPECT_NEAR(fine.smallest_angle_deg, 10.0, 1e-9);
  EXPECT_FALSE(fine.too_sharp());
}

TEST(GridChecks, InvertedCellIsFound) {
  StructuredMesh m = unit_square();
  m.x[m.node(1, 1)] = -0.5;  // the corner at (1, 0) turns the wrong way
  m.y[m.node(1, 1)] = 0.2;
  const GridCellCheck c = check_grid_cells(m);
  EXPECT_EQ(c.inverted_cells, 1);
  EXPECT_EQ(c.inverted_i, 0);
  EXPECT_NE(c.problem().find("inverted"), std::string::npos);
}

TEST(GridChecks, ShippedExampleGridsPass) {
  // The thesis's body-fitted test domains (examples/grids, model.md 6): relaxed grids with
  // straight corners, all above the limits with margin (their smallest corner is the figure in
  // the message; the limit is 5 deg).
  for (const char* name : {"circle", "triangle", "inclined-slope-1-10", "sinusoid-r1-n3"}) {
    const fs::path file =
        fs::path(WHEELSOIL_SOURCE_DIR) / "examples/grids" / (std::string(name) + ".toml");
    const GridCellCheck c = check_grid_cells(generate_grid(load_grid_file(file)).mesh);
    EXPECT_TRUE(c.passes()) << name << ": " << c.problem();
    EXPECT_GT(c.smallest_angle_deg, 4 * kMinCornerAngleDeg) << name;
  }
}

TEST(GridChecks, ScenarioRefusesAThinCellNamingTheKeysAndAPackingThatPasses) {
  // packing_y = 12 over the depth is B = 0.3 per line on 41 lines.
  const std::string m =
      error_of({"domain.nodes_x=181", "domain.nodes_y=41", "domain.packing_y=12"});
  EXPECT_NE(m.find("domain.packing_y"), std::string::npos) << m;
  EXPECT_NE(m.find("domain.nodes_y = 41"), std::string::npos) << m;
  EXPECT_NE(m.find("domain.refine = 1"), std::string::npos) << m;
  EXPECT_NE(m.find("element (0, 0)"), std::string::npos) << m;
  std::smatch fix;
  ASSERT_TRUE(std::regex_search(m, fix, std::regex("packing_y = ([0-9.]+) or less"))) << m;
  const double largest = std::stod(fix[1].str());
  EXPECT_LT(largest, 12.0);
  // The value offered passes; one 1 % above it (past its three digits) does not.
  EXPECT_NO_THROW(load_scenario(
      kScenario, {"domain.nodes_x=181", "domain.nodes_y=41", "domain.packing_y=" + fix[1].str()}));
  EXPECT_NE(error_of({"domain.nodes_x=181", "domain.nodes_y=41",
                      "domain.packing_y=" + std::to_string(largest * 1.01)}),
            "");
}

TEST(GridChecks, ProgramExitsWithStatusTwoForAThinCell) {
  EXPECT_EQ(wheelsoil::testing::run_wheelsoil(
                "run " + kScenario + " --set domain.nodes_y=41 --set domain.packing_y=12 -o " +
                (fs::temp_directory_path() / "wheelsoil_thin_cell").string()),
            2);
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "wheelsoil_thin_cell"));
}

TEST(GridChecks, BadGridPathNamesTheKeyAndWhatItIsRelativeTo) {
  const fs::path dir = fs::temp_directory_path() / "wheelsoil_grid_path";
  fs::create_directories(dir);
  const fs::path scenario = dir / "scenario.toml";
  { std::ofstream(scenario) << "[domain]\ngrid = \"grids/missing.toml\"\n"; }
  std::string m;
  try {
    build_mesh(load_scenario(scenario));
  } catch (const InputError& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("key 'domain.grid'"), std::string::npos) << m;
  EXPECT_NE(m.find("relative to the folder of the scenario file"), std::string::npos) << m;
  EXPECT_NE(m.find(dir.string()), std::string::npos) << m;
  EXPECT_NE(m.find((dir / "grids/missing.toml").string()), std::string::npos) << m;
  EXPECT_EQ(wheelsoil::testing::run_wheelsoil("run " + scenario.string() + " -o " +
                                              (dir / "out").string()),
            2);
  fs::remove_all(dir);
}

}  // namespace
