#pragma once
// VTK XML unstructured grids (.vtu, ASCII) of a structured quadrilateral mesh and ParaView
// time collections (.pvd).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mesh/structured_mesh.hpp"

namespace wheelsoil {

struct VtuArray {
  std::string name;
  int components = 1;          // 1 (scalar), 3 (vector), 6 (symmetric tensor xx yy zz xy yz xz)
  std::vector<double> values;  // components * count values
};

// The .vtu text: points (x, y, 0), VTK_QUAD cells of `mesh`, the given point and cell arrays.
std::string make_vtu(const StructuredMesh& mesh, const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<VtuArray>& point_data, const std::vector<VtuArray>& cell_data);

// The .pvd text listing (time, file relative to the .pvd) pairs.
std::string make_pvd(const std::vector<std::pair<double, std::string>>& entries);

}  // namespace wheelsoil
