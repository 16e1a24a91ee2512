#pragma once
// Structured quadrilateral grid of the soil (model.md 2.1).
//
// Nodes (i, j): i = 0..imax along x (direction of travel), j = 0..jmax from
// the surface (j = 0) downward; y points down. Node index n = j*(imax+1) + i.
// Element (i, j), 0 <= i < imax, 0 <= j < jmax, index e = j*imax + i, has the
// local nodes 1 = (i, j), 2 = (i+1, j), 3 = (i+1, j+1), 4 = (i, j+1): clockwise
// on the screen with y down, and positive shoelace area (3.71).
#include <array>
#include <cstddef>
#include <vector>

namespace wheelsoil {

struct StructuredMesh {
  int imax = 0;  // number of elements along i (nodes_x - 1)
  int jmax = 0;  // number of elements along j (nodes_y - 1)
  std::vector<double> x;  // initial node coordinates, m, size (imax+1)(jmax+1)
  std::vector<double> y;

  int nodes_x() const { return imax + 1; }
  int nodes_y() const { return jmax + 1; }
  std::size_t node_count() const { return std::size_t(imax + 1) * std::size_t(jmax + 1); }
  std::size_t element_count() const { return std::size_t(imax) * std::size_t(jmax); }
  std::size_t node(int i, int j) const { return std::size_t(j) * std::size_t(imax + 1) + std::size_t(i); }
  std::size_t element(int i, int j) const { return std::size_t(j) * std::size_t(imax) + std::size_t(i); }
  // Global node indices of the local nodes 1..4 (array positions 0..3) of element (i, j).
  std::array<std::size_t, 4> element_nodes(int i, int j) const {
    const std::size_t n1 = node(i, j);
    const std::size_t row = std::size_t(imax + 1);
    return {n1, n1 + 1, n1 + row + 1, n1 + row};
  }
  std::array<std::size_t, 4> element_nodes(std::size_t e) const {
    return element_nodes(int(e % std::size_t(imax)), int(e / std::size_t(imax)));
  }
};

// Normalised sinh packing g(j)/jmax in [0, 1] of model.md 6.1 (4.1)-(4.17):
// g(j) = jmax sinh(B j) / sinh(B jmax), packing toward j = 0; the linear limit j for B = 0.
double packing_fraction(int j, int jmax, double intensity);

// Rectangle [0, length] x [0, depth] (y down) with nodes_x x nodes_y grid lines and sinh packing
// toward x = 0 (packing_x) and toward the surface y = 0 (packing_y). Throws std::invalid_argument
// for fewer than 2 grid lines or non-positive sizes.
StructuredMesh make_rectangular_mesh(double length, double depth, int nodes_x, int nodes_y,
                                     double packing_x, double packing_y);

}  // namespace wheelsoil
