#include "output/raw_vtu_stream.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace wheelsoil {

namespace {

static_assert(std::endian::native == std::endian::little,
              "raw .vtu files are written LittleEndian, in the machine's own order");

using Write = std::function<void(std::string_view)>;

std::size_t value_bytes(VtuType type) {
  return type == VtuType::int32 ? sizeof(std::int32_t) : sizeof(double);
}

// The bytes of a block of the appended data: its count, then its values.
std::uint64_t block_bytes(const VtuArraySource& a) {
  return sizeof(std::uint64_t) + a.tuples * std::size_t(a.components) * value_bytes(a.type);
}

// The element of an array whose block starts `offset` bytes into the appended data.
void append_appended_array(std::string& out, const char* type, const std::string* name,
                           int components, std::uint64_t offset) {
  out += "        <DataArray type=\"";
  out += type;
  out += '"';
  if (name) out += " Name=\"" + *name + '"';
  if (components > 1) out += " NumberOfComponents=\"" + std::to_string(components) + '"';
  out += " format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
}

void write_count(const Write& write, std::uint64_t bytes) {
  char count[sizeof bytes];
  std::memcpy(count, &bytes, sizeof bytes);
  write({count, sizeof count});
}

// Stores `v` as the `k`-th value of type T from `bytes` on (memcpy: the room holds chars).
template <class T>
void store(char* bytes, std::size_t k, T v) {
  std::memcpy(bytes + k * sizeof v, &v, sizeof v);
}

// The block of a source: its count, then its values a chunk of whole tuples at a time.
void stream_block(const VtuArraySource& a, std::vector<double>& values, std::vector<char>& bytes,
                  const Write& write) {
  const std::size_t components = std::size_t(a.components);
  if (values.size() < components) {  // a room smaller than a tuple grows to hold one
    values.resize(components);
    bytes.resize(std::max(bytes.size(), sizeof(std::int32_t) * components));
  }
  write_count(write, block_bytes(a) - sizeof(std::uint64_t));
  const std::size_t per_chunk = values.size() / components;
  for (std::size_t first = 0; first < a.tuples; first += per_chunk) {
    const std::size_t n = std::min(per_chunk, a.tuples - first), count = n * components;
    a.fill(first, n, values.data());
    if (a.type == VtuType::float64) {
      write({reinterpret_cast<const char*>(values.data()), count * sizeof(double)});
      continue;
    }
    for (std::size_t k = 0; k < count; ++k)
      store(bytes.data(), k, static_cast<std::int32_t>(values[k]));
    write({bytes.data(), count * sizeof(std::int32_t)});
  }
}

// A block of the cells: `tuples` tuples of `width` values of T, made a chunk of whole tuples at a
// time by make(first, count, out) into the room's bytes.
template <class T, class Make>
void stream_cell_block(std::size_t tuples, std::size_t width, Make make, std::vector<char>& bytes,
                       const Write& write) {
  write_count(write, tuples * width * sizeof(T));
  const std::size_t per_chunk = bytes.size() / (width * sizeof(T));
  for (std::size_t first = 0; first < tuples; first += per_chunk) {
    const std::size_t n = std::min(per_chunk, tuples - first);
    make(first, n, bytes.data());
    write({bytes.data(), n * width * sizeof(T)});
  }
}

// The VTK_QUAD cells of `mesh`: the connectivity (four nodes a cell), the offsets, the types.
void stream_cells(const StructuredMesh& mesh, std::vector<char>& bytes, const Write& write) {
  const std::size_t ne = mesh.element_count(), imax = std::size_t(mesh.imax);
  stream_cell_block<std::int64_t>(
      ne, 4,
      [&mesh, imax](std::size_t first, std::size_t count, char* out) {
        std::size_t i = first % imax, j = first / imax;
        for (std::size_t e = 0; e < count; ++e) {
          const std::array<std::size_t, 4> nodes = mesh.element_nodes(int(i), int(j));
          for (std::size_t q = 0; q < 4; ++q) store(out, 4 * e + q, std::int64_t(nodes[q]));
          if (++i == imax) i = 0, ++j;
        }
      },
      bytes, write);
  stream_cell_block<std::int64_t>(
      ne, 1,
      [](std::size_t first, std::size_t count, char* out) {
        for (std::size_t e = 0; e < count; ++e) store(out, e, std::int64_t(4 * (first + e + 1)));
      },
      bytes, write);
  constexpr std::uint8_t kVtkQuad = 9;
  stream_cell_block<std::uint8_t>(
      ne, 1, [](std::size_t, std::size_t count, char* out) { std::memset(out, kVtkQuad, count); },
      bytes, write);
}

void check_tuples(const VtuArraySource& a, std::size_t tuples, const char* of) {
  if (a.components < 1)
    throw std::logic_error("stream_raw_vtu: the array '" + a.name + "' has " +
                           std::to_string(a.components) + " components");
  if (a.tuples != tuples)
    throw std::logic_error("stream_raw_vtu: the array '" + a.name + "' has " +
                           std::to_string(a.tuples) + " tuples; the mesh has " +
                           std::to_string(tuples) + " " + of);
}

// The XML before the appended data: the arrays, then the points, then the three cell arrays,
// each with the offset of its block.
void make_head(const StructuredMesh& mesh, const std::vector<VtuArraySource>& point_data,
               const std::vector<VtuArraySource>& cell_data, const VtuArraySource& points,
               std::string& h) {
  h = vtu_piece_head(mesh);
  std::uint64_t offset = 0;
  for (const VtuArraySource& a : point_data) {
    append_appended_array(h, vtk_type_name(a.type), &a.name, a.components, offset);
    offset += block_bytes(a);
  }
  h += "      </PointData>\n      <CellData>\n";
  for (const VtuArraySource& a : cell_data) {
    append_appended_array(h, vtk_type_name(a.type), &a.name, a.components, offset);
    offset += block_bytes(a);
  }
  h += "      </CellData>\n      <Points>\n";
  append_appended_array(h, "Float64", nullptr, 3, offset);
  offset += block_bytes(points);
  h += "      </Points>\n      <Cells>\n";
  const std::uint64_t ne = mesh.element_count(), count = sizeof(std::uint64_t);
  const std::string names[] = {"connectivity", "offsets", "types"};
  const char* types[] = {"Int64", "Int64", "UInt8"};
  const std::uint64_t sizes[] = {count + 4 * ne * sizeof(std::int64_t),
                                 count + ne * sizeof(std::int64_t), count + ne};
  for (int c = 0; c < 3; ++c) {
    append_appended_array(h, types[c], &names[c], 1, offset);
    offset += sizes[c];
  }
  h += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   "
       "_";
}

}  // namespace

