// Surface edges that pass into the rim between their nodes (model.md 5.2): what the summary
// measures and warns about.
//  - CircleSurface::segment_depth: r less the distance from the centre to the segment, exact (a
//    chord at distance d from the centre: r - d; a segment whose closest point is an end: r - |end|;
//    outside: 0).
//  - A 0.3 m wheel dropped onto the middle of a 1 m surface edge (a grid of 1 m elements) meets no
//    node: the edge holds it at an edge point (tests/wheel/test_segment_contact.cpp), so the
//    summary's max_edge_penetration stays at round-off and no warning is given.
//  - The reference landing: an edge between two contact nodes is a chord, inside the rim by
//    l^2/(8 r) by construction, which is not counted; what is left is second order in the edge
//    length (1.5 mm on the thesis's grid, 0.1 mm at refine 4): below the warning's 10 % of the sinkage.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "program_output.hpp"
#include "test_program.hpp"
#include "wheel/circle_surface.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

TEST(EdgePenetration, SegmentDepthOfACircleIsRLessTheDistanceToTheSegment) {
  const double centre[2] = {0.0, 0.0};
  const CircleSurface circle(centre, 1.0);
  EXPECT_DOUBLE_EQ(circle.segment_depth({-1.0, 0.9}, {1.0, 0.9}), 1.0 - 0.9);  // a chord
  EXPECT_DOUBLE_EQ(circle.segment_depth({0.6, 0.0}, {2.0, 0.0}), 1.0 - 0.6);   // the nearer end inside
  EXPECT_DOUBLE_EQ(circle.segment_depth({-1.0, 1.5}, {1.0, 1.5}), 0.0);        // outside
  EXPECT_DOUBLE_EQ(circle.segment_depth({0.5, 0.5}, {0.5, 0.5}), 1.0 - std::hypot(0.5, 0.5));  // a point
}

nlohmann::json run_summary(const std::string& name, const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_edges_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  testing::run_wheelsoil_output("run " + arguments + " --set output.figures=false --set output.vtk=false -o " +
                                dir.string());
  nlohmann::json summary = nlohmann::json::parse(testing::read_file(dir / "summary.json"), nullptr, false);
  fs::remove_all(dir);
  return summary;
}

bool warns_about_edges(const nlohmann::json& s) {
  for (const auto& w : s["run"]["warnings"])
    if (w.get<std::string>().find("passed") != std::string::npos &&
        w.get<std::string>().find("into the rim between its nodes") != std::string::npos)
      return true;
  return false;
}

TEST(EdgePenetration, AWheelOnTheMiddleOfALongEdgeIsHeldByIt) {
  const nlohmann::json s = run_summary(
      "long-edge",
      "--set domain.length=4 --set domain.nodes_x=5 --set domain.nodes_y=5 --set domain.packing_y=0 "
      "--set wheel.radius=0.3 --set wheel.touchdown_x=1.5 --set wheel.speed=1 --set 'wheel.angle=\"89 deg\"' "
      "--set solver.end_time=0.05");
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["results"]["max_contact_nodes"].get<int>(), 1);  // the edge point alone
  EXPECT_LT(s["results"]["max_edge_penetration"].get<double>(), 1e-12);
  EXPECT_FALSE(warns_about_edges(s));
}

TEST(EdgePenetration, TheReferenceLandingsEdgesStayOutsideTheRimBeyondTheirChords) {
  const nlohmann::json s = run_summary("reference", std::string(WHEELSOIL_SOURCE_DIR) + "/scenarios/thesis/landing-soil-a.toml");
  ASSERT_TRUE(s.is_object());
  const double depth = s["results"]["max_edge_penetration"].get<double>();
  const double sinkage = s["results"]["peak_sinkage"].get<double>();
  EXPECT_LT(depth, 0.1 * sinkage);
  EXPECT_FALSE(warns_about_edges(s));
}

}  // namespace
}  // namespace wheelsoil
