// The vector kernels of the soil step (solver/element_kernels.*, solver/node_kernels.*) compute
// the scalar formulas of model.md 2.3 operation for operation: the nodal force of every interior
// node equals, bit for bit, the gather of the element nodal forces (3.80)-(3.87) of its four
// elements in the fixed order, evaluated here with ElementGeometry from the model's current
// stress and geometry, plus gravity and the residual force; its acceleration is F (1/m). The
// tolerance is zero: the kernels promise the same operations, not merely close results (that is
// what keeps runs bit-identical across the AVX-512, AVX2 and portable clones and across thread counts).
// The same holds for Last and Harkness's velocity correction at every node, interior (vector
// kernel) and on the sides (scalar code), against its formula evaluated here, and for the
// central difference's evaluation, which makes the interior accelerations in the gather: the
// same accelerations and kicked velocities as an evaluation of the drifted state, bit for bit,
// and the same energies within the round-off of their other association (bound derived there).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "material/standard_linear_solid.hpp"
#include "solver/dof_updates.hpp"
#include "solver/element_geometry.hpp"
#include "solver/soil_model.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

// A distorted grid of soil A (70 x 30 elements unless told) with a smooth displacement and
// velocity field, its forces evaluated once after a first evaluation of the undeformed state (so
// that the updated-Lagrangian increments are the field itself).
SoilModel deformed_soil(Kinematics kinematics, int elements_x = 70, int elements_y = 30,
                        HourglassControl hourglass = HourglassControl::none) {
  SoilSettings settings;
  settings.kinematics = kinematics;
  settings.hourglass = hourglass;
  StructuredMesh mesh =
      testing::distort(make_rectangular_mesh(0.05 * elements_x, 0.05 * elements_y, elements_x + 1,
                                             elements_y + 1, 0.0, 0.0),
                       0.2);
  SoilModel soil(std::move(mesh),
                 std::make_unique<StandardLinearSolid>(StandardLinearSolidParameters{}), settings,
                 BoundaryConditions{});
  soil.evaluate_forces(0.0, 0.0);
  NodalState& s = soil.nodes();
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    const double x = soil.mesh().x[n], y = soil.mesh().y[n];
    s.ux[n] = 1e-4 * std::sin(2.0 * x + y), s.uy[n] = 2e-4 * std::cos(x - 3.0 * y);
    s.vx[n] = 0.1 * std::cos(x), s.vy[n] = 0.1 * std::sin(y);
  }
  soil.evaluate_forces(1e-5, 1e-5);
  return soil;
}

// The element nodal forces of element e on its current geometry, from the model's stress.
ElementNodalForces element_forces(const SoilModel& soil, std::size_t e) {
  const auto nd = soil.mesh().element_nodes(e);
  ElementGeometry g;
  for (int q = 0; q < 4; ++q)
    g.x[q] = soil.x(nd[std::size_t(q)]), g.y[q] = soil.y(nd[std::size_t(q)]);
  return g.nodal_forces(soil.sxx()[e], soil.syy()[e], soil.sxy()[e]);
}

// The gather of the element nodal forces of interior node (i, j) in the fixed order: the node as
// local node 1 of element (i, j), 2 of (i - 1, j), 3 of (i - 1, j - 1) (f3 = -f1), 4 of
// (i, j - 1) (f4 = -f2).
std::pair<double, double> gathered_element_forces(const SoilModel& soil, int i, int j) {
  const StructuredMesh& mesh = soil.mesh();
  const ElementNodalForces a = element_forces(soil, mesh.element(i, j));
  const ElementNodalForces b = element_forces(soil, mesh.element(i - 1, j));
  const ElementNodalForces c = element_forces(soil, mesh.element(i - 1, j - 1));
  const ElementNodalForces d = element_forces(soil, mesh.element(i, j - 1));
  double fx = 0.0, fy = 0.0;
  fx += a.f1x, fy += a.f1y;
  fx += b.f2x, fy += b.f2y;
  fx -= c.f1x, fy -= c.f1y;
  fx -= d.f2x, fy -= d.f2y;
  return {fx, fy};
}