// The bytes hold a chunk of Int32 values, and at least one cell's connectivity (4 Int64).
RawVtuRoom::RawVtuRoom(std::size_t chunk_values)
    : values_(std::max<std::size_t>(chunk_values, 1)),
      bytes_(
          std::max<std::size_t>(sizeof(std::int32_t) * values_.size(), 4 * sizeof(std::int64_t))) {}

void stream_raw_vtu(const StructuredMesh& mesh, const VtuArraySource& points,
                    const std::vector<VtuArraySource>& point_data,
                    const std::vector<VtuArraySource>& cell_data, RawVtuRoom& room,
                    const Write& write) {
  const std::size_t nn = mesh.node_count(), ne = mesh.element_count();
  check_tuples(points, nn, "nodes");
  if (points.components != 3) throw std::logic_error("stream_raw_vtu: points have 3 components");
  for (const VtuArraySource& a : point_data) check_tuples(a, nn, "nodes");
  for (const VtuArraySource& a : cell_data) check_tuples(a, ne, "cells");
  make_head(mesh, point_data, cell_data, points, room.head_);
  write(room.head_);
  for (const VtuArraySource& a : point_data) stream_block(a, room.values_, room.bytes_, write);
  for (const VtuArraySource& a : cell_data) stream_block(a, room.values_, room.bytes_, write);
  stream_block(points, room.values_, room.bytes_, write);
  stream_cells(mesh, room.bytes_, write);
  write("\n  </AppendedData>\n</VTKFile>\n");
}

}  // namespace wheelsoil
