#include "output/vtu_writer.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <sstream>
#include <stdexcept>

#include "output/base64.hpp"
#include "output/number_text.hpp"
#include "output/output_files.hpp"
#include "output/raw_vtu_stream.hpp"

namespace wheelsoil {

namespace {

static_assert(std::endian::native == std::endian::little,
              "binary .vtu files are written LittleEndian, in the machine's own order");

// One binary data block: base64 of the UInt64 byte count followed by the values.
template <class T>
void append_binary(std::string& out, std::span<const T> values) {
  const std::uint64_t bytes = values.size() * sizeof(T);
  unsigned char count[sizeof bytes];
  std::memcpy(count, &bytes, sizeof bytes);
  append_base64(out, count,
                {reinterpret_cast<const unsigned char*>(values.data()), std::size_t(bytes)});
  out += '\n';
}
template <class T>
void append_binary(std::string& out, const std::vector<T>& values) {
  append_binary(out, std::span<const T>(values));
}

// The format attribute of the text and binary encodings' arrays.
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
        append_number(out, static_cast<long long>(a.values[k]));
      else
        append_number(out, a.values[k], digits);
      out += (k + 1) % std::size_t(a.components) == 0 ? '\n' : ' ';
    }
  }
  out += "        </DataArray>\n";
}

// The points (x, y, 0) of `mesh` into `xyz`, interleaved as VTK's Points array holds them.
void interleave_points(const StructuredMesh& mesh, const std::vector<double>& x,
                       const std::vector<double>& y, std::vector<double>& xyz) {
  xyz.resize(3 * mesh.node_count());
  vtu_vector_of(x.data(), y.data())(0, mesh.node_count(), xyz.data());
}

// Array k of the point arrays followed by the cell arrays.
const VtuArray& array_at(const std::vector<VtuArray>& point_data,
                         const std::vector<VtuArray>& cell_data, std::size_t k) {
  return k < point_data.size() ? point_data[k] : cell_data[k - point_data.size()];
}

// The points (x, y, 0); `points`: room for the binary values.
void append_points(std::string& out, const StructuredMesh& mesh, const std::vector<double>& x,
                   const std::vector<double>& y, VtuEncoding encoding, int digits,
                   std::vector<double>& points) {
  out += "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"";
  out += format_name(encoding);
  out += "\">\n";
  if (encoding == VtuEncoding::binary) {
    interleave_points(mesh, x, y, points);
    append_binary(out, points);
  } else {
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      append_number(out, x[n], digits);
      out += ' ';
      append_number(out, y[n], digits);
      out += " 0\n";
    }
  }
  out += "        </DataArray>\n";
}

// The connectivity (four nodes a cell), the offsets and the VTK_QUAD types of `mesh`.
struct CellArrays {
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
};
CellArrays cell_arrays(const StructuredMesh& mesh) {
  const std::size_t ne = mesh.element_count();
  CellArrays c;
  c.connectivity.reserve(4 * ne), c.offsets.reserve(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    for (std::size_t n : mesh.element_nodes(e)) c.connectivity.push_back(std::int64_t(n));
    c.offsets.push_back(std::int64_t(4 * (e + 1)));
  }
  c.types.assign(ne, 9);  // VTK_QUAD
  return c;
}

// The source of the values of `a`.
VtuArraySource source_of(const VtuArray& a) {
  const std::size_t components = std::size_t(std::max(a.components, 1));  // 0: refused below
  return {a.name, a.components, a.values.size() / components, a.type,
          [&a, components](std::size_t first, std::size_t count, double* out) {
            std::copy_n(a.values.data() + first * components, count * components, out);
          }};
}

// The raw file: the stream of the arrays' sources into a string.
std::string make_raw_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                         const std::vector<VtuArray>& cell_data) {
  std::vector<VtuArraySource> point_sources, cell_sources;
  for (const VtuArray& a : point_data) point_sources.push_back(source_of(a));
  for (const VtuArray& a : cell_data) cell_sources.push_back(source_of(a));
  const VtuArraySource points{"points", 3, mesh.node_count(), VtuType::float64,
                              vtu_vector_of(x.data(), y.data())};
  RawVtuRoom room;
  std::string file;
  stream_raw_vtu(mesh, points, point_sources, cell_sources, room,
                 [&file](std::string_view bytes) { file += bytes; });
  return file;
}

}  // namespace

std::string vtu_piece_head(const StructuredMesh& mesh) {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" +
         std::to_string(mesh.node_count()) + "\" NumberOfCells=\"" +
         std::to_string(mesh.element_count()) + "\">\n      <PointData>\n";
}

const char* vtk_type_name(VtuType type) {
  return type == VtuType::int32 ? "Int32" : "Float64";
}

