#pragma once
// Quality measures of a structured grid (model.md 12, `wheelsoil grid` output) and the checks
// of a soil grid before a run (model.md 6.1).
#include <string>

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

// The cells of a soil grid, checked before the first step of a run (model.md 6.1).
// - Size: a cell's size is its smallest inter-nodal distance (sides and diagonals), the length of
//   the stable time step (model.md 2.6); the mean cell size is sqrt(grid area / cells), the size
//   of the cells of a uniform grid of as many cells. A cell below kMinCellSizeRatio of it sets
//   a time step a thousand times below what the grid resolves, and a cell that thin inverts as soon
//   as the surface moves by its depth (the 4.6 um top cell of 41 lines packed with B = 0.3 per
//   line inverted after 1.2e-5 s).
// - Shape: a cell is nearly degenerate when one of its corner angles is below kMinCornerAngleDeg:
//   the corner's node is then within sin(5 deg) = 0.09 of a side length of the opposite side's
//   line, so a motion of 9 % of the cell inverts it, and its mean-gradient coefficients (1/2A)
//   grow as 1/sin of the angle. The grids of the thesis (the reference rectangle, the body-fitted
//   examples) have no corner below 20 deg. A straight (180 deg) corner is allowed, as in
//   measure_grid_quality.
// - Inversion: inverted cells as counted by measure_grid_quality.
inline constexpr double kMinCellSizeRatio = 1e-3;
inline constexpr double kMinCornerAngleDeg = 5.0;

struct GridCellCheck {
  double smallest_size = 0.0;  // m, the smallest cell size
  double mean_size = 0.0;      // m, sqrt(area of the grid / number of cells)
  int smallest_i = 0, smallest_j = 0;
  double smallest_angle_deg = 180.0;  // smallest corner angle of a cell that is not inverted
  int angle_i = 0, angle_j = 0;
  int inverted_cells = 0;
  int inverted_i = -1, inverted_j = -1;  // the first inverted cell

  bool too_small() const { return smallest_size < kMinCellSizeRatio * mean_size; }
  bool too_sharp() const { return smallest_angle_deg < kMinCornerAngleDeg; }
  bool passes() const { return inverted_cells == 0 && !too_small() && !too_sharp(); }
  // What is wrong, naming the cell (i, j) and the limit; "" when the grid passes.
  std::string problem() const;
};

GridCellCheck check_grid_cells(const StructuredMesh& mesh);

}  // namespace wheelsoil
