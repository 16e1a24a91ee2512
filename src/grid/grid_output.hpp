#pragma once
// Files of `wheelsoil grid` (model.md 12): grid.vtu (VTK XML UnstructuredGrid, ASCII, VTK_QUAD cells,
// for ParaView) and the grid.json report.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "grid/grid_spec.hpp"
#include "mesh/structured_mesh.hpp"

namespace wheelsoil {

// Writes the nodes (z = 0) and elements of `mesh` with the point data i, j and the cell data
// area (3.71), atomically and with every coordinate exact (the grid is an input of later runs;
// output/vtu_writer.hpp). Throws std::runtime_error or std::filesystem::filesystem_error when the
// file cannot be written; a previous `file` then stays as it was.
void write_grid_vtu(const StructuredMesh& mesh, const std::filesystem::path& file);

// The report: iterations, converged, final_change, scale_factor,
// max_orthogonality_deviation_deg, mean_orthogonality_deviation_deg, min_cell_area,
// inverted_cells (model.md 12) and more (method, tolerance, nodes, message, ...).
nlohmann::json grid_report(const GridSpec& spec, const GridResult& result);

}  // namespace wheelsoil
