// Geometry of the constant-strain quadrilateral and its control volumes (model.md 2.1-2.3).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "solver/element_geometry.hpp"
#include "test_helpers.hpp"

namespace wheelsoil {
namespace {

using testing::all_sides;
using testing::distort;
using testing::elastic;
using testing::weightless;

SoilModel distorted_block(double fraction = 0.3) {
  StructuredMesh mesh = distort(make_rectangular_mesh(2.0, 1.0, 9, 6, 0.0, 0.3), fraction);
  return SoilModel(std::move(mesh), elastic(1e7, 0.3), weightless(), all_sides(BoundaryType::free));
}

// (3.14)-(3.17): m1 + m3 = m2 + m4 = m_e / 2 is an algebraic identity of the CV partition; only
// round-off (1e-14 relative) separates the two sides.
TEST(ElementGeometry, OppositeCvMassPartsAreHalfTheElementMass) {
  SoilModel soil = distorted_block();
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    const double me = soil.settings().density * soil.initial_area()[e];
    EXPECT_NEAR(soil.cv_mass_part(e, 0) + soil.cv_mass_part(e, 2), 0.5 * me, 1e-13 * me);
    EXPECT_NEAR(soil.cv_mass_part(e, 1) + soil.cv_mass_part(e, 3), 0.5 * me, 1e-13 * me);
  }
}

// The CVs tile the domain, so their masses add up to rho times the domain area (exact up to
// round-off). The distorted mesh keeps the rectangle's outline, area 2 x 1 m^2.
TEST(ElementGeometry, CvMassesSumToDomainMass) {
  SoilModel soil = distorted_block();
  const auto& m = soil.nodes().mass;
  const double total = std::accumulate(m.begin(), m.end(), 0.0);
  const double expected = soil.settings().density * 2.0 * 1.0;
  EXPECT_NEAR(total, expected, 1e-12 * expected);
  for (double mk : m) EXPECT_GT(mk, 0.0);
}

// The contour-integral mean gradient (3.62)-(3.70) is exact for linear fields on any
// quadrilateral: imposing u = (a x + b y, c x + d y) gives the strain (a, d, (b + c)/2) in
// every element to round-off.
TEST(ElementGeometry, MeanGradientExactForLinearFieldOnDistortedMesh) {
  SoilModel soil = distorted_block();
  const double a = 1e-3, b = -2e-3, c = 4e-4, d = 3e-3;
  auto& nodes = soil.nodes();
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    nodes.ux[n] = a * soil.mesh().x[n] + b * soil.mesh().y[n];
    nodes.uy[n] = c * soil.mesh().x[n] + d * soil.mesh().y[n];
  }
  soil.evaluate_forces(0.0, 0.0);
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    EXPECT_NEAR(soil.exx()[e], a, 1e-15);
    EXPECT_NEAR(soil.eyy()[e], d, 1e-15);
    EXPECT_NEAR(soil.exy()[e], 0.5 * (b + c), 1e-15);
  }
}

// Patch test: a uniform strain imposed on a distorted mesh gives a uniform stress and zero net
// force at every interior node (the element forces (3.80)-(3.87) of a constant stress field
// cancel around each interior CV). The tolerance is round-off relative to the largest element
// force, sigma * h.
TEST(ElementGeometry, PatchTestUniformStrainGivesZeroInteriorForces) {
  SoilModel soil = distorted_block();
  auto& nodes = soil.nodes();
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    nodes.ux[n] = 1e-4 * soil.mesh().x[n] + 5e-5 * soil.mesh().y[n];
    nodes.uy[n] = -2e-4 * soil.mesh().y[n];
  }
  soil.evaluate_forces(0.0, 0.0);
  const double s0 = soil.sxx()[0];
  double scale = 0.0;
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    EXPECT_NEAR(soil.sxx()[e], s0, 1e-9 * std::abs(s0));
    EXPECT_NEAR(soil.syy()[e], soil.syy()[0], 1e-9 * std::abs(soil.syy()[0]));
    EXPECT_NEAR(soil.sxy()[e], soil.sxy()[0], 1e-9 * std::abs(soil.sxy()[0]));
    scale = std::max({scale, std::abs(soil.sxx()[e]), std::abs(soil.syy()[e])});
  }
  const auto& mesh = soil.mesh();
  const double h = 0.25;  // element size of the block
  for (int j = 1; j < mesh.jmax; ++j)
    for (int i = 1; i < mesh.imax; ++i) {
      const std::size_t n = mesh.node(i, j);
      EXPECT_NEAR(nodes.fx[n], 0.0, 1e-12 * scale * h);
      EXPECT_NEAR(nodes.fy[n], 0.0, 1e-12 * scale * h);
    }
}

