#pragma once
// Geometry of one quadrilateral element from its four corner coordinates (model.md 2.1-2.6): the
// shoelace area (3.71), the coefficients of the one-point mean gradient (3.62)-(3.70), the
// element nodal forces of a constant stress (3.80)-(3.87) and the shortest inter-nodal distance
// of the stable time step (model.md 2.6). Every pass of the soil model (initial state, element
// pass, hour-glass correction) evaluates its element geometry here.
//
// Local nodes 1..4 are the array positions 0..3 (mesh/structured_mesh.hpp). The mean gradient
// of a nodal field u is grad u = sum_k u_k grad N_k with
//   2A dN_k/dx = y_{k+1} - y_{k-1},   2A dN_k/dy = -(x_{k+1} - x_{k-1})   (3.62)-(3.70),
// and grad N_3 = -grad N_1, grad N_4 = -grad N_2, so that
//   du/dx = (u_1 - u_3) dN_1/dx + (u_2 - u_4) dN_2/dx.
//
// Everything is inline and works on values, so that the structure-of-arrays loops of the passes
// keep the corners in registers and stay vectorisable. The floating-point expressions are the
// ones of the passes, operation for operation: results do not depend on which pass asks.

namespace wheelsoil {

// dN_1/dx, dN_2/dx, dN_1/dy, dN_2/dy of the mean gradient (the b-coefficients over 2A).
struct MeanGradient {
  double x13, x24, y13, y24;

  // d/dx and d/dy of the nodal field u (values at local nodes 1..4).
  double d_dx(const double* u) const { return (u[0] - u[2]) * x13 + (u[1] - u[3]) * x24; }
  double d_dy(const double* u) const { return (u[0] - u[2]) * y13 + (u[1] - u[3]) * y24; }
};

// Nodal forces of local nodes 1 and 2; those of nodes 3 and 4 are f3 = -f1, f4 = -f2.
struct ElementNodalForces {
  double f1x, f1y, f2x, f2y;
};

// Nodal forces of the constant stress (sxx, syy, sxy) (3.80)-(3.87), f_k = -A sigma grad N_k,
// from the diagonals of the element: -2A dN_1/dx = y_4 - y_2 (dy42), 2A dN_1/dy = x_4 - x_2
// (dx42), and for local node 2 y_1 - y_3 (dy13), x_1 - x_3 (dx13).
inline ElementNodalForces element_nodal_forces(double dy42, double dx42, double dy13, double dx13,
                                               double sxx, double syy, double sxy) {
  return {0.5 * (sxx * dy42 - sxy * dx42), 0.5 * (sxy * dy42 - syy * dx42),
          0.5 * (sxx * dy13 - sxy * dx13), 0.5 * (sxy * dy13 - syy * dx13)};
}

struct ElementGeometry {
  double x[4], y[4];  // corner coordinates of local nodes 1..4, m

  // Shoelace area of the quadrilateral 1-2-3-4 (3.71), positive for the node order of the mesh.
  double area() const {
    return 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
  }

  // Mean gradient with every coefficient divided by 2A (each one correctly rounded): the
  // initial coefficients, computed once per element.
  MeanGradient mean_gradient_dividing(double a) const {
    return {(y[1] - y[3]) / (2.0 * a), (y[2] - y[0]) / (2.0 * a), -(x[1] - x[3]) / (2.0 * a),
            -(x[2] - x[0]) / (2.0 * a)};
  }

  // Mean gradient on this geometry with one reciprocal 1/(2A) (one division instead of four):
  // the passes that run every step.
  MeanGradient mean_gradient() const {
    const double inv2a = 1.0 / (2.0 * area());
    return {(y[1] - y[3]) * inv2a, (y[2] - y[0]) * inv2a, -(x[1] - x[3]) * inv2a,
            -(x[2] - x[0]) * inv2a};
  }

  // Nodal forces of the constant stress (sxx, syy, sxy) (3.80)-(3.87) on this geometry (local
  // node 1: k-1 = 4, k+1 = 2; local node 2: k-1 = 1, k+1 = 3).
  ElementNodalForces nodal_forces(double sxx, double syy, double sxy) const {
    return element_nodal_forces(y[3] - y[1], x[3] - x[1], y[0] - y[2], x[0] - x[2], sxx, syy, sxy);
  }

  // Square of the characteristic length of the stable time step (model.md 2.6, (3.32)-(3.44)): the
  // smallest inter-nodal distance, over the 4 sides and the 2 diagonals.
  double shortest_distance2() const {
    double d = sq(x[1] - x[0]) + sq(y[1] - y[0]);
    d = smaller(d, sq(x[2] - x[1]) + sq(y[2] - y[1]));
    d = smaller(d, sq(x[3] - x[2]) + sq(y[3] - y[2]));
    d = smaller(d, sq(x[0] - x[3]) + sq(y[0] - y[3]));
    d = smaller(d, sq(x[2] - x[0]) + sq(y[2] - y[0]));
    d = smaller(d, sq(x[3] - x[1]) + sq(y[3] - y[1]));
    return d;
  }

 private:
  static double sq(double v) { return v * v; }
  // std::min on values (a select, which vectorises; std::min returns a reference).
  static double smaller(double a, double b) { return b < a ? b : a; }
};

}  // namespace wheelsoil
