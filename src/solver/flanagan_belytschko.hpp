#pragma once
// Hour-glass resistance of Flanagan and Belytschko (1981) for the one-point quadrilateral
// (model.md 2.7.2): the shape vector gamma of the element's hour-glass mode and the element's
// hour-glass stiffness and viscosity. Inline, on values, for the element pass.
//
// With h = (+1, -1, +1, -1) and the mean gradient dN_k/dx, dN_k/dy of element-geometry.hpp,
//   gamma_k = (h_k - (h . x) dN_k/dx - (h . y) dN_k/dy) / 2.
// gamma is orthogonal to every linear nodal field (sum_k gamma_k = 0, sum_k gamma_k x_k =
// sum_k gamma_k y_k = 0), so rigid motion and uniform strain produce no hour-glass force; on a
// parallelogram gamma = h/2, a unit vector. The generalised hour-glass rate of a velocity
// component v is q_dot = sum_k gamma_k v_k, and the element's hour-glass force on its node k is
// f_k = -Q gamma_k, with Q the generalised hour-glass force of that component:
//   stiffness form: Q += k_hg sum_k gamma_k du_k,   k_hg = s C11 beta,
//   viscous form:   Q  = c_hg q_dot,                c_hg = s sqrt(rho C11 A beta),
// beta = A (b . b) / 2 with b the mean-gradient vectors (beta = 1 on a square), C11 the
// constrained modulus, rho the current density, s = solver.hourglass_strength.
#include "solver/element_geometry.hpp"

namespace wheelsoil {

struct HourglassShape {
  double gamma[4];  // gamma_k of local nodes 1..4
  double beta;      // A (b . b) / 2, dimensionless
};

// gamma is fixed by two numbers, c13 = h.x dN_1/dx + h.y dN_1/dy and c24 (the same with dN_2):
// gamma = ((1 - c13)/2, (-1 - c24)/2, (1 + c13)/2, (-1 + c24)/2). The element pass stores these
// two instead of the four gamma_k (half the memory traffic); gamma_k of local node k (0..3):
inline double hourglass_gamma(int k, double c13, double c24) {
  switch (k) {
    case 0:
      return 0.5 * (1.0 - c13);
    case 1:
      return 0.5 * (-1.0 - c24);
    case 2:
      return 0.5 * (1.0 + c13);
    default:
      return 0.5 * (-1.0 + c24);
  }
}

// The shape coefficients (c13, c24) of the current geometry.
struct HourglassCoefficients {
  double c13, c24;
};
inline HourglassCoefficients hourglass_coefficients(const ElementGeometry& g,
                                                    const MeanGradient& grad) {
  const double hx = g.x[0] - g.x[1] + g.x[2] - g.x[3];
  const double hy = g.y[0] - g.y[1] + g.y[2] - g.y[3];
  return {hx * grad.x13 + hy * grad.y13, hx * grad.x24 + hy * grad.y24};
}

// The shape of coefficients (c13, c24) (gamma alone; beta = 0).
inline HourglassShape hourglass_shape(HourglassCoefficients c) {
  return {{hourglass_gamma(0, c.c13, c.c24), hourglass_gamma(1, c.c13, c.c24),
           hourglass_gamma(2, c.c13, c.c24), hourglass_gamma(3, c.c13, c.c24)},
          0.0};
}

// The shape's beta (above), from the mean gradient and the area.
inline double hourglass_beta(const MeanGradient& grad, double area) {
  return area *
         (grad.x13 * grad.x13 + grad.x24 * grad.x24 + grad.y13 * grad.y13 + grad.y24 * grad.y24);
}

// The shape of coefficients c, with its beta.
inline HourglassShape hourglass_shape(HourglassCoefficients c, const MeanGradient& grad,
                                      double area) {
  // dN_3 = -dN_1 and dN_4 = -dN_2, so gamma_3 = 1 - gamma_1 and gamma_4 = -1 - gamma_2.
  HourglassShape shape = hourglass_shape(c);
  shape.beta = hourglass_beta(grad, area);
  return shape;
}

// sum_k gamma_k u_k.
inline double hourglass_amplitude(const HourglassShape& s, const double* u) {
  return s.gamma[0] * u[0] + s.gamma[1] * u[1] + s.gamma[2] * u[2] + s.gamma[3] * u[3];
}

}  // namespace wheelsoil