void expect_interior_forces_are_the_scalar_gather(const SoilModel& soil) {
  const StructuredMesh& mesh = soil.mesh();
  const double g = soil.settings().gravity;
  int checked = 0;
  for (int j = 1; j < mesh.jmax; ++j) {
    for (int i = 1; i < mesh.imax; ++i) {
      const std::size_t n = mesh.node(i, j);
      auto [fx, fy] = gathered_element_forces(soil, i, j);
      const double m = soil.nodes().mass[n];
      fx += soil.residual_force_x()[n] - 0.0 * m * soil.nodes().vx[n];
      fy += m * g + soil.residual_force_y()[n] - 0.0 * m * soil.nodes().vy[n];
      ASSERT_EQ(soil.nodes().fx[n], fx) << "node (" << i << ", " << j << ")";
      ASSERT_EQ(soil.nodes().fy[n], fy) << "node (" << i << ", " << j << ")";
      ++checked;
    }
  }
  EXPECT_EQ(checked, (mesh.imax - 1) * (mesh.jmax - 1));
}

TEST(VectorKernels, InteriorNodalForcesAreTheScalarGatherSmallStrain) {
  expect_interior_forces_are_the_scalar_gather(deformed_soil(Kinematics::small_strain));
}

TEST(VectorKernels, InteriorNodalForcesAreTheScalarGatherUpdatedLagrangian) {
  expect_interior_forces_are_the_scalar_gather(deformed_soil(Kinematics::updated_lagrangian));
}

TEST(VectorKernels, InteriorNodalForcesAreTheScalarGatherOnTwoThreads) {
  // 100 x 50 elements, above the soil's parallel threshold: each thread gathers the nodes inside
  // its band of rows in the element pass, and the node pass those between the bands, from the
  // whole-mesh arrays; both must be the scalar gather.
  const int previous = omp_get_max_threads();
  omp_set_num_threads(2);
  const SoilModel soil = deformed_soil(Kinematics::updated_lagrangian, 100, 50);
  omp_set_num_threads(previous);
  expect_interior_forces_are_the_scalar_gather(soil);
}

TEST(VectorKernels, InteriorAccelerationsAreForceOverMass) {
  SoilModel soil = deformed_soil(Kinematics::updated_lagrangian);
  const std::vector<double> v_before(soil.node_count(), 0.01);
  soil.accelerations_from_forces(2e-5, v_before.data(), v_before.data());
  const StructuredMesh& mesh = soil.mesh();
  for (int j = 1; j < mesh.jmax; ++j) {
    for (int i = 1; i < mesh.imax; ++i) {
      const std::size_t n = mesh.node(i, j);
      const double inv_m = 1.0 / soil.nodes().mass[n];
      ASSERT_EQ(soil.nodes().ax[n], soil.nodes().fx[n] * inv_m)
          << "node (" << i << ", " << j << ")";
      ASSERT_EQ(soil.nodes().ay[n], soil.nodes().fy[n] * inv_m)
          << "node (" << i << ", " << j << ")";
    }
  }
}

// Last and Harkness's correction (model.md 2.7.1) of every node, interior (vector kernel) and on
// the sides (scalar code): v += -(kappa / 4m) sum_e (+-) m_k,e h_e, the elements in the fixed
// order (i, j), (i - 1, j), (i - 1, j - 1), (i, j - 1) with signs G_k = +1, -1, +1, -1, and the
// amplitude h = sum G v - (sum G x) dv/dx - (sum G y) dv/dy on the current geometry.
void expect_last_harkness_correction_is_the_formula(SoilModel& soil) {
  const StructuredMesh& mesh = soil.mesh();
  std::vector<double> vx(soil.node_count()), vy(soil.node_count());
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    vx[n] = 0.1 * std::sin(3.0 * soil.mesh().x[n]), vy[n] = 0.05 * std::cos(5.0 * soil.mesh().y[n]);
  const std::vector<double> vx0 = vx, vy0 = vy;
  soil.apply_hourglass_correction(vx.data(), vy.data());
  auto amplitude = [&](std::size_t e, const std::vector<double>& v) {
    const auto nd = mesh.element_nodes(e);
    ElementGeometry g;
    double u[4];
    for (int q = 0; q < 4; ++q) {
      const std::size_t n = nd[std::size_t(q)];
      g.x[q] = mesh.x[n] + soil.nodes().ux[n], g.y[q] = mesh.y[n] + soil.nodes().uy[n];
      u[q] = v[n];
    }
    const MeanGradient grad = g.mean_gradient();
    const double gam_x = g.x[0] - g.x[1] + g.x[2] - g.x[3],
                 gam_y = g.y[0] - g.y[1] + g.y[2] - g.y[3];
    return (u[0] - u[1] + u[2] - u[3]) - gam_x * grad.d_dx(u) - gam_y * grad.d_dy(u);
  };
  const double kappa = soil.settings().hourglass_strength;
  ASSERT_GT(kappa, 0.0);
  for (int j = 0; j <= mesh.jmax; ++j) {
    for (int i = 0; i <= mesh.imax; ++i) {
      const std::size_t n = mesh.node(i, j);
      double sx = 0.0, sy = 0.0;
      auto add = [&](bool present, int ei, int ej, int k, double sign) {
        if (!present) return;
        const std::size_t e = mesh.element(ei, ej);
        const double mk = soil.cv_mass_part(e, k);
        sx += sign * (mk * amplitude(e, vx0)), sy += sign * (mk * amplitude(e, vy0));
      };
      add(i < mesh.imax && j < mesh.jmax, i, j, 0, +1.0);
      add(i > 0 && j < mesh.jmax, i - 1, j, 1, -1.0);
      add(i > 0 && j > 0, i - 1, j - 1, 2, +1.0);
      add(i < mesh.imax && j > 0, i, j - 1, 3, -1.0);
      const double scale = -0.25 * kappa / soil.nodes().mass[n];
      const double ex = soil.nodes().fixed_x[n] ? vx0[n] : vx0[n] + scale * sx;
      const double ey = soil.nodes().fixed_y[n] ? vy0[n] : vy0[n] + scale * sy;
      ASSERT_EQ(vx[n], ex) << "node (" << i << ", " << j << ")";
      ASSERT_EQ(vy[n], ey) << "node (" << i << ", " << j << ")";
    }
  }
}

