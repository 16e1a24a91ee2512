// The elements' shape quality (model.md 2.9, solver/element_quality.hpp) and the corner-Jacobian
// guard against inversion.
//
// - Exact values: a square has four 90 deg corners (scaled Jacobian 1, cosine 0) and aspect ratio 1;
//   an a x b rectangle has aspect ratio b/a; a rhombus of angle alpha has corners alpha and
//   180 - alpha and scaled Jacobian sin(alpha). Tolerances: a few ulps of the operations.
// - A quadrilateral with a reflex corner has a positive shoelace area and a negative corner
//   Jacobian: the area alone does not see it. The soil model refuses it in the initial mesh and
//   stops an evaluation in which a node has moved to make one, naming the corners.
// - SoilModel::mesh_quality measures what element_quality gives for the worst element, at every
//   kQualityEvery-th evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "solver/element_quality.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ElementGeometry quad(double x1, double y1, double x2, double y2, double x3, double y3, double x4, double y4) {
  return ElementGeometry{{x1, x2, x3, x4}, {y1, y2, y3, y4}};
}

TEST(ElementQuality, SquareRectangleAndRhombusHaveTheirExactMeasures) {
  // Node order of the mesh (y down): 1 (0,0), 2 (a,0), 3 (a,b), 4 (0,b).
  const ElementQuality square = element_quality(quad(0, 0, 1, 0, 1, 1, 0, 1));
  EXPECT_DOUBLE_EQ(square.min_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(square.min_sine, 1.0);
  EXPECT_DOUBLE_EQ(square.max_cosine, 0.0);
  EXPECT_DOUBLE_EQ(square.aspect_ratio, 1.0);
  const ElementQuality rectangle = element_quality(quad(0, 0, 0.5, 0, 0.5, 4, 0, 4));
  EXPECT_NEAR(rectangle.aspect_ratio, 8.0, 1e-14);
  const double alpha = 30.0 * kDeg, c = std::cos(alpha), s = std::sin(alpha);
  const ElementQuality rhombus = element_quality(quad(0, 0, 1, 0, 1 + c, s, c, s));
  EXPECT_NEAR(rhombus.min_sine, std::sin(alpha), 1e-15);
  EXPECT_NEAR(std::acos(rhombus.max_cosine) / kDeg, 30.0, 1e-12);
  EXPECT_NEAR(std::acos(rhombus.min_cosine) / kDeg, 150.0, 1e-12);
  EXPECT_NEAR(rhombus.aspect_ratio, 1.0 / s, 1e-14);
}

// Corner 3 pulled inside the triangle of the other three: a reflex corner (an "arrowhead").
TEST(ElementQuality, AReflexCornerHasPositiveAreaAndANegativeJacobian) {
  const ElementGeometry g = quad(0, 0, 1, 0, 0.3, 0.3, 0, 1);
  EXPECT_GT(g.area(), 0.0);
  const ElementQuality q = element_quality(g);
  EXPECT_LT(q.min_jacobian, 0.0);
  EXPECT_LT(q.min_sine, 0.0);
  EXPECT_EQ(min_corner_jacobian(g), q.min_jacobian);  // the every-step check is the same number
}

// A sliver with a 179 deg corner and every Jacobian positive: caught by its scaled Jacobian.
TEST(ElementQuality, ASliverWithPositiveCornersHasASmallScaledJacobian) {
  const double angle = 179.0 * kDeg;
  // Corner 2 at (1, 0) with its edges to 1 (0, 0) and to 3 at the angle from that edge.
  const ElementGeometry g = quad(0, 0, 1, 0, 1 - std::cos(angle), std::sin(angle), 0, 1);
  const ElementQuality q = element_quality(g);
  EXPECT_GT(q.min_jacobian, 0.0);
  EXPECT_NEAR(q.min_sine, std::sin(1.0 * kDeg), 1e-12);
  EXPECT_NEAR(std::acos(q.min_cosine) / kDeg, 179.0, 1e-9);
}

std::string construction_error(StructuredMesh mesh) {
  try {
    SoilModel soil(std::move(mesh), testing::elastic(1e7, 0.3), testing::weightless(), testing::all_sides(BoundaryType::free));
  } catch (const InvertedElementError& e) {
    return e.what();
  }
  return "";
}

TEST(ElementQuality, AnInitialMeshWithAReflexCornerIsRefused) {
  StructuredMesh mesh = make_rectangular_mesh(2.0, 2.0, 3, 3, 0.0, 0.0);  // 2 x 2 elements of 1 m
  // The centre node (1, 1), corner 3 of element (0, 0), pulled back inside it toward node (0, 0).
  const std::size_t n = mesh.node(1, 1);
  mesh.x[n] = 0.3, mesh.y[n] = 0.3;
  const std::string message = construction_error(mesh);
  EXPECT_NE(message.find("element 0 (i=0, j=0) is inverted"), std::string::npos) << message;
  EXPECT_NE(message.find("J3 = -"), std::string::npos) << message;
}

TEST(ElementQuality, AnEvaluationInWhichACornerTurnsReflexStops) {
  SoilModel soil(make_rectangular_mesh(2.0, 2.0, 3, 3, 0.0, 0.0), testing::elastic(1e7, 0.3), testing::weightless(),
                 testing::all_sides(BoundaryType::free));
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{0.5, std::nullopt});
  integ->initialize(system, 0.0);
  const std::size_t n = soil.mesh().node(1, 1);
  soil.nodes().ux[n] = -0.7, soil.nodes().uy[n] = -0.7;  // to (0.3, 0.3): element 0 keeps A > 0
  const ElementGeometry g = soil.current_geometry(0);
  ASSERT_GT(g.area(), 0.0);
  try {
    soil.evaluate_forces(0.0, 1e-6);
    ADD_FAILURE() << "the reflex corner was not caught";
  } catch (const InvertedElementError& e) {
    EXPECT_EQ(e.element, 0u);
    EXPECT_GT(e.area, 0.0);
    EXPECT_LT(e.corner_jacobian[2], 0.0);
    EXPECT_DOUBLE_EQ(e.corners.x[2], 0.3);
  }
}

