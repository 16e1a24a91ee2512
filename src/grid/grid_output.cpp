#include "grid/grid_output.hpp"

#include <fstream>
#include <stdexcept>

#include "grid/grid_quality.hpp"

namespace wheelsoil {

void write_grid_vtu(const StructuredMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.node_count() << "\" NumberOfCells=\""
      << mesh.element_count() << "\">\n"
      << "      <PointData>\n        <DataArray type=\"Int32\" Name=\"i\" format=\"ascii\">\n";
  for (int j = 0; j <= mesh.jmax; ++j)
    for (int i = 0; i <= mesh.imax; ++i) out << i << (i == mesh.imax ? "\n" : " ");
  out << "        </DataArray>\n        <DataArray type=\"Int32\" Name=\"j\" format=\"ascii\">\n";
  for (int j = 0; j <= mesh.jmax; ++j)
    for (int i = 0; i <= mesh.imax; ++i) out << j << (i == mesh.imax ? "\n" : " ");
  out << "        </DataArray>\n      </PointData>\n"
      << "      <CellData>\n        <DataArray type=\"Float64\" Name=\"area\" format=\"ascii\">\n";
  for (int j = 0; j < mesh.jmax; ++j)
    for (int i = 0; i < mesh.imax; ++i) out << element_area(mesh, i, j) << "\n";
  out << "        </DataArray>\n      </CellData>\n"
      << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (std::size_t n = 0; n < mesh.node_count(); ++n)
    out << mesh.x[n] << " " << mesh.y[n] << " 0\n";
  out << "        </DataArray>\n      </Points>\n"
      << "      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" "
         "format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const auto n = mesh.element_nodes(e);
    out << n[0] << " " << n[1] << " " << n[2] << " " << n[3] << "\n";
  }
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) out << 4 * (e + 1) << "\n";
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
         "format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) out << "9\n";  // VTK_QUAD
  out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  if (!out) throw std::runtime_error("error while writing '" + file.string() + "'");
}

nlohmann::json grid_report(const GridSpec& spec, const GridResult& result) {
  nlohmann::json j;
  j["iterations"] = result.iterations;
  j["converged"] = result.converged;
  j["final_change"] = result.final_change;
  j["final_residual"] = result.final_residual;
  j["scale_factor"] = result.scale_factor;
  j["conformal_module"] =
      result.scale_factor * double(result.mesh.imax) / double(result.mesh.jmax);  // (4.25)
  j["max_orthogonality_deviation_deg"] = result.quality.max_orthogonality_deviation_deg;
  j["mean_orthogonality_deviation_deg"] = result.quality.mean_orthogonality_deviation_deg;
  j["min_cell_area"] = result.quality.min_cell_area;
  j["inverted_cells"] = result.quality.inverted_cells;
  j["message"] = result.message;
  j["nodes_x"] = spec.nodes_x;
  j["nodes_y"] = spec.nodes_y;
  j["imax"] = result.mesh.imax;
  j["jmax"] = result.mesh.jmax;
  j["packing_x"] = spec.packing_x;
  j["packing_y"] = spec.packing_y;
  j["domain_size"] = spec.domain.size;
  j["relaxation"] = {{"method", relaxation_method_name(spec.relaxation.method)},
                     {"tolerance", spec.relaxation.tolerance},
                     {"alpha", spec.relaxation.alpha},
                     {"dt", spec.relaxation.dt},
                     {"max_iterations", spec.relaxation.max_iterations},
                     {"damping", result.damping},
                     {"estimation_iterations", result.estimation_iterations}};
  j["source_file"] = spec.source_file.string();
  return j;
}

}  // namespace wheelsoil
