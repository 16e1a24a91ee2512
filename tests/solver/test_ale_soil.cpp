// The ALE soil (model.md 2.10): the remap of a SoilModel onto a moved mesh (SoilModel::remap_to)
// and the mesh motion (solver/ale_mesh_motion.hpp), without the rest of a run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "material/elastic_perfectly_plastic.hpp"
#include "material/yield_surface_keys.hpp"
#include "material/mohr_coulomb_return.hpp"
#include "solver/ale_mesh_motion.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_system.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

std::vector<double> node_x(const SoilModel& s) {
  std::vector<double> x(s.node_count());
  for (std::size_t n = 0; n < x.size(); ++n) x[n] = s.x(n);
  return x;
}
std::vector<double> node_y(const SoilModel& s) {
  std::vector<double> y(s.node_count());
  for (std::size_t n = 0; n < y.size(); ++n) y[n] = s.y(n);
  return y;
}

// Geostatic rest (model.md 2.4, 3.18) on a perturbed grid, with the smoother relaxing the
// interior every 5 steps: the residual force changes with the mesh by what the move changes of
// F_int(sigma_0) + m g, and the stress and the initial stress are remapped alike, so the forces
// still cancel to round-off. Without that update the residual force of the old mesh leaves an
// imbalance of the order of the grid's own (|r| / (m g) = 0.1-1 on a perturbed grid) and the soil
// moves at g dt per step at once. Tolerance: the Lagrangian rest of Geostatic.* (1e-8 m/s).
TEST(AleSoil, GeostaticRestHoldsWhileTheMeshRelaxes) {
  SoilSettings settings;  // soil A, gravity, geostatic stress, residual force
  settings.kinematics = Kinematics::updated_lagrangian;
  settings.mesh_motion = MeshMotion::ale;
  const StructuredMesh mesh = testing::distort(make_rectangular_mesh(3.658, 1.219, 21, 9, 0.0, 0.3), 0.25);
  SoilModel soil(mesh, std::make_unique<StandardLinearSolid>(StandardLinearSolidParameters{}), settings,
                 BoundaryConditions{});
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{});
  integ->initialize(system, 0.0);
  const std::vector<double*> v = integ->carried_velocities();
  AleMeshMotion motion(mesh, AleSettings{});
  const std::vector<SurfaceNodeRule> free(std::size_t(mesh.imax + 1));
  const std::vector<double> x0 = node_x(soil), y0 = node_y(soil);
  for (int s = 1; s <= 2000; ++s) {
    integ->step(system);
    if (s % 5 == 0) {
      std::vector<double> x = node_x(soil), y = node_y(soil);
      motion.relocate(free, x, y);
      soil.remap_to(x.data(), y.data(), v[0], v[1]);
    }
  }
  double moved = 0.0, vmax = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    moved = std::max(moved, std::hypot(soil.x(n) - x0[n], soil.y(n) - y0[n]));
    vmax = std::max(vmax, std::hypot(soil.nodes().vx[n], soil.nodes().vy[n]));
  }
  std::printf("  %llu remaps: interior nodes moved up to %.3g m, max |v| = %.3g m/s\n",
              (unsigned long long)soil.remaps(), moved, vmax);
  EXPECT_GT(moved, 0.01);  // the smoother did move the perturbed grid (spacing 0.17 m)
  EXPECT_LT(vmax, 1e-8);
  EXPECT_NEAR(soil.energies().remap, 0.0, 1e-9);
}

