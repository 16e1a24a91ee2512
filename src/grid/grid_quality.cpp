#include "grid/grid_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace wheelsoil {

double element_area(const StructuredMesh& mesh, int i, int j) {
  const auto n = mesh.element_nodes(i, j);
  const auto& x = mesh.x;
  const auto& y = mesh.y;
  return 0.5 *
         ((x[n[2]] - x[n[0]]) * (y[n[3]] - y[n[1]]) - (x[n[3]] - x[n[1]]) * (y[n[2]] - y[n[0]]));
}

GridQuality measure_grid_quality(const StructuredMesh& mesh) {
  GridQuality q;
  double sum = 0.0;
  int count = 0;
  for (int j = 1; j < mesh.jmax; ++j)
    for (int i = 1; i < mesh.imax; ++i) {
      const double ax = mesh.x[mesh.node(i + 1, j)] - mesh.x[mesh.node(i - 1, j)];
      const double ay = mesh.y[mesh.node(i + 1, j)] - mesh.y[mesh.node(i - 1, j)];
      const double bx = mesh.x[mesh.node(i, j + 1)] - mesh.x[mesh.node(i, j - 1)];
      const double by = mesh.y[mesh.node(i, j + 1)] - mesh.y[mesh.node(i, j - 1)];
      const double angle =
          std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by) * 180.0 / std::numbers::pi;
      const double deviation = std::abs(90.0 - angle);
      q.max_orthogonality_deviation_deg = std::max(q.max_orthogonality_deviation_deg, deviation);
      sum += deviation;
      ++count;
    }
  if (count > 0) q.mean_orthogonality_deviation_deg = sum / count;

  q.min_cell_area = mesh.element_count() > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  for (int j = 0; j < mesh.jmax; ++j)
    for (int i = 0; i < mesh.imax; ++i) {
      const double area = element_area(mesh, i, j);
      q.min_cell_area = std::min(q.min_cell_area, area);
      const auto n = mesh.element_nodes(i, j);
      bool inverted = !(area > 0.0);
      for (int k = 0; k < 4 && !inverted; ++k) {
        const std::size_t prev = n[std::size_t((k + 3) % 4)], here = n[std::size_t(k)],
                          next = n[std::size_t((k + 1) % 4)];
        // Twice the signed area of the corner triangle (prev, here, next) in the sense of (3.71).
        const double corner = (mesh.x[next] - mesh.x[here]) * (mesh.y[prev] - mesh.y[here]) -
                              (mesh.x[prev] - mesh.x[here]) * (mesh.y[next] - mesh.y[here]);
        if (corner < -1e-12 * std::abs(area)) inverted = true;
      }
      if (inverted) ++q.inverted_cells;
    }
  return q;
}

}  // namespace wheelsoil
