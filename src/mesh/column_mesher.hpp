#pragma once
// The grid of a domain that follows the wheel (model.md 2.11, 6.5): vertical grid lines at a
// uniform spacing, the runway's column k at x_k = x_rear + length k / imax, each line from the
// undisturbed surface y_s(x_k) down to the flat bottom y = depth, its nodes at the depth
// fractions eta_j of the rectangle's packing toward the surface (model.md 6.1):
//   y_kj = depth eta_j + y_s(x_k) (1 - eta_j).
// Every wave of an uneven surface fades linearly with depth to the flat bottom, and a column is
// the same wherever it enters: the window's columns of the start and those that enter later
// come from one formula. On a flat surface (y_s = 0) the window is exactly the rectangle of
// make_rectangular_mesh with packing_x = 0.
#include <functional>

#include "mesh/structured_mesh.hpp"
#include "mesh/surface_profile.hpp"

namespace wheelsoil {

class ColumnMesher {
 public:
  // y_s(x), m (y down); empty: a flat surface at y = 0.
  using Surface = std::function<double(double)>;
  // Throws std::invalid_argument for fewer than 2 grid lines or sizes that are not positive.
  ColumnMesher(double length, double depth, int nodes_x, int nodes_y, double packing_y, Surface surface = {});
  int imax() const { return imax_; }
  int jmax() const { return jmax_; }
  double spacing() const { return length_ / double(imax_); }
  double x(long long column) const { return length_ * (double(column) / double(imax_)); }
  double surface_y(double x) const { return surface_ ? surface_(x) : 0.0; }
  // The reference coordinates of runway column k's jmax + 1 nodes, surface first.
  void column(long long k, double* x, double* y) const;
  // The window of the start: columns 0 .. imax.
  StructuredMesh window() const;
  // The undisturbed surface of runway columns 0 .. last.
  SurfaceProfile runway(long long last) const;

 private:
  double length_, depth_;
  int imax_, jmax_;
  std::vector<double> flat_y_;  // depth eta_j, j = 0 .. jmax
  Surface surface_;
};

}  // namespace wheelsoil
