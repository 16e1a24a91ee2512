#pragma once
// The soil mesh a scenario describes: its rectangle, or the grid generated from its grid file or
// its surface curve (model.md 6), refined by domain.refine.
#include "mesh/column_mesher.hpp"
#include "mesh/structured_mesh.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {

// Throws InputError for a generated grid whose cells fail check_grid_cells (the rectangle is
// checked when the scenario is read).
// With domain.follow_wheel, the column mesher's window (model.md 6.5).
StructuredMesh build_mesh(const Scenario& scenario);

// The column mesher of a window that follows the wheel (domain.follow_wheel, model.md 2.11,
// 6.5): the refined rectangle's columns, on the [domain.surface] curve when there is one. Throws
// InputError for a curve that does not cover the runway.
ColumnMesher column_mesher(const Scenario& scenario);

}  // namespace wheelsoil
