#pragma once
// The orthogonal grid-generation equations of Mobley & Stewart (model.md 6.2, (4.18)-(4.47)) on a
// four-sided domain, with the algebraic initial grid (model.md 6.1, 6.3, (4.50)-(4.59)).
//
// On the unit (i, j) lattice, with packing functions f(i) (along i) and g(j) (along j),
//   I_x = x_ii + delta^2 x_jj - F x_i - delta^2 G x_j = 0                      (4.20), (4.33)
//   I_y = y_ii + delta^2 y_jj - F y_i - delta^2 G y_j = 0                      (4.21), (4.34)
//   delta = S f'(i) / g'(j),  F = f''(i) / f'(i),  G = g''(j) / g'(j)         (4.22)-(4.24)
// and the Neumann orthogonality conditions x_i = delta y_j, y_i = -delta x_j (4.29)-(4.30) on the
// sides, discretised with reflected ghost values (4.35)-(4.39), e.g. on i = 0
//   y(-1,j) = y(1,j) + delta (x(0,j+1) - x(0,j-1)),  x(-1,j) = x(1,j) - delta (y(0,j+1) -
//   y(0,j-1)).
//
// Our choices where the thesis leaves things open (documented in docs/grid-generation.md):
// - f', f'', g', g'' are the central differences of the packing functions on the lattice (the
//   functions extended analytically to i = -1, imax+1), not the analytic derivatives: then the
//   algebraic grid of a rectangle solves the discrete equations exactly, as it solves the
//   continuous ones.
// - A boundary node keeps its Dirichlet condition by sliding along its side's curve; it is driven
//   by the component along the curve's tangent of (I_x, I_y), both evaluated with the ghost
//   values of both Neumann conditions. For a straight side x = const this is exactly the thesis's
//   pairing (x from the Dirichlet condition, y from I_y with the reflected y ghost).
// - The scale factor is the Neumann condition integrated along each interior j-line
//   (4.44)-(4.47) in its rotation-free form |r_i| = delta |r_j|:
//     S_j = g'(j) L_j / trapezoid_i( f'(i) |r_j(i, j)| ),  L_j = length of the j-line,
//   averaged over the interior j-lines. For a rectangle with uniform packing,
//   S = length/width x jmax/imax, the conformal module M = S imax/jmax (4.25)-(4.26).
// - Corners are fixed (prescribed).
#include <vector>

#include "grid/grid_domain.hpp"
#include "mesh/structured_mesh.hpp"

namespace wheelsoil {

// Packing function f(i) = n packing_fraction(i, n, B) of model.md 6.1 on the lattice 0..n, with its
// central differences.
struct PackingFunction {
  int n = 1;
  double intensity = 0.0;  // B, sinh intensity factor (0 = uniform)

  double value(int i) const;              // f(i), also for i = -1 and n + 1
  double first_difference(int i) const;   // f'(i) ~ (f(i+1) - f(i-1)) / 2
  double second_difference(int i) const;  // f''(i) ~ f(i+1) - 2 f(i) + f(i-1)
  double fraction(int i) const { return value(i) / double(n); }  // in [0, 1] for 0 <= i <= n
};

class OrthogonalGrid {
 public:
  // Builds the algebraic initial grid: boundary nodes at curve parameters f(i)/imax (surface,
  // bottom) and g(j)/jmax (rear, front) (4.50)-(4.57), interior nodes by transfinite interpolation
  // with the same blending fractions, which reduces to (4.58)-(4.59) when the rear and front are
  // straight. Needs nodes_x, nodes_y >= 3 (at least one interior node); throws
  // std::invalid_argument otherwise.
  OrthogonalGrid(GridDomain domain, int nodes_x, int nodes_y, double packing_x, double packing_y);

  const StructuredMesh& mesh() const { return mesh_; }
  const GridDomain& domain() const { return domain_; }
  int imax() const { return mesh_.imax; }
  int jmax() const { return mesh_.jmax; }

  // Scale factor S of the current grid (see above).
  double scale_factor() const;
  // delta(i, j) = S f'(i) / g'(j) (4.22).
  double delta(int i, int j, double scale) const;
  // I_x, I_y (4.33)-(4.34) at every node, with ghost values on the sides; zero at the corners.
  void residuals(double scale, std::vector<double>& ix, std::vector<double>& iy) const;

  // Degrees of freedom of the relaxation: two per interior node (x, y), one per side node (the
  // arc length along its curve, stored in the x slot; the y slot stays 0), none at corners.
  // Generalised forces along those degrees of freedom: (I_x, I_y) inside, (I_x, I_y) . tangent
  // on the sides.
  void generalised_forces(double scale, std::vector<double>& fx, std::vector<double>& fy) const;
  // Moves every node by the displacement (dx, dy) along its degrees of freedom (side nodes by the
  // arc length dx along the curve, never past the middle towards a neighbour). Returns the largest
  // change of a coordinate, m.
  double displace(const std::vector<double>& dx, const std::vector<double>& dy);

 private:
  Point2 node(int i, int j) const { return {mesh_.x[mesh_.node(i, j)], mesh_.y[mesh_.node(i, j)]}; }
  // Node (i, j) for -1 <= i <= imax+1, -1 <= j <= jmax+1, with the reflected ghost values of the
  // Neumann conditions outside the lattice (only one index may be outside).
  Point2 node_or_ghost(int i, int j, double scale) const;
  GridDomain domain_;
  PackingFunction f_, g_;
  StructuredMesh mesh_;
  // Curve parameters of the side nodes: surface and bottom indexed by i, rear and front by j.
  std::vector<double> t_surface_, t_bottom_, t_rear_, t_front_;
};

}  // namespace wheelsoil
