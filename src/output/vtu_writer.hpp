#pragma once
// VTK XML unstructured grids (.vtu, ASCII) of a structured quadrilateral mesh and ParaView
// time collections (.pvd). The one writer of .vtu files: the field snapshots of a run and the
// grid of `wheelsoil grid`.
#include <filesystem>
#include <string>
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

// Significant digits of the floating-point numbers of a .vtu file. The precision is a parameter
// of the writer because its two uses need different ones.
namespace vtu_digits {
// A grid written by `wheelsoil grid` is an input of later runs: 17 significant digits are what
// any double needs to be read back bit for bit.
inline constexpr int round_trip = 17;
// Field snapshots are for looking at in ParaView: 10 digits are far finer than any plot and keep
// the (many, large) snapshot files about a third smaller.
inline constexpr int display = 10;
}  // namespace vtu_digits

// The .vtu text: points (x, y, 0), VTK_QUAD cells of `mesh`, the given point and cell arrays, with
// `digits` significant digits.
std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x,
                     const std::vector<double>& y, const std::vector<VtuArray>& point_data,
                     const std::vector<VtuArray>& cell_data, int digits);

// Writes make_vtu(...) to `file` atomically (write_file_atomically: a reader, or a crash, never
// sees half a file; a previous file stays whole when writing fails). Throws std::runtime_error or
// std::filesystem::filesystem_error when the file cannot be written.
void write_vtu(const std::filesystem::path& file, const StructuredMesh& mesh,
               const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<VtuArray>& point_data, const std::vector<VtuArray>& cell_data,
               int digits);

// The .pvd text listing (time, file relative to the .pvd) pairs.
std::string make_pvd(const std::vector<std::pair<double, std::string>>& entries);

}  // namespace wheelsoil
