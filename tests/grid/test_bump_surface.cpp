// The bump surface of [domain.surface] type = "bump" (grid/boundary_curve.hpp, model.md 6.4): one
// 1 - cos bump of length L and height h (up positive) centred at x_c on a horizontal chord.
//  - The curve: its crest is h above the chord at x_c, it is the chord outside |x - x_c| < L/2,
//    and its derivative is that of its points (central differences of step 1e-5 of the
//    parameter: an error of order 1e-10 of the chord, asserted 1e-7).
//  - The mesh: the grid generator keeps the surface nodes on the curve, so each node's initial
//    elevation is the bump's at its x (to the round-off of the curve, 1e-12 m).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grid/boundary_curve.hpp"
#include "run/simulation.hpp"

namespace wheelsoil {
namespace {

constexpr double kLength = 1.5, kHeight = 0.02, kCentre = 2.0;

// y (down) of the bump surface at x.
double bump_y(double x) {
  const double u = (x - kCentre + 0.5 * kLength) / kLength;
  return u > 0.0 && u < 1.0 ? -0.5 * kHeight * (1.0 - std::cos(2.0 * std::numbers::pi * u)) : 0.0;
}

TEST(BumpSurface, CurveHasItsCrestItsFlanksAndItsDerivative) {
  const BoundaryCurve c = BoundaryCurve::bump({0.0, 0.0}, {4.0, 0.0}, kCentre, kLength, kHeight);
  EXPECT_NEAR(c.point(kCentre / 4.0).y, -kHeight, 1e-15);
  EXPECT_EQ(c.point(0.1).y, 0.0);
  EXPECT_EQ(c.point(0.9).y, 0.0);
  for (double t = 0.01; t < 1.0; t += 0.0123) {
    const Point2 p = c.point(t);
    EXPECT_NEAR(p.y, bump_y(p.x), 1e-15) << "t = " << t;
    const double h = 1e-5;
    const Point2 fd = (1.0 / (2.0 * h)) * (c.point(t + h) - c.point(t - h));
    const Point2 d = c.derivative(t);
    EXPECT_NEAR(d.x, fd.x, 1e-7 * 4.0);
    EXPECT_NEAR(d.y, fd.y, 1e-7 * 4.0);
  }
  EXPECT_THROW(BoundaryCurve::bump({0.0, 0.0}, {4.0, 0.0}, 5.0, kLength, kHeight), std::invalid_argument);
  EXPECT_THROW(BoundaryCurve::bump({0.0, 0.0}, {4.0, 0.0}, kCentre, 0.0, kHeight), std::invalid_argument);
}

TEST(BumpSurface, SurfaceNodesLieOnTheBump) {
  const Scenario s = parse_scenario(R"(
[domain]
length = 4.0
nodes_x = 81
[domain.surface]
type = "bump"
from = [0.0, 0.0]
to = [4.0, 0.0]
x = 2.0
length = 1.5
height = 0.02
[wheel]
enabled = false
)", "bump.toml");
  Simulation sim(s);
  const StructuredMesh& mesh = sim.soil().mesh();
  int on_the_bump = 0;
  for (int i = 0; i <= mesh.imax; ++i) {
    const std::size_t n = mesh.node(i, 0);
    EXPECT_NEAR(mesh.y[n], bump_y(mesh.x[n]), 1e-12) << "node " << i;
    on_the_bump += mesh.y[n] < -1e-6 ? 1 : 0;
  }
  EXPECT_GE(on_the_bump, 25);  // 1.5 m of 4 m at 81 nodes: 29 nodes inside
}

}  // namespace
}  // namespace wheelsoil
