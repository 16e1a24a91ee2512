// domain.refine and the packing per unit of the normalised coordinate (model.md 6.1): refinement
// keeps every grid line of the unrefined grid, the grading and the touch-down position; the
// reference grid is today's 45 x 10 grid to the last bit; the reference landing runs refined.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grid/soil_mesh.hpp"
#include "mesh/mesh_refinement.hpp"
#include "scenario/scenario.hpp"
#include "test_program.hpp"
#include "wheel/rigid_wheel.hpp"
#include "mesh/surface_profile.hpp"

namespace {

using namespace wheelsoil;
namespace fs = std::filesystem;

const std::string kScenario = std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/thesis/landing-soil-a.toml";

Scenario reference(int refine, std::vector<std::string> sets = {}) {
  sets.push_back("domain.refine=" + std::to_string(refine));
  return load_scenario(kScenario, sets);
}

TEST(Refinement, ReferenceGridIsTheThesisGridToTheLastBit) {
  // The thesis's grid: B = 0.3 per line on 10 lines (model.md 8), as make_rectangular_mesh
  // builds it; the scenario's packing_y = 2.7 over the depth must give the same doubles.
  const StructuredMesh thesis = make_rectangular_mesh(12 * 0.3048, 4 * 0.3048, 45, 10, 0.0, 0.3);
  const StructuredMesh mesh = build_mesh(reference(1));
  ASSERT_EQ(mesh.node_count(), 450u);
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    EXPECT_EQ(mesh.x[n], thesis.x[n]) << "node " << n;
    EXPECT_EQ(mesh.y[n], thesis.y[n]) << "node " << n;
  }
}

TEST(Refinement, RefinedGridKeepsEveryLineOfTheUnrefinedGrid) {
  const StructuredMesh coarse = build_mesh(reference(1));
  for (int k : {2, 3, 4}) {
    const StructuredMesh fine = build_mesh(reference(k));
    ASSERT_EQ(fine.imax, k * coarse.imax);
    ASSERT_EQ(fine.jmax, k * coarse.jmax);
    // 1e-12 of the domain length: a few roundings of sinh and of the products (exact for k a
    // power of two, where B / k and the node positions are exact scalings).
    const double tol = 1e-12 * 12 * 0.3048;
    for (int j = 0; j <= coarse.jmax; ++j)
      for (int i = 0; i <= coarse.imax; ++i) {
        EXPECT_NEAR(fine.x[fine.node(k * i, k * j)], coarse.x[coarse.node(i, j)], tol);
        EXPECT_NEAR(fine.y[fine.node(k * i, k * j)], coarse.y[coarse.node(i, j)], tol)
            << "k = " << k << ", node (" << i << ", " << j << ")";
      }
  }
}

TEST(Refinement, PackingGivesTheSameGradingForAnyNumberOfGridLines) {
  // g(eta) = sinh(beta eta) / sinh(beta) (model.md 6.1): on 41 lines the node at eta = 1/4 lies
  // where it lies on 5 lines, to rounding (1e-12 of the depth).
  Scenario five = reference(1, {"domain.nodes_y=5"});
  Scenario many = reference(1, {"domain.nodes_y=41"});
  const StructuredMesh a = build_mesh(five), b = build_mesh(many);
  for (int j = 0; j <= 4; ++j)
    EXPECT_NEAR(b.y[b.node(0, 10 * j)], a.y[a.node(0, j)], 1e-12 * 4 * 0.3048);
}

TEST(Refinement, FirstCellConvergesToTheGradingsSlopeAtTheSurface) {
  // The first cell of the refined grid, depth sinh(beta / (9 k)) / sinh(beta), times 9 k over the
  // depth tends to beta / sinh(beta) (the slope of g at the surface) with an error of
  // (beta / sinh beta) (x^2 / 6 + x^4 / 120), x = beta / 9 k (the sinh series): it falls fourfold
  // per doubling of k. The x^4 term is x^2 / 20 <= 0.45 % of the first (x <= 0.3), and shifts the
  // ratio of successive errors by at most 4 (3/4) 0.45 % = 0.014.
  const double beta = 2.7, depth = 4 * 0.3048;
  std::vector<double> error;
  for (int k : {1, 2, 4, 8}) {
    const StructuredMesh m = build_mesh(reference(k));
    const double first = m.y[m.node(0, 1)];
    const double scaled = first * 9 * k / depth;
    error.push_back(std::abs(scaled - beta / std::sinh(beta)));
    EXPECT_NEAR(error.back(), beta / std::sinh(beta) * std::pow(beta / (9 * k), 2) / 6,
                0.01 * error.back())
        << "k = " << k;
  }
  for (std::size_t n = 1; n < error.size(); ++n) EXPECT_NEAR(error[n - 1] / error[n], 4.0, 0.02);
}

double touchdown_x_of(const Scenario& s) {
  const StructuredMesh mesh = build_mesh(s);
  const SurfaceProfile surface(mesh);
  return RigidWheel(s.wheels.front().wheel, s.soil.gravity, surface).x();
}

TEST(Refinement, TouchDownStaysAtThreeFeet) {
  for (int k : {1, 2, 4}) {
    EXPECT_EQ(touchdown_x_of(reference(k)), 3 * 0.3048) << "k = " << k;
    // touchdown_node counts the nodes of the unrefined grid: node 11 is 3 ft at any k.
    EXPECT_EQ(touchdown_x_of(reference(k, {"wheel.touchdown_node=11"})), 3 * 0.3048) << "k = " << k;
  }
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_refine_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string run_status(const fs::path& dir) {
  const auto summary = nlohmann::json::parse(wheelsoil::testing::read_file(dir / "summary.json"));
  return summary["run"]["status"].get<std::string>();
}

TEST(Refinement, ReferenceLandingRunsRefinedTwice) {
  const fs::path dir = scratch("k2");
  ASSERT_EQ(wheelsoil::testing::run_wheelsoil("run " + kScenario +
                                              " --quiet --threads 1 --set domain.refine=2 --set "
                                              "solver.end_time=0.01 --set output.figures=false "
                                              "--set output.vtk=false -o " +
                                              dir.string()),
            0);
  EXPECT_EQ(run_status(dir), "completed");
  fs::remove_all(dir);
}

TEST(Refinement, The181By41GridRunsWithTheSameGrading) {
  // 181 x 41 lines with packing_y = 2.7 over the depth: the 45 x 10 grading, a top cell of
  // 11 mm (it was 4.6 um with B = 0.3 per line), past the 1.2e-5 s where that grid inverted.
  const fs::path dir = scratch("181x41");
  ASSERT_EQ(wheelsoil::testing::run_wheelsoil("run " + kScenario +
                                              " --quiet --threads 1 --set domain.nodes_x=181 --set "
                                              "domain.nodes_y=41 --set solver.end_time=0.002 --set "
                                              "output.figures=false --set output.vtk=false -o " +
                                              dir.string()),
            0);
  EXPECT_EQ(run_status(dir), "completed");
  fs::remove_all(dir);
}

}  // namespace
