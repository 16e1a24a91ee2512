#include "mesh/structured_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wheelsoil {

double packing_fraction(int j, int jmax, double intensity) {
  if (jmax <= 0) return 0.0;
  if (std::abs(intensity) < 1e-12) return double(j) / double(jmax);  // B -> 0 limit (model.md 6.1)
  return std::sinh(intensity * j) / std::sinh(intensity * jmax);
}

StructuredMesh make_rectangular_mesh(double length, double depth, int nodes_x, int nodes_y,
                                     double packing_x, double packing_y) {
  if (nodes_x < 2 || nodes_y < 2)
    throw std::invalid_argument("a grid needs at least 2 grid lines in each direction, got " +
                                std::to_string(nodes_x) + " x " + std::to_string(nodes_y));
  if (!(length > 0.0) || !(depth > 0.0))
    throw std::invalid_argument("domain length and depth must be positive");
  StructuredMesh mesh;
  mesh.imax = nodes_x - 1;
  mesh.jmax = nodes_y - 1;
  mesh.x.resize(mesh.node_count());
  mesh.y.resize(mesh.node_count());
  for (int j = 0; j <= mesh.jmax; ++j) {
    const double yj = depth * packing_fraction(j, mesh.jmax, packing_y);
    for (int i = 0; i <= mesh.imax; ++i) {
      mesh.x[mesh.node(i, j)] = length * packing_fraction(i, mesh.imax, packing_x);
      mesh.y[mesh.node(i, j)] = yj;
    }
  }
  return mesh;
}

}  // namespace wheelsoil
