#pragma once
// Small builders shared by the physics tests.
#include <cmath>
#include <memory>
#include <random>

#include "material/linear_elastic.hpp"
#include "material/standard_linear_solid.hpp"
#include "mesh/structured_mesh.hpp"
#include "solver/soil_model.hpp"

namespace wheelsoil::testing {

// Moves every interior node by a random offset of at most `fraction` of the smallest spacing
// (deterministic seed), so that elements are general convex quadrilaterals.
inline StructuredMesh distort(StructuredMesh mesh, double fraction, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double hx = (mesh.x[mesh.node(1, 0)] - mesh.x[mesh.node(0, 0)]);
  const double hy = (mesh.y[mesh.node(0, 1)] - mesh.y[mesh.node(0, 0)]);
  const double h = std::min(std::abs(hx), std::abs(hy));
  for (int j = 1; j < mesh.jmax; ++j)
    for (int i = 1; i < mesh.imax; ++i) {
      mesh.x[mesh.node(i, j)] += fraction * h * u(rng);
      mesh.y[mesh.node(i, j)] += fraction * h * u(rng);
    }
  return mesh;
}

inline std::unique_ptr<ConstitutiveModel> elastic(double e, double nu) {
  return std::make_unique<LinearElastic>(LinearElasticParameters{e, nu});
}

// Soil settings of a weightless, undamped elastic test body: weightless soil without initial stress, on the source's numerics (small strain, the
// Last-Harkness correction at kappa = 1), which the analytic checks that use it were written for;
// SoilSettings' own defaults are a scenario's (updated Lagrangian, Flanagan-Belytschko).
inline SoilSettings weightless(double density = 2000.0) {
  SoilSettings s;
  s.density = density;
  s.gravity = 0.0;
  s.initial_stress = InitialStress::none;
  s.residual_force = false;
  s.kinematics = Kinematics::small_strain;
  s.hourglass = HourglassControl::last_harkness;
  s.hourglass_strength = default_hourglass_strength(HourglassControl::last_harkness);
  return s;
}

// A laterally confined column under a surface pressure step: rollers on the rear and front sides
// (uniaxial strain), a free surface loaded with `pressure` from t = 0, a linear transmitting bottom.
inline BoundaryConditions confined_column(double pressure) {
  BoundaryConditions bc;
  bc[BoundarySide::surface] = BoundaryType::free;
  bc[BoundarySide::bottom] = BoundaryType::transmitting;
  bc[BoundarySide::rear] = BoundaryType::roller;
  bc[BoundarySide::front] = BoundaryType::roller;
  bc.transmitting = TransmittingForm::linear;
  bc.surface_load.enabled = true;
  bc.surface_load.pressure = pressure;
  return bc;
}

inline BoundaryConditions all_sides(BoundaryType type) {
  BoundaryConditions b;
  b.type = {type, type, type, type};
  return b;
}

// Imposes the rigid rotation by theta about (xc, yc), u = (R(theta) - 1)(X - Xc) (positive theta
// turns +x toward +y: clockwise on the screen with y down, the model.md 1 sign of rotations).
inline void rotate_rigidly(SoilModel& soil, double theta, double xc, double yc) {
  const double c = std::cos(theta), s = std::sin(theta);
  for (std::size_t n = 0; n < soil.node_count(); ++n) {
    const double X = soil.mesh().x[n] - xc, Y = soil.mesh().y[n] - yc;
    soil.nodes().ux[n] = c * X - s * Y - X;
    soil.nodes().uy[n] = s * X + c * Y - Y;
  }
}

}  // namespace wheelsoil::testing
