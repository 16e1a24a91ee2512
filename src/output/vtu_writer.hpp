#pragma once
// VTK XML unstructured grids (.vtu) of a structured quadrilateral mesh and ParaView time
// collections (.pvd). The one writer of .vtu files: the field snapshots of a run (raw or binary)
// and the grid of `wheelsoil grid` (text).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh/structured_mesh.hpp"

namespace wheelsoil {

// VTK type of a data array. Integer arrays hold whole numbers (grid indices) stored as doubles.
enum class VtuType { float64, int32 };

struct VtuArray {
  std::string name;
  int components = 1;          // 1 (scalar), 3 (vector), 6 (symmetric tensor xx yy zz xy yz xz)
  std::vector<double> values;  // components * count values
  VtuType type = VtuType::float64;
};

// A data array given by the function that makes its values rather than by the values:
// fill(first, count, out) writes the `components` values of each of the tuples first ..
// first + count - 1 to out, tuple after tuple. A field snapshot's arrays are the soil's own
// arrays, interleaved or combined (the stress's six components from four arrays, the pressure
// from three): as sources, a raw file streams them (raw_vtu_stream.hpp) with no copy of the whole.
struct VtuArraySource {
  std::string name;
  int components = 1;
  std::size_t tuples = 0;  // nodes or cells
  VtuType type = VtuType::float64;
  std::function<void(std::size_t first, std::size_t count, double* out)> fill;
};

// The fill of a vector array (x[n], y[n], 0) from two arrays of a value a tuple: the points, a
// displacement, a velocity.
std::function<void(std::size_t first, std::size_t count, double* out)> vtu_vector_of(
    const double* x, const double* y);

// `a`'s values into `values` (its capacity reused): the array `a` stands for.
void fill_vtu_array(const VtuArraySource& a, VtuArray& values);

// How a .vtu file holds its numbers.
//  - text (format="ascii") with `digits` significant digits. A grid written by `wheelsoil grid`
//    is an input of later runs: 17 significant digits read back bit for bit (vtu_digits).
//  - binary (format="binary"): each array is base64 of its UInt64 byte count and its
//    little-endian values (VTK XML 1.0, header_type UInt64). It is exact, 10.7 bytes per number,
//    and about five times faster to write than 10-digit text; the file is well-formed XML.
//  - raw (format="appended", <AppendedData encoding="raw">): each array's UInt64 byte count and
//    its little-endian values, after the XML, as they lie in memory: exact, 8 bytes per number,
//    and nothing to encode (the file's pieces are the arrays themselves). The default of the
//    field snapshots, which are millions of numbers; VTK and ParaView read it. The bytes after
//    the XML make the file as a whole not well-formed XML: a plain XML parser reads only its
//    head (scripts/plot_run.py, read_vtu, shows how).
enum class VtuEncoding { text, binary, raw };
namespace vtu_digits {
inline constexpr int round_trip = 17;
}  // namespace vtu_digits

// The .vtu file: points (x, y, 0), VTK_QUAD cells of `mesh`, the given point and cell arrays;
// `digits` significant digits for text (unused for binary).
std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                     const std::vector<VtuArray>& cell_data, VtuEncoding encoding, int digits = 0);

// "Int32" or "Float64".
const char* vtk_type_name(VtuType type);
// The file's XML up to the opening of the point data, the same in every encoding.
std::string vtu_piece_head(const StructuredMesh& mesh);

// The <Cells> section of a text or binary .vtu file of `mesh` (connectivity, offsets, VTK_QUAD
// types). It is the same in every snapshot of a run: a writer of many files makes it once and
// passes it to the overloads below, which give the same file as the one above. A raw file has
// no such section to make: its cells are streamed with it (std::logic_error).
std::string make_vtu_cells(const StructuredMesh& mesh, VtuEncoding encoding);
std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                     const std::vector<VtuArray>& cell_data, VtuEncoding encoding, int digits,
                     const std::string& cells);

// The text of a .vtu file in pieces: the file is the pieces one after the other. A snapshot of a
// fine mesh is megabytes; its pieces are written to the file as they are (write_file_atomically),
// not joined into one more copy first, and a writer of many files keeps one VtuText, whose
// strings keep their capacity from one file to the next (no allocation, no fresh pages).
// Its pieces refer to its own strings and to the cells passed to make_vtu: it is neither copied
// nor moved. Text and binary only (std::logic_error for raw, which is streamed).
class VtuText {
 public:
  VtuText() = default;
  VtuText(const VtuText&) = delete;
  VtuText& operator=(const VtuText&) = delete;
  const std::vector<std::string_view>& pieces() const { return pieces_; }
  std::string joined() const;

 private:
  friend void make_vtu(const StructuredMesh&, const std::vector<double>&,
                       const std::vector<double>&, const std::vector<VtuArray>&,
                       const std::vector<VtuArray>&, VtuEncoding, int, const std::string&,
                       VtuText&);
  std::string head_, between_, points_, tail_;
  std::vector<std::string> arrays_;  // point arrays, then cell arrays
  std::vector<double> xyz_;          // the points (x, y, 0), before they are encoded
  std::vector<std::string_view> pieces_;
};
// The file of make_vtu(..., cells) into `text`; its pieces refer to `cells`, which must outlive
// their use.
void make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
              const std::vector<double>& y, const std::vector<VtuArray>& point_data,
              const std::vector<VtuArray>& cell_data, VtuEncoding encoding, int digits,
              const std::string& cells, VtuText& text);

// Writes make_vtu(...) to `file` atomically (write_file_atomically: a reader, or a crash, never
// sees half a file; a previous file stays whole when writing fails). Throws std::runtime_error or
// std::filesystem::filesystem_error when the file cannot be written.
void write_vtu(const std::filesystem::path& file, const StructuredMesh& mesh,
               const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<VtuArray>& point_data, const std::vector<VtuArray>& cell_data,
               VtuEncoding encoding, int digits = 0);

// The .pvd text listing (time, file relative to the .pvd) pairs.
std::string make_pvd(const std::vector<std::pair<double, std::string>>& entries);

}  // namespace wheelsoil