// A compression step down a laterally confined column (as CompressionWave.*), 160 elements deep,
// with the interior nodes shuffled by up to 0.3 h and remapped every 5 steps, against the same
// column without the shuffle. The remap's averaging smears the front a little more than the
// dispersive chain does by itself; what must hold is that the wave arrives at the same time and
// carries the same particle velocity, within 2 % of the theory's x / c_d and p / (rho c_d).
struct Wave {
  double arrival, plateau;
};
Wave confined_wave(bool shuffled) {
  const int deep = 160;
  const double depth = 10.0, probe_depth = 5.0, pressure = 1e3, h = depth / deep, rho = 2000.0;
  const BoundaryConditions bc = testing::confined_column(pressure);
  SoilSettings settings = testing::weightless(rho);
  settings.kinematics = Kinematics::updated_lagrangian;
  settings.mesh_motion = MeshMotion::ale;
  SoilModel soil(make_rectangular_mesh(2.0 * h, depth, 3, deep + 1, 0.0, 0.0), testing::elastic(1e7, 0.3), settings, bc);
  const double cd = soil.dilatational_wave_speed(), t_arrival = probe_depth / cd;
  const double v_plateau = pressure / (rho * cd);
  const std::size_t probe = soil.mesh().node(1, int(std::lround(probe_depth / h)));
  SoilSystem system(soil);
  auto integ = make_integrator(IntegratorKind::central_difference, TimeStepControl{0.5, std::nullopt});
  integ->initialize(system, 0.0);
  const std::vector<double*> v = integ->carried_velocities();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3 * h, 0.3 * h);
  std::vector<double> ox(soil.node_count(), 0.0), oy(soil.node_count(), 0.0);
  double t_prev = 0.0, v_prev = 0.0, t_a = -1.0, sum = 0.0, time = 0.0;
  for (int s = 1; integ->time() < 1.95 * t_arrival; ++s) {
    integ->step(system);
    if (shuffled && s % 5 == 0) {
      std::vector<double> x = node_x(soil), y = node_y(soil);
      for (int j = 1; j < soil.mesh().jmax; ++j) {
        const std::size_t n = soil.mesh().node(1, j);
        const double nx = u(rng), ny = u(rng);
        x[n] += nx - ox[n], y[n] += ny - oy[n], ox[n] = nx, oy[n] = ny;
      }
      soil.remap_to(x.data(), y.data(), v[0], v[1]);
    }
    const double t = integ->time(), vy = soil.nodes().vy[probe];
    if (t_a < 0.0 && vy >= 0.5 * v_plateau) t_a = t_prev + (0.5 * v_plateau - v_prev) / (vy - v_prev) * (t - t_prev);
    if (t > 1.2 * t_arrival) {
      const double phase = (0.5 * (t + t_prev) / t_arrival - 1.2) / 0.75;
      const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * phase);
      sum += w * 0.5 * (vy + v_prev) * (t - t_prev), time += w * (t - t_prev);
    }
    t_prev = t, v_prev = vy;
  }
  return {t_a / t_arrival, sum / time / v_plateau};
}

TEST(AleSoil, AWaveThroughAShuffledColumnKeepsItsArrivalAndAmplitude) {
  const Wave lagrangian = confined_wave(false), ale = confined_wave(true);
  std::printf("  arrival / (x/c_d): %.4f Lagrangian, %.4f shuffled; plateau / (p/rho c_d): %.4f, %.4f\n",
              lagrangian.arrival, ale.arrival, lagrangian.plateau, ale.plateau);
  EXPECT_NEAR(ale.arrival, lagrangian.arrival, 0.02);
  EXPECT_NEAR(ale.plateau, lagrangian.plateau, 0.02);
  EXPECT_NEAR(ale.plateau, 1.0, 0.02);
}

