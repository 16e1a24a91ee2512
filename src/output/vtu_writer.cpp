#include "output/vtu_writer.hpp"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "output/output_files.hpp"

namespace wheelsoil {

namespace {

static_assert(std::endian::native == std::endian::little,
              "binary .vtu files are written LittleEndian, in the machine's own order");

const char* vtk_type_name(VtuType type) {
  return type == VtuType::int32 ? "Int32" : "Float64";
}

// Appends v as printf's %.*g with `digits` significant digits (std::to_chars with a precision is
// specified as that conversion), the text an ostream with precision(digits) writes, some ten
// times faster.
void append(std::string& out, double v, int digits) {
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, digits);
  out.append(buffer, r.ptr);
}

void append(std::string& out, long long v) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
}

// Base64 (RFC 4648, with padding) of n bytes, written in place after the string's end.
void append_base64(std::string& out, const unsigned char* p, std::size_t n) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const std::size_t start = out.size();
  out.resize(start + 4 * ((n + 2) / 3));
  char* __restrict o = out.data() + start;
  std::size_t k = 0;
  for (; k + 3 <= n; k += 3, o += 4) {
    const std::uint32_t v = std::uint32_t(p[k]) << 16 | std::uint32_t(p[k + 1]) << 8 | p[k + 2];
    o[0] = kDigits[v >> 18], o[1] = kDigits[(v >> 12) & 63], o[2] = kDigits[(v >> 6) & 63],
    o[3] = kDigits[v & 63];
  }
  if (k < n) {
    const std::uint32_t v =
        std::uint32_t(p[k]) << 16 | (k + 1 < n ? std::uint32_t(p[k + 1]) << 8 : 0);
    o[0] = kDigits[v >> 18], o[1] = kDigits[(v >> 12) & 63];
    o[2] = k + 1 < n ? kDigits[(v >> 6) & 63] : '=';
    o[3] = '=';
  }
}

// One binary data block: base64 of the UInt64 byte count followed by the values.
template <class T>
void append_binary(std::string& out, const std::vector<T>& values) {
  const std::uint64_t bytes = values.size() * sizeof(T);
  std::vector<unsigned char> block(sizeof bytes + bytes);
  std::memcpy(block.data(), &bytes, sizeof bytes);
  if (bytes > 0) std::memcpy(block.data() + sizeof bytes, values.data(), bytes);
  append_base64(out, block.data(), block.size());
  out += '\n';
}

const char* format_name(VtuEncoding e) {
  return e == VtuEncoding::binary ? "binary" : "ascii";
}

void write_array(std::string& out, const VtuArray& a, VtuEncoding encoding, int digits) {
  out += "        <DataArray type=\"";
  out += vtk_type_name(a.type);
  out += "\" Name=\"" + a.name + "\" NumberOfComponents=\"" + std::to_string(a.components) +
         "\" format=\"" + format_name(encoding) + "\">\n";
  if (encoding == VtuEncoding::binary) {
    if (a.type == VtuType::int32)
      append_binary(out, std::vector<std::int32_t>(a.values.begin(), a.values.end()));
    else
      append_binary(out, a.values);
  } else {
    for (std::size_t k = 0; k < a.values.size(); ++k) {
      if (a.type == VtuType::int32)
        append(out, static_cast<long long>(a.values[k]));
      else
        append(out, a.values[k], digits);
      out += (k + 1) % std::size_t(a.components) == 0 ? '\n' : ' ';
    }
  }
  out += "        </DataArray>\n";
}

// The points (x, y, 0) and the three cell arrays of VTK_QUAD cells, in binary.
void append_binary_geometry(std::string& out, const StructuredMesh& mesh,
                            const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> points(3 * mesh.node_count(), 0.0);
  for (std::size_t n = 0; n < mesh.node_count(); ++n)
    points[3 * n] = x[n], points[3 * n + 1] = y[n];
  out += "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">\n";
  append_binary(out, points);
  std::vector<std::int64_t> connectivity, offsets;
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    for (std::size_t n : mesh.element_nodes(e)) connectivity.push_back(std::int64_t(n));
    offsets.push_back(std::int64_t(4 * (e + 1)));
  }
  out +=
      "        </DataArray>\n      </Points>\n      <Cells>\n"
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"binary\">\n";
  append_binary(out, connectivity);
  out +=
      "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
      "format=\"binary\">\n";
  append_binary(out, offsets);
  out +=
      "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">\n";
  append_binary(out, std::vector<std::uint8_t>(mesh.element_count(), 9));  // VTK_QUAD
}

// The same, as text.
void append_text_geometry(std::string& out, const StructuredMesh& mesh,
                          const std::vector<double>& x, const std::vector<double>& y, int digits) {
  out += "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    append(out, x[n], digits);
    out += ' ';
    append(out, y[n], digits);
    out += " 0\n";
  }
  out +=
      "        </DataArray>\n      </Points>\n      <Cells>\n"
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const auto nd = mesh.element_nodes(e);
    for (int q = 0; q < 4; ++q) {
      append(out, static_cast<long long>(nd[std::size_t(q)]));
      out += q < 3 ? ' ' : '\n';
    }
  }
  out +=
      "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
      "format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    append(out, static_cast<long long>(4 * (e + 1)));
    out += '\n';
  }
  out +=
      "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
      "format=\"ascii\">\n";
  for (std::size_t e = 0; e < mesh.element_count(); ++e) out += "9\n";  // VTK_QUAD
}

}  // namespace

std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                     const std::vector<VtuArray>& cell_data, VtuEncoding encoding, int digits) {
  // The data arrays are formatted apart, on the threads of the run (the text of a fine mesh's
  // snapshot is millions of numbers), then joined in their order: the same file for any number
  // of threads.
  const std::size_t arrays = point_data.size() + cell_data.size();
  std::vector<std::string> text(arrays);
#pragma omp parallel for schedule(dynamic) if (arrays > 1 && mesh.element_count() >= 4096)
  for (std::size_t k = 0; k < arrays; ++k)
    write_array(text[k], k < point_data.size() ? point_data[k] : cell_data[k - point_data.size()],
                encoding, digits);
  std::string out;
  std::size_t size = std::size_t(64) * (mesh.node_count() + mesh.element_count());
  for (const std::string& t : text) size += t.size();
  out.reserve(size);
  out +=
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <UnstructuredGrid>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(mesh.node_count()) +
         "\" NumberOfCells=\"" + std::to_string(mesh.element_count()) + "\">\n      <PointData>\n";
  for (std::size_t k = 0; k < point_data.size(); ++k) out += text[k];
  out += "      </PointData>\n      <CellData>\n";
  for (std::size_t k = point_data.size(); k < arrays; ++k) out += text[k];
  out += "      </CellData>\n      <Points>\n";
  if (encoding == VtuEncoding::binary)
    append_binary_geometry(out, mesh, x, y);
  else
    append_text_geometry(out, mesh, x, y, digits);
  out += "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

void write_vtu(const std::filesystem::path& file, const StructuredMesh& mesh,
               const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<VtuArray>& point_data, const std::vector<VtuArray>& cell_data,
               VtuEncoding encoding, int digits) {
  write_file_atomically(file, make_vtu(mesh, x, y, point_data, cell_data, encoding, digits));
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
