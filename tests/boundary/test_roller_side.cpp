// Roller sides (model.md 4.3): a roller prescribes the velocity normal to its side and leaves the
// tangential one free. The soil model prescribes an axis component, the normal one only on an
// axis-aligned side, so it refuses a roller side with an edge more than 1e-6 rad off the axis
// (std::invalid_argument naming the side, the angle and the remedy).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

using testing::all_sides;
using testing::elastic;
using testing::weightless;

// A 2 m x 1 m block sheared by x -> x + slope y: the rear and front sides make atan(slope) with
// the y axis; the surface (y = 0) and the bottom (y = 1) stay along x.
StructuredMesh sheared_block(double slope) {
  StructuredMesh mesh = make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0);
  for (std::size_t n = 0; n < mesh.node_count(); ++n) mesh.x[n] += slope * mesh.y[n];
  return mesh;
}

BoundaryConditions free_but(BoundarySide side, BoundaryType type) {
  BoundaryConditions bc = all_sides(BoundaryType::free);
  bc[side] = type;
  return bc;
}

// The message of the std::invalid_argument the constructor throws; empty when it accepts.
std::string construction_error(StructuredMesh mesh, const BoundaryConditions& bc) {
  try {
    SoilModel soil(std::move(mesh), elastic(1e7, 0.3), weightless(), bc);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

// Slope 0.1: every edge of the front side makes atan(0.1) = 0.0997 rad (3 digits) with y.
TEST(RollerSide, InclinedRollerSideIsRefusedNamingSideAngleAndRemedy) {
  const std::string message =
      construction_error(sheared_block(0.1), free_but(BoundarySide::front, BoundaryType::roller));
  EXPECT_NE(message.find("front side is a roller"), std::string::npos) << message;
  EXPECT_NE(message.find("0.0997 rad with the y axis"), std::string::npos) << message;
  EXPECT_NE(message.find("use fixed or transmitting, or straighten the side"), std::string::npos)
      << message;
}

// The tolerance, 1e-6 rad, separates round-off of a straight side (1e-9 rad here, still far
// above real round-off) from an inclination meant as geometry (1e-5 rad).
TEST(RollerSide, ToleranceSeparatesRoundOffFromInclination) {
  EXPECT_EQ(
      construction_error(sheared_block(1e-9), free_but(BoundarySide::rear, BoundaryType::roller)),
      "");
  EXPECT_NE(
      construction_error(sheared_block(1e-5), free_but(BoundarySide::rear, BoundaryType::roller)),
      "");
}

// Only rollers need an axis: fixed and transmitting sides may be inclined, and rollers on the
// straight surface and bottom of the sheared block are accepted.
TEST(RollerSide, InclinedSidesAcceptFixedAndTransmitting) {
  BoundaryConditions bc;
  bc[BoundarySide::surface] = BoundaryType::roller;
  bc[BoundarySide::bottom] = BoundaryType::roller;
  bc[BoundarySide::rear] = BoundaryType::fixed;
  bc[BoundarySide::front] = BoundaryType::transmitting;
  EXPECT_EQ(construction_error(sheared_block(0.1), bc), "");
}

// Roller walls (rear, front) and a fixed floor on an axis-aligned block, gravity on, no initial
// stress: at rest no element is strained, so the only force is m g (down, +y). The wall nodes
// then accelerate at g along the wall and not at all across it; the floor does not move. The
// tolerance of g is the round-off of (m g) (1/m), two roundings: 1e-15 relative.
TEST(RollerSide, AxisAlignedRollerWallStopsNormalAndFreesTangentialMotion) {
  SoilSettings settings = weightless();
  settings.gravity = 9.81;
  BoundaryConditions bc = all_sides(BoundaryType::roller);
  bc[BoundarySide::surface] = BoundaryType::free;
  bc[BoundarySide::bottom] = BoundaryType::fixed;
  SoilModel soil(make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0), elastic(1e7, 0.3), settings, bc);
  const StructuredMesh& mesh = soil.mesh();
  const std::vector<double> at_rest(soil.node_count(), 0.0);
  soil.evaluate_forces(0.0, 0.0);
  soil.accelerations_from_forces(1e-4, at_rest.data(), at_rest.data());
  const auto& nodes = soil.nodes();
  for (int j = 0; j < mesh.jmax; ++j)
    for (int i : {0, mesh.imax}) {
      const std::size_t n = mesh.node(i, j);
      EXPECT_EQ(nodes.ax[n], 0.0) << "wall node i=" << i << " j=" << j;
      EXPECT_NEAR(nodes.ay[n], 9.81, 1e-15 * 9.81) << "wall node i=" << i << " j=" << j;
    }
  for (int i = 0; i <= mesh.imax; ++i) {
    EXPECT_EQ(nodes.ax[mesh.node(i, mesh.jmax)], 0.0);
    EXPECT_EQ(nodes.ay[mesh.node(i, mesh.jmax)], 0.0);
  }
}

// The velocity constraints of the roller: enforce_prescribed zeroes the normal (x) component on
// the walls and nothing else there, and the hour-glass correction of a checkerboard velocity
// (a pure hour-glass mode in both components) changes the tangential (y) velocity of the wall
// nodes but keeps their normal velocity zero.
TEST(RollerSide, AxisAlignedRollerKeepsNormalVelocityZeroThroughHourglassCorrection) {
  BoundaryConditions bc = all_sides(BoundaryType::free);
  bc[BoundarySide::rear] = BoundaryType::roller;
  bc[BoundarySide::front] = BoundaryType::roller;
  SoilModel soil(make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0), elastic(1e7, 0.3), weightless(),
                 bc);
  const StructuredMesh& mesh = soil.mesh();
  auto& v = soil.nodes();
  for (int j = 0; j <= mesh.jmax; ++j)
    for (int i = 0; i <= mesh.imax; ++i) {
      const double sign = (i + j) % 2 == 0 ? 1.0 : -1.0;
      v.vx[mesh.node(i, j)] = 0.1 * sign, v.vy[mesh.node(i, j)] = 0.2 * sign;
    }
  soil.enforce_prescribed(v.vx.data(), v.vy.data());
  const std::vector<double> vy_before = v.vy;
  for (int j = 0; j <= mesh.jmax; ++j)
    for (int i = 0; i <= mesh.imax; ++i) {
      const std::size_t n = mesh.node(i, j);
      const bool wall = i == 0 || i == mesh.imax;
      EXPECT_EQ(v.vx[n], wall ? 0.0 : ((i + j) % 2 == 0 ? 0.1 : -0.1));
      EXPECT_EQ(v.vy[n], (i + j) % 2 == 0 ? 0.2 : -0.2);
    }
  soil.apply_hourglass_correction(v.vx.data(), v.vy.data());
  for (int j = 0; j <= mesh.jmax; ++j)
    for (int i : {0, mesh.imax}) {
      const std::size_t n = mesh.node(i, j);
      EXPECT_EQ(v.vx[n], 0.0) << "wall node i=" << i << " j=" << j;
      EXPECT_NE(v.vy[n], vy_before[n]) << "wall node i=" << i << " j=" << j;
    }
}

}  // namespace
}  // namespace wheelsoil
