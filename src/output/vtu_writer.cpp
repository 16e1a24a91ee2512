#include "output/vtu_writer.hpp"

#include <sstream>

#include "output/output_files.hpp"

namespace wheelsoil {

namespace {

const char* vtk_type_name(VtuType type) {
  return type == VtuType::int32 ? "Int32" : "Float64";
}

void write_array(std::ostringstream& out, const VtuArray& a) {
  out << "        <DataArray type=\"" << vtk_type_name(a.type) << "\" Name=\"" << a.name
      << "\" NumberOfComponents=\"" << a.components << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < a.values.size(); ++k) {
    if (a.type == VtuType::int32)
      out << static_cast<long long>(a.values[k]);
    else
      out << a.values[k];
    out << ((k + 1) % std::size_t(a.components) == 0 ? "\n" : " ");
  }
  out << "        </DataArray>\n";
}

}  // namespace

std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                     const std::vector<VtuArray>& cell_data, int digits) {
  std::ostringstream out;
  out.precision(digits);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.node_count() << "\" NumberOfCells=\""
      << mesh.element_count() << "\">\n      <PointData>\n";
  for (const auto& a : point_data) write_array(out, a);
  out << "      </PointData>\n      <CellData>\n";
  for (const auto& a : cell_data) write_array(out, a);
  out << "      </CellData>\n      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t n = 0; n < mesh.node_count(); ++n) out << x[n] << " " << y[n] << " 0\n";
  out << "        </DataArray>\n      </Points>\n      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const auto nd = mesh.element_nodes(e);
    out << nd[0] << " " << nd[1] << " " << nd[2] << " " << nd[3] << "\n";
  }
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) out << 4 * (e + 1) << "\n";
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
         "format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) out << "9\n";  // VTK_QUAD
  out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out.str();
}

void write_vtu(const std::filesystem::path& file, const StructuredMesh& mesh,
               const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<VtuArray>& point_data, const std::vector<VtuArray>& cell_data,
               int digits) {
  write_file_atomically(file, make_vtu(mesh, x, y, point_data, cell_data, digits));
}

std::string make_pvd(const std::vector<std::pair<double, std::string>>& entries) {
  std::ostringstream out;
  out.precision(10);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& [t, file] : entries)
    out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file
        << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  return out.str();
}

}  // namespace wheelsoil
