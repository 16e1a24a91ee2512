#pragma once
// The sides of the soil's structured grid as the SoilModel passes walk them: a side's nodes and
// edges counted along it, and the outward normal of a boundary edge (model.md 4).
#include <array>
#include <cstddef>

#include "boundary/boundary_conditions.hpp"
#include "mesh/structured_mesh.hpp"

namespace wheelsoil {

inline bool runs_along_x(BoundarySide side) {
  return side == BoundarySide::surface || side == BoundarySide::bottom;
}

// Node s of a side, counted along it: surface and bottom from i = 0, rear and front from j = 0.
inline std::size_t side_node(const StructuredMesh& mesh, BoundarySide side, int s) {
  switch (side) {
    case BoundarySide::surface:
      return mesh.node(s, 0);
    case BoundarySide::bottom:
      return mesh.node(s, mesh.jmax);
    case BoundarySide::rear:
      return mesh.node(0, s);
    case BoundarySide::front:
      return mesh.node(mesh.imax, s);
  }
  return 0;
}

inline int side_edge_count(const StructuredMesh& mesh, BoundarySide side) {
  return runs_along_x(side) ? mesh.imax : mesh.jmax;
}

// The unit normal of a boundary edge from (x1, y1) to (x2, y2) of length `length`, pointing away
// from the centroid (xc, yc) of its element (model.md 4.4).
inline std::array<double, 2> outward_unit_normal(double x1, double y1, double x2, double y2, double length,
                                                 double xc, double yc) {
  double nx = -(y2 - y1) / length, ny = (x2 - x1) / length;
  if (nx * (0.5 * (x1 + x2) - xc) + ny * (0.5 * (y1 + y2) - yc) < 0.0) nx = -nx, ny = -ny;
  return {nx, ny};
}

}  // namespace wheelsoil
