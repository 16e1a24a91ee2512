// A simulation on a body-fitted grid of an uneven soil surface (model.md 6.4): the
// sinusoidal surface y = R (1 - cos(2 pi n x / L)) of the thesis's grid tests meshes, runs, and
// an undisturbed domain under gravity with the residual force stays at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run/simulation.hpp"

namespace wheelsoil {
namespace {

constexpr const char* kSinusoidScenario = R"(
[domain]
length = 10.0
depth = 4.0
nodes_x = 31
nodes_y = 11
packing_y = 0.4
[domain.surface]
type = "sinusoid"
from = [0.0, 0.0]
to = [10.0, 0.0]
amplitude = 0.3
waves = 2
[boundaries]
firm_base_depth = 6.0   # below the 4 m bottom (the default stratum, 3 m down, is not)
[wheel]
enabled = false
)";

// The largest nodal speed after `steps` steps, m/s.
double largest_speed_after(Simulation& sim, int steps) {
  for (int step = 0; step < steps; ++step) sim.integrator().step(sim.system());
  const NodalState& s = sim.soil().nodes();
  double vmax = 0.0;
  for (std::size_t n = 0; n < sim.soil().node_count(); ++n) vmax = std::max({vmax, std::abs(s.vx[n]), std::abs(s.vy[n])});
  return vmax;
}

// The residual force (3.18) cancels the discrete imbalance of the piecewise-constant geostatic
// stress exactly, so the domain must stay at rest to round-off: forces of order rho g h^2 ~ 1e4 N/m
// times 1e-16 give accelerations ~1e-12 m/s^2; after 10 000 steps of ~1e-3 s the velocity stays
// many orders below a bound of 1e-8 m/s.
TEST(UnevenSurface, SinusoidalSurfaceUnderGravityStaysAtRest) {
  Simulation sim(parse_scenario(kSinusoidScenario, "sinusoid.toml"));
  const StructuredMesh& mesh = sim.soil().mesh();
  // The surface follows the curve: the middle surface node of the first wave is at its trough.
  const double x_mid = mesh.x[mesh.node(mesh.imax / 4, 0)];
  const double expected = 0.3 * (1.0 - std::cos(2.0 * M_PI * 2.0 * x_mid / 10.0));
  EXPECT_NEAR(mesh.y[mesh.node(mesh.imax / 4, 0)], expected, 1e-9);
  EXPECT_LT(largest_speed_after(sim, 10000), 1e-8);
}

// A rough strip (ISO 8608 class D, slopes up to a few per cent on 10 m) under gravity: the residual
// force cancels the geostatic imbalance of its uneven surface as of the sinusoid's, to the same
// round-off bound.
TEST(UnevenSurface, RoughStripUnderGravityStaysAtRest) {
  Simulation sim(parse_scenario(R"(
[domain]
length = 10.0
depth = 4.0
nodes_x = 101
nodes_y = 11
packing_y = 0.4
[domain.surface]
type = "iso8608"
from = [0.0, 0.0]
to = [10.0, 0.0]
class = "D"
seed = 5
[boundaries]
firm_base_depth = 6.0
[wheel]
enabled = false
)", "rough.toml"));
  const StructuredMesh& mesh = sim.soil().mesh();
  double lowest = 0.0, highest = 0.0;
  for (int i = 0; i <= mesh.imax; ++i)
    lowest = std::max(lowest, mesh.y[mesh.node(i, 0)]), highest = std::min(highest, mesh.y[mesh.node(i, 0)]);
  EXPECT_GT(lowest - highest, 0.005);  // a rough surface: class D has centimetres over 10 m
  EXPECT_LT(largest_speed_after(sim, 10000), 1e-8);
}

}  // namespace
}  // namespace wheelsoil
