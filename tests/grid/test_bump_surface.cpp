// The bump surface of [domain.surface] type = "bump" (grid/boundary_curve.hpp, model.md 6.4): one
// 1 - cos bump of length L and height h (up positive) centred at x_c on a horizontal chord.
//  - The curve: its crest is h above the chord at x_c, it is the chord outside |x - x_c| < L/2,
//    and its derivative is that of its points (central differences of step 1e-5 of the
//    parameter: an error of order 1e-10 of the chord, asserted 1e-7).
//  - The mesh: the grid generator keeps the surface nodes on the curve, so each node's initial
//    elevation is the bump's at its x (to the round-off of the curve, 1e-12 m).
//  - A towed wheel over a 5 mm bump on a very stiff soil (E = 10 GPa: 21 um of static sinkage
//    under 11.8 kN): the wheel follows the surface, z(x) the bump's rise, so that
//      its centre rises by z: the sinkage changes with the load by at most 30 % of 21 um and the
//      contact's ringing moves the centre by its force amplitude over the contact stiffness,
//      ~5 um: 1.2 % of z where z > h/10, asserted 3 %;
//      the soil carries F = m (g + v^2 z'') + P. The curvature z'' steps at the bump's ends by
//      (h/2)(2 pi/L)^2, which rings the 1000 kg wheel on its contact (amplitude up to that step,
//      m v^2 (h/2)(2 pi/L)^2 = 2.8 kN, periods of 20 ms and less in the history); a mean over a
//      stretch of duration T keeps at most amplitude x period / (pi T) of it: 0.38 kN, 2.8 % of
//      the 13.6 kN of a flank (L/4 = 47 ms at 8 m/s). Asserted: the means over the rising flank,
//      the crest (L/2) and the falling flank within 5 %.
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

constexpr const char* kTowedOverABump = R"(
[domain]
length = 4.0
nodes_x = 81
[domain.surface]
type = "bump"
from = [0.0, 0.0]
to = [4.0, 0.0]
x = 2.2
length = 1.5
height = 0.005
[soil]
model = "elastic"
E = 1e10
[wheel]
motion = "towed"
speed = 8.0
angle = 0.0
mass = 1000.0
load = [0.0, 2000.0]
touchdown_x = 0.8
[solver]
end_time = 0.28
[output]
figures = false
vtk = false
)";

TEST(BumpSurface, ATowedWheelOnStiffSoilRidesTheBump) {
  constexpr double m = 1000.0, load = 2000.0, v = 8.0, centre = 2.2, height = 0.005;  // the scenario's
  const double w = 2.0 * std::numbers::pi / kLength;
  Simulation sim(parse_scenario(kTowedOverABump, "bump.toml"));
  const double g = sim.scenario().soil.gravity, width = sim.wheel()->width();
  // Means of the soil's vertical force and of m (g + v^2 z'') + P over the bump's three parts.
  double force[3] = {}, expected[3] = {};
  int rows[3] = {}, checked = 0;
  double y_flat = 0.0;
  int flat = 0;
  while (!sim.stop_reason()) {
    sim.step();
    const HistoryRecord h = sim.history_record();
    const double x = h.value("x_w"), y = h.value("y_w");
    const double u = (x - centre + 0.5 * kLength) / kLength;
    if (x > 1.0 && x < 1.4) y_flat += y, ++flat;
    if (!(u > 0.0 && u < 1.0)) continue;
    const double rise = 0.5 * height * (1.0 - std::cos(2.0 * std::numbers::pi * u));
    if (rise > 0.1 * height && flat > 0) {
      EXPECT_NEAR(y_flat / flat - y, rise, 0.03 * rise) << "x = " << x;
      ++checked;
    }
    const double curvature = 0.5 * height * w * w * std::cos(2.0 * std::numbers::pi * u);
    const int part = u < 0.25 ? 0 : u < 0.75 ? 1 : 2;
    force[part] += h.value("vertical_force") * width;
    expected[part] += m * (g + v * v * curvature) + load;
    ++rows[part];
  }
  EXPECT_GT(checked, 1000);
  for (int part = 0; part < 3; ++part) {
    ASSERT_GT(rows[part], 1000) << "part " << part;
    EXPECT_NEAR(force[part] / expected[part], 1.0, 0.05) << "part " << part;
  }
  // The crest unloads the wheel and the flanks load it: the signal is there, not only its mean.
  EXPECT_LT(force[1] / rows[1], 0.9 * (m * g + load));
  EXPECT_GT(force[0] / rows[0], 1.1 * (m * g + load));
}

}  // namespace
}  // namespace wheelsoil
