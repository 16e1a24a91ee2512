#pragma once
// The soil mesh a scenario describes: its rectangle, or the grid generated from its grid file or
// its surface curve (model.md 6), refined by domain.refine.
#include "mesh/structured_mesh.hpp"
#include "scenario/scenario.hpp"

namespace wheelsoil {

// Throws InputError for a generated grid whose cells fail check_grid_cells (the rectangle is
// checked when the scenario is read).
StructuredMesh build_mesh(const Scenario& scenario);

}  // namespace wheelsoil