TEST(VectorKernels, LastHarknessCorrectionIsTheFormulaAtEveryNode) {
  SoilModel soil = deformed_soil(Kinematics::small_strain, 70, 30, HourglassControl::last_harkness);
  expect_last_harkness_correction_is_the_formula(soil);
}

TEST(VectorKernels, LastHarknessCorrectionIsTheFormulaOnTwoThreads) {
  // 100 x 50 elements: above the parallel threshold, the rows of nodes shared by the threads.
  struct TwoThreads {
    int previous = omp_get_max_threads();
    TwoThreads() { omp_set_num_threads(2); }
    ~TwoThreads() { omp_set_num_threads(previous); }
  } two_threads;
  SoilModel soil =
      deformed_soil(Kinematics::small_strain, 100, 50, HourglassControl::last_harkness);
  expect_last_harkness_correction_is_the_formula(soil);
}

// The central difference's evaluation (a drift, an undamped soil) against the same step made
// apart: the drift of every node, an evaluation without drift (which stores the forces), then
// the accelerations and the kick.
void expect_central_difference_evaluation_is_the_separate_one(HourglassControl hourglass) {
  SoilModel fused = deformed_soil(Kinematics::updated_lagrangian, 70, 30, hourglass);
  SoilModel apart = deformed_soil(Kinematics::updated_lagrangian, 70, 30, hourglass);
  const StructuredMesh& mesh = fused.mesh();
  const std::size_t nn = fused.node_count();
  // Two interior nodes with a prescribed component: the kernels' other path.
  for (SoilModel* s : {&fused, &apart})
    s->nodes().fixed_y[mesh.node(20, 10)] = 1, s->nodes().fixed_x[mesh.node(50, 20)] = 1;
  std::vector<double> hx(nn), hy(nn);  // v^{n+1/2}
  for (std::size_t n = 0; n < nn; ++n)
    hx[n] = 0.2 * std::sin(4.0 * mesh.y[n]), hy[n] = -0.1 * std::cos(3.0 * mesh.x[n]);
  std::vector<double> fused_x = hx, fused_y = hy, apart_x = hx, apart_y = hy;
  const double dt = 1e-5, kick = 1.1e-5;
  const SoilDrift drift{.v_half_x = fused_x.data(), .v_half_y = fused_y.data(), .dt = dt};
  fused.evaluate_forces(2e-5, dt, &drift);
  fused.accelerations_from_forces(kick, fused_x.data(), fused_y.data(), fused_x.data(),
                                  fused_y.data());
  NodalState& s = apart.nodes();
  drift_and_extrapolate(s.ux.data(), s.vx.data(), apart_x.data(), s.ax.data(), dt, nn);
  drift_and_extrapolate(s.uy.data(), s.vy.data(), apart_y.data(), s.ay.data(), dt, nn);
  apart.evaluate_forces(2e-5, dt);
  apart.accelerations_from_forces(kick, apart_x.data(), apart_y.data(), apart_x.data(),
                                  apart_y.data());
  for (std::size_t n = 0; n < nn; ++n) {
    ASSERT_EQ(fused.nodes().ux[n], s.ux[n]) << n;
    ASSERT_EQ(fused.nodes().ax[n], s.ax[n]) << n;
    ASSERT_EQ(fused.nodes().ay[n], s.ay[n]) << n;
    ASSERT_EQ(fused_x[n], apart_x[n]) << n;
    ASSERT_EQ(fused_y[n], apart_y[n]) << n;
  }
  EXPECT_EQ(s.ay[mesh.node(20, 10)], 0.0);
  EXPECT_EQ(s.ax[mesh.node(50, 20)], 0.0);
  // The energies of the step (booked by this accelerations_from_forces alone: the two
  // evaluations of deformed_soil booked none). The interior nodes' work is formed as
  // (sum F.v_b + (kick/2) sum F.a) kick instead of sum F.(v_b + (kick/2) a) kick, and the
  // kinetic energy from v_b + kick a instead of (v_b + (kick/2) a) + (kick/2) a: each node's term
  // differs by a few roundings of its magnitude |F| (|v_b| + kick |a|) kick (or m |v|^2), and
  // the sums over a row (N terms in four lanes) by N/4 + 2 roundings of the sum of magnitudes.
  // Bound: (N/4 + 8) eps times the sum of the terms' magnitudes, with the internal forces of the
  // gather of four elements, the constant forces m g + f_res, and the hour-glass forces as what
  // remains of the stored total force (a magnitude, not the exact bits).
  const double g = apart.settings().gravity;
  double internal = 0.0, constant = 0.0, glass = 0.0, kinetic = 0.0;
  for (int j = 1; j < mesh.jmax; ++j) {
    for (int i = 1; i < mesh.imax; ++i) {
      const std::size_t n = mesh.node(i, j);
      const auto [fix, fiy] = gathered_element_forces(apart, i, j);
      const double m = s.mass[n];
      const double fcx = apart.residual_force_x()[n], fcy = m * g + apart.residual_force_y()[n];
      const double v = std::hypot(hx[n], hy[n]) + kick * std::hypot(s.ax[n], s.ay[n]);
      internal += std::hypot(fix, fiy) * v * kick;
      constant += std::hypot(fcx, fcy) * v * kick;
      glass += std::hypot(s.fx[n] - fix - fcx, s.fy[n] - fiy - fcy) * v * kick;
      kinetic += 0.5 * m * v * v;
    }
  }
  const double roundings = double(mesh.imax) / 4.0 + 8.0;
  const double eps = std::numeric_limits<double>::epsilon();
  const SoilEnergies& e = fused.energies();
  const SoilEnergies& r = apart.energies();
  EXPECT_NE(r.internal_work, 0.0);
  EXPECT_NEAR(e.internal_work, r.internal_work, roundings * eps * internal);
  EXPECT_NEAR(e.constant_force_work, r.constant_force_work, roundings * eps * constant);
  EXPECT_NEAR(e.hourglass, r.hourglass, roundings * eps * glass + 1e-300);
  EXPECT_NEAR(fused.kinetic_energy_after_update(), apart.kinetic_energy_after_update(),
              roundings * eps * kinetic);
  if (hourglass == HourglassControl::flanagan_belytschko) {
    EXPECT_NE(r.hourglass, 0.0);
  }
}

