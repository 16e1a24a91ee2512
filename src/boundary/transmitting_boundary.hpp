#pragma once
// Convective viscous transmitting boundary (model.md 4.4, (2.119)-(2.121), (3.88)-(3.128)).
#include <algorithm>

#include "boundary/boundary_conditions.hpp"

namespace wheelsoil {

// Traction (Pa) along a direction for the velocity component v (m/s) along it, with wave speed c
// (c_d for the normal, c_s for the tangential direction) and density rho.
inline double transmitting_traction(TransmittingForm form, double rho, double c, double v) {
  switch (form) {
    case TransmittingForm::linear: return -rho * c * v;
    case TransmittingForm::second_order: return -rho * c * v - rho * v * v;  // (3.95)-(3.98)
    case TransmittingForm::exact: {
      // Guard of the convective factor 1/(1 - v/c): a boundary moving outward at more than 90 % of
      // the wave speed is far outside the model's range; the factor is capped at 10.
      const double denominator = std::max(1.0 - v / c, 0.1);
      return -rho * c * v / denominator;
    }
  }
  return 0.0;
}

struct EdgeForces {
  double f1x, f1y, f2x, f2y;  // force on node 1 and node 2 of the edge, N per unit width
};

// Nodal forces of one boundary edge from node 1 at (x1, y1) to node 2 at (x2, y2) with outward unit
// normal (nx, ny), nodal velocities v1, v2 varying linearly along the edge: each half edge goes to
// its nearer node, F = n int sigma_n ds + t int sigma_t ds (3.127)-(3.128). The integrals are
// taken with two-point Gauss quadrature per half edge, exact for the linear and second-order
// forms (the closed forms (3.108), (3.116)).
EdgeForces transmitting_edge_forces(TransmittingForm form, double rho, double c_d, double c_s,
                                    double x1, double y1, double x2, double y2, double nx,
                                    double ny, double v1x, double v1y, double v2x, double v2y);

}  // namespace wheelsoil
