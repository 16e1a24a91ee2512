#pragma once
// Quality measures of a structured grid (model.md 12, `wheelsoil grid` output).
#include "mesh/structured_mesh.hpp"

namespace wheelsoil {

struct GridQuality {
  // |90 deg - angle between the grid lines| at the interior nodes, from the central differences
  // r_i = r(i+1,j) - r(i-1,j) and r_j = r(i,j+1) - r(i,j-1); degrees. 0 without interior nodes.
  double max_orthogonality_deviation_deg = 0.0;
  double mean_orthogonality_deviation_deg = 0.0;
  // Smallest element area (3.71), m^2.
  double min_cell_area = 0.0;
  // Elements with area (3.71) <= 0 or a corner where the two element sides turn the wrong way
  // (negative corner triangle). A straight (180 deg) corner, as at the corner nodes of the
  // circular and triangular examples, is allowed.
  int inverted_cells = 0;
};

// Area (3.71) of element (i, j) of `mesh`, m^2.
double element_area(const StructuredMesh& mesh, int i, int j);

GridQuality measure_grid_quality(const StructuredMesh& mesh);

}  // namespace wheelsoil