std::function<void(std::size_t, std::size_t, double*)> vtu_vector_of(const double* x,
                                                                     const double* y) {
  return [x, y](std::size_t first, std::size_t count, double* out) {
    for (std::size_t n = first; n < first + count; ++n, out += 3)
      out[0] = x[n], out[1] = y[n], out[2] = 0.0;
  };
}

void fill_vtu_array(const VtuArraySource& a, VtuArray& values) {
  values.name = a.name, values.components = a.components, values.type = a.type;
  values.values.resize(a.tuples * std::size_t(a.components));
  a.fill(0, a.tuples, values.values.data());
}

std::string make_vtu_cells(const StructuredMesh& mesh, VtuEncoding encoding) {
  const std::size_t ne = mesh.element_count();
  if (encoding == VtuEncoding::raw)
    throw std::logic_error("make_vtu_cells: a raw file's cells are streamed with it");
  std::string out = "      <Cells>\n";
  const char* format = format_name(encoding);
  out += std::string("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"") + format +
         "\">\n";
  if (encoding == VtuEncoding::binary) {
    const CellArrays c = cell_arrays(mesh);
    append_binary(out, c.connectivity);
    out += std::string(
               "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
               "format=\"") +
           format + "\">\n";
    append_binary(out, c.offsets);
    out += std::string(
               "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
               "format=\"") +
           format + "\">\n";
    append_binary(out, c.types);
  } else {
    for (std::size_t e = 0; e < ne; ++e) {
      const auto nd = mesh.element_nodes(e);
      for (int q = 0; q < 4; ++q) {
        append_number(out, static_cast<long long>(nd[std::size_t(q)]));
        out += q < 3 ? ' ' : '\n';
      }
    }
    out += std::string(
               "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
               "format=\"") +
           format + "\">\n";
    for (std::size_t e = 0; e < ne; ++e) {
      append_number(out, static_cast<long long>(4 * (e + 1)));
      out += '\n';
    }
    out += std::string(
               "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
               "format=\"") +
           format + "\">\n";
    for (std::size_t e = 0; e < ne; ++e) out += "9\n";  // VTK_QUAD
  }
  out += "        </DataArray>\n      </Cells>\n";
  return out;
}

std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                     const std::vector<VtuArray>& cell_data, VtuEncoding encoding, int digits) {
  if (encoding == VtuEncoding::raw) return make_raw_vtu(mesh, x, y, point_data, cell_data);
  return make_vtu(mesh, x, y, point_data, cell_data, encoding, digits,
                  make_vtu_cells(mesh, encoding));
}

std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                     const std::vector<VtuArray>& cell_data, VtuEncoding encoding, int digits,
                     const std::string& cells) {
  VtuText text;
  make_vtu(mesh, x, y, point_data, cell_data, encoding, digits, cells, text);
  return text.joined();
}

std::string VtuText::joined() const {
  std::size_t size = 0;
  for (std::string_view p : pieces_) size += p.size();
  std::string out;
  out.reserve(size);
  for (std::string_view p : pieces_) out += p;
  return out;
}

void make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
              const std::vector<double>& y, const std::vector<VtuArray>& point_data,
              const std::vector<VtuArray>& cell_data, VtuEncoding encoding, int digits,
              const std::string& cells, VtuText& text) {
  if (encoding == VtuEncoding::raw)
    throw std::logic_error("make_vtu: a raw file is streamed (stream_raw_vtu), not made in pieces");
  // The data arrays are formatted apart, on the threads of the run (the text of a fine mesh's
  // snapshot is millions of numbers), each into its own string: the same file for any number
  // of threads.
  const std::size_t arrays = point_data.size() + cell_data.size();
  text.arrays_.resize(arrays);
#pragma omp parallel for schedule(dynamic) if (arrays > 1 && mesh.element_count() >= 4096)
  for (std::size_t k = 0; k < arrays; ++k) {
    text.arrays_[k].clear();  // keeps its capacity
    write_array(text.arrays_[k], array_at(point_data, cell_data, k), encoding, digits);
  }
  text.head_ = vtu_piece_head(mesh);
  text.between_ = "      </PointData>\n      <CellData>\n";
  text.points_ = "      </CellData>\n      <Points>\n";
  append_points(text.points_, mesh, x, y, encoding, digits, text.xyz_);
  text.points_ += "      </Points>\n";
  text.tail_ = "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  std::vector<std::string_view>& p = text.pieces_;
  p.clear();
  p.push_back(text.head_);
  for (std::size_t k = 0; k < point_data.size(); ++k) p.push_back(text.arrays_[k]);
  p.push_back(text.between_);
  for (std::size_t k = point_data.size(); k < arrays; ++k) p.push_back(text.arrays_[k]);
  p.push_back(text.points_);
  p.push_back(cells);
  p.push_back(text.tail_);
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