// A field on the yield surface of a Mohr-Coulomb soil (Tresca, c = 30 kPa): pure shear of the
// cohesion's size on varying mean stresses. The remap's linear reconstruction extrapolates, which
// can leave a convex surface; after the remap every stress is on or inside it (the model's own
// return finds nothing more to move) and what was returned is counted.
TEST(AleSoil, StressesOnTheYieldSurfaceEndOnOrInsideIt) {
  SoilSettings settings = testing::weightless(1800.0);
  settings.kinematics = Kinematics::updated_lagrangian;
  const MohrCoulombSurface surface{30e3, 0.0, 0.0};
  const StructuredMesh mesh = make_rectangular_mesh(1.0, 1.0, 13, 13, 0.0, 0.0);
  const IsotropicModuli moduli = isotropic_moduli(2e7, 0.3);
  SoilModel soil(mesh,
                 std::make_unique<ElasticPerfectlyPlastic<MohrCoulombReturn>>("mohr-coulomb", 2e7, 0.3, moduli,
                                                                              MohrCoulombReturn(surface, moduli)),
                 settings, testing::all_sides(BoundaryType::fixed));
  ElementFields f = soil.fields();
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    const double x = soil.current_geometry(e).x[0], y = soil.current_geometry(e).y[0];
    const double p = -50e3 - 80e3 * x * y, angle = 3.0 * x + 2.0 * y;  // mean stress, shear direction
    f.sxx[e] = p + 30e3 * std::cos(angle), f.syy[e] = p - 30e3 * std::cos(angle), f.sxy[e] = 30e3 * std::sin(angle);
    f.szz[e] = p;
  }
  ASSERT_EQ(soil.constitutive_model().return_to_yield_surface(f, 0, soil.element_count()), 0u);
  std::vector<double> x = node_x(soil), y = node_y(soil), vx(soil.node_count(), 0.0), vy(soil.node_count(), 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int j = 1; j < mesh.jmax; ++j)
    for (int i = 1; i < mesh.imax; ++i) x[mesh.node(i, j)] += u(rng), y[mesh.node(i, j)] += u(rng);
  const SoilModel::RemapOutcome out = soil.remap_to(x.data(), y.data(), vx.data(), vy.data());
  std::printf("  %zu of %zu elements returned to the surface after the remap, %.3g J/m removed\n",
              out.returned_to_yield, soil.element_count(), out.energy_removed);
  EXPECT_GT(out.returned_to_yield, 0u);
  EXPECT_EQ(soil.constitutive_model().return_to_yield_surface(f, 0, soil.element_count()), 0u);
}

// The surface's relocation along its neighbours' chords keeps the area under the surface polygon:
// a sinusoidal surface whose nodes start unevenly spaced along it, relocated 1000 times, keeps
// the enclosed area to round-off (1e-12 of it: 1000 sequences of sums of O(100) terms).
TEST(AleSoil, ASinusoidalSurfaceKeepsItsAreaOverAThousandRelocations) {
  StructuredMesh mesh = make_rectangular_mesh(2.0, 1.0, 41, 6, 0.0, 0.0);
  AleSettings settings;
  AleMeshMotion motion(mesh, settings);
  std::vector<double> x = mesh.x, y = mesh.y;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 1; i < mesh.imax; ++i) x[std::size_t(i)] += 0.05 * u(rng);
  for (int i = 0; i <= mesh.imax; ++i) y[std::size_t(i)] = -0.1 * std::sin(2.0 * std::numbers::pi * x[std::size_t(i)]);
  auto area = [&] {  // under the surface, down to y = 1 (shoelace of the surface polygon closed below)
    double a = 0.0;
    for (int i = 0; i < mesh.imax; ++i) {
      const std::size_t p = std::size_t(i), q = p + 1;
      a += (x[q] - x[p]) * (1.0 - 0.5 * (y[p] + y[q]));
    }
    return a;
  };
  const double a0 = area();
  double spread0 = 0.0;
  for (int i = 0; i < mesh.imax; ++i) spread0 = std::max(spread0, std::abs(x[std::size_t(i) + 1] - x[std::size_t(i)] - 0.05));
  const std::vector<SurfaceNodeRule> free(std::size_t(mesh.imax + 1));
  for (int k = 0; k < 1000; ++k) motion.relocate(free, x, y);
  double spread = 0.0;
  for (int i = 0; i < mesh.imax; ++i) spread = std::max(spread, std::abs(x[std::size_t(i) + 1] - x[std::size_t(i)] - 0.05));
  std::printf("  area %.15g -> %.15g; largest deviation of the x spacing %.3g -> %.3g m\n", a0, area(), spread0, spread);
  EXPECT_NEAR(area(), a0, 1e-12 * a0);
  EXPECT_LT(spread, 0.5 * spread0);  // the relocation did even the spacing out
}

}  // namespace
}  // namespace wheelsoil