TEST(VectorKernels, CentralDifferenceEvaluationIsTheSeparateOne) {
  expect_central_difference_evaluation_is_the_separate_one(HourglassControl::none);
}

TEST(VectorKernels, CentralDifferenceEvaluationIsTheSeparateOneWithHourglassForces) {
  expect_central_difference_evaluation_is_the_separate_one(HourglassControl::flanagan_belytschko);
}

TEST(VectorKernels, AccelerationsAfterADriftTakeItsHalfStepVelocities) {
  // The interior work coefficients of a drifted evaluation were made with the drift's half-step
  // velocities: other velocities before the update are refused, not booked with the wrong work.
  SoilModel soil = deformed_soil(Kinematics::updated_lagrangian);
  std::vector<double> hx(soil.node_count(), 0.01), hy(soil.node_count(), -0.01);
  const SoilDrift drift{.v_half_x = hx.data(), .v_half_y = hy.data(), .dt = 1e-5};
  soil.evaluate_forces(2e-5, 1e-5, &drift);
  const std::vector<double> other(soil.node_count(), 0.01);
  EXPECT_THROW(soil.accelerations_from_forces(1e-5, other.data(), other.data()), std::logic_error);
  EXPECT_NO_THROW(soil.accelerations_from_forces(1e-5, hx.data(), hy.data()));
}

}  // namespace
}  // namespace wheelsoil