// Each element's four nodal forces sum to zero (f3 = -f1, f4 = -f2: Newton's third law), so the
// sum of all internal forces vanishes for any stress field; checked on the total nodal force of
// a random displacement field with gravity and boundaries off.
TEST(ElementGeometry, ElementForcesSumToZero) {
  SoilModel soil = distorted_block();
  auto& nodes = soil.nodes();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (std::size_t n = 0; n < soil.node_count(); ++n) nodes.ux[n] = u(rng), nodes.uy[n] = u(rng);
  soil.evaluate_forces(0.0, 0.0);
  double sx = 0.0, sy = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    sx += nodes.fx[n], sy += nodes.fy[n];
    scale = std::max({scale, std::abs(nodes.fx[n]), std::abs(nodes.fy[n])});
  }
  EXPECT_NEAR(sx, 0.0, 1e-12 * scale * double(soil.node_count()));
  EXPECT_NEAR(sy, 0.0, 1e-12 * scale * double(soil.node_count()));
}

// A general convex quadrilateral (local nodes 1..4 clockwise on the screen with y down).
ElementGeometry general_quad() {
  return {{0.1, 1.3, 1.1, -0.2}, {-0.1, 0.2, 1.05, 0.9}};
}

// Both scalings of the mean gradient (dividing by 2A, multiplying by 1/(2A)) are exact for a
// linear field u = a x + b y on any quadrilateral (3.62)-(3.70); they differ by round-off only
// (1e-15 relative to the coefficients of the field).
TEST(ElementGeometry, MeanGradientOfLinearFieldBothScalings) {
  const ElementGeometry g = general_quad();
  const double a = 2.5, b = -0.75;
  double u[4];
  for (int k = 0; k < 4; ++k) u[k] = a * g.x[k] + b * g.y[k];
  ASSERT_GT(g.area(), 0.0);
  for (const MeanGradient& grad : {g.mean_gradient(), g.mean_gradient_dividing(g.area())}) {
    EXPECT_NEAR(grad.d_dx(u), a, 1e-14 * std::abs(a));
    EXPECT_NEAR(grad.d_dy(u), b, 1e-14 * std::abs(a));
  }
}

// The nodal forces (3.80)-(3.87) are f_k = -A sigma grad N_k (the one-point quadrature of the
// divergence of the stress); agreement to round-off relative to |sigma| times the element size.
TEST(ElementGeometry, NodalForcesAreMinusAreaStressDotMeanGradient) {
  const ElementGeometry g = general_quad();
  const double sxx = -3e4, syy = -5e4, sxy = 1.2e4;
  const double a = g.area();
  const MeanGradient n = g.mean_gradient_dividing(a);
  const ElementNodalForces f = g.nodal_forces(sxx, syy, sxy);
  const double tol = 1e-14 * 5e4 * 1.5;
  EXPECT_NEAR(f.f1x, -a * (sxx * n.x13 + sxy * n.y13), tol);
  EXPECT_NEAR(f.f1y, -a * (sxy * n.x13 + syy * n.y13), tol);
  EXPECT_NEAR(f.f2x, -a * (sxx * n.x24 + sxy * n.y24), tol);
  EXPECT_NEAR(f.f2y, -a * (sxy * n.x24 + syy * n.y24), tol);
}

// The characteristic length of the time step (model.md 2.6) is the shortest of the 4 sides and the
// 2 diagonals: for a flat kite the short diagonal 2-4, 0.6 m long, while every side is 2.02 m.
TEST(ElementGeometry, ShortestDistanceIncludesTheDiagonals) {
  const ElementGeometry kite{{0.0, 2.0, 4.0, 2.0}, {0.0, -0.3, 0.0, 0.3}};
  EXPECT_NEAR(kite.shortest_distance2(), 0.36, 1e-15);
}

// A rigid translation produces no strain (the gradient of a constant field is zero).
TEST(RigidBodyMotion, TranslationGivesZeroStrain) {
  SoilModel soil = distorted_block();
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    soil.nodes().ux[n] = 0.37, soil.nodes().uy[n] = -0.21;
  soil.evaluate_forces(0.0, 0.0);
  for (std::size_t e = 0; e < soil.element_count(); ++e) {
    EXPECT_NEAR(soil.exx()[e], 0.0, 1e-14);
    EXPECT_NEAR(soil.eyy()[e], 0.0, 1e-14);
    EXPECT_NEAR(soil.exy()[e], 0.0, 1e-14);
  }
}

}  // namespace
}  // namespace wheelsoil
