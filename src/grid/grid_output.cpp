#include "grid/grid_output.hpp"

#include "mesh/grid_quality.hpp"
#include "output/vtu_writer.hpp"

namespace wheelsoil {

void write_grid_vtu(const StructuredMesh& mesh, const std::filesystem::path& file) {
  VtuArray i{"i", 1, {}, VtuType::int32}, j{"j", 1, {}, VtuType::int32};
  for (int jj = 0; jj <= mesh.jmax; ++jj)
    for (int ii = 0; ii <= mesh.imax; ++ii) {
      i.values.push_back(ii);
      j.values.push_back(jj);
    }
  VtuArray area{"area", 1, {}, VtuType::float64};
  for (int jj = 0; jj < mesh.jmax; ++jj)
    for (int ii = 0; ii < mesh.imax; ++ii) area.values.push_back(element_area(mesh, ii, jj));
  write_vtu(file, mesh, mesh.x, mesh.y, {i, j}, {area}, VtuEncoding::text, vtu_digits::round_trip);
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
  j["line_packing_x"] = spec.line_packing_x;
  j["line_packing_y"] = spec.line_packing_y;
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