TEST(ElementQuality, TheModelMeasuresTheWorstElementEveryKQualityEvery) {
  SoilModel soil(make_rectangular_mesh(4.0, 2.0, 5, 3, 0.0, 0.0), testing::elastic(1e7, 0.3), testing::weightless(),
                 testing::all_sides(BoundaryType::free));
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{0.5, std::nullopt});
  integ->initialize(system, 0.0);  // the first evaluation measures
  EXPECT_EQ(soil.quality_measurements(), 1u);
  EXPECT_NEAR(soil.mesh_quality().min_corner_angle_deg, 90.0, 1e-12);
  EXPECT_NEAR(soil.mesh_quality().max_aspect_ratio, 1.0, 1e-12);
  // Shear node (2, 1) by 0.4 m in x: elements (1, 0), (2, 0), (1, 1), (2, 1) turn into
  // parallelogram-like quadrilaterals; the next measurement sees them.
  soil.nodes().ux[soil.mesh().node(2, 1)] = 0.4;
  for (std::uint64_t k = 1; k < SoilModel::kQualityEvery; ++k) {
    soil.evaluate_forces(0.0, 1e-9);
    EXPECT_EQ(soil.quality_measurements(), 1u);
  }
  soil.evaluate_forces(0.0, 1e-9);
  EXPECT_EQ(soil.quality_measurements(), 2u);
  const SoilModel::MeshQuality& q = soil.mesh_quality();
  double min_sine = 2.0;
  for (std::size_t e = 0; e < soil.element_count(); ++e)
    min_sine = std::min(min_sine, element_quality(soil.current_geometry(e)).min_sine);
  EXPECT_EQ(q.min_scaled_jacobian, min_sine);
  EXPECT_EQ(element_quality(soil.current_geometry(q.worst_element)).min_sine, min_sine);
  EXPECT_LT(q.min_corner_angle_deg, 90.0);
  EXPECT_GT(q.max_corner_angle_deg, 90.0);
}

}  // namespace
}  // namespace wheelsoil
