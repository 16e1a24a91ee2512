#include "mesh/grid_quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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

namespace {

double distance(const StructuredMesh& m, std::size_t a, std::size_t b) {
  return std::hypot(m.x[a] - m.x[b], m.y[a] - m.y[b]);
}

// Smallest inter-nodal distance of the element with nodes n (model.md 2.6).
double cell_size(const StructuredMesh& m, const std::array<std::size_t, 4>& n) {
  return std::min({distance(m, n[0], n[1]), distance(m, n[1], n[2]), distance(m, n[2], n[3]),
                   distance(m, n[3], n[0]), distance(m, n[0], n[2]), distance(m, n[1], n[3])});
}

// Smallest corner angle of the element with nodes n, degrees; negative when a corner turns the
// wrong way (the inverted corners of measure_grid_quality).
double smallest_corner_angle_deg(const StructuredMesh& m, const std::array<std::size_t, 4>& n,
                                 double area) {
  double smallest = 180.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t prev = n[(k + 3) % 4], here = n[k], next = n[(k + 1) % 4];
    const double ax = m.x[next] - m.x[here], ay = m.y[next] - m.y[here];
    const double bx = m.x[prev] - m.x[here], by = m.y[prev] - m.y[here];
    const double corner = ax * by - bx * ay;  // twice the corner triangle's area, sense of (3.71)
    if (corner < -1e-12 * std::abs(area)) return -1.0;
    smallest = std::min(smallest,
                        std::atan2(std::abs(corner), ax * bx + ay * by) * 180.0 / std::numbers::pi);
  }
  return smallest;
}

std::string cell_name(int i, int j) {
  return "element (" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

}  // namespace

GridCellCheck check_grid_cells(const StructuredMesh& mesh) {
  GridCellCheck c;
  c.smallest_size = std::numeric_limits<double>::infinity();
  double total_area = 0.0;
  for (int j = 0; j < mesh.jmax; ++j)
    for (int i = 0; i < mesh.imax; ++i) {
      const auto n = mesh.element_nodes(i, j);
      const double area = element_area(mesh, i, j);
      const double size = cell_size(mesh, n);
      total_area += area;
      if (size < c.smallest_size) {
        c.smallest_size = size;
        c.smallest_i = i;
        c.smallest_j = j;
      }
      const double angle = smallest_corner_angle_deg(mesh, n, area);
      if (!(area > 0.0) || angle < 0.0) {
        if (c.inverted_cells++ == 0) {
          c.inverted_i = i;
          c.inverted_j = j;
        }
      } else if (angle < c.smallest_angle_deg) {
        c.smallest_angle_deg = angle;
        c.angle_i = i;
        c.angle_j = j;
      }
    }
  const std::size_t cells = mesh.element_count();
  if (cells == 0) c.smallest_size = 0.0;
  c.mean_size = cells > 0 ? std::sqrt(std::max(total_area, 0.0) / double(cells)) : 0.0;
  return c;
}

std::string GridCellCheck::problem() const {
  if (inverted_cells > 0)
    return std::to_string(inverted_cells) + " inverted cell(s), the first " +
           cell_name(inverted_i, inverted_j) + " (area <= 0 or a corner turning the wrong way)";
  if (too_small())
    return "the smallest cell, " + cell_name(smallest_i, smallest_j) + ", is " +
           short_number(smallest_size) + " m, " + short_number(smallest_size / mean_size) +
           " of the mean cell size " + short_number(mean_size) + " m (at least " +
           short_number(kMinCellSizeRatio) + " is needed, model.md 6.1)";
  if (too_sharp())
    return "the cell " + cell_name(angle_i, angle_j) + " is nearly degenerate: a corner angle of " +
           short_number(smallest_angle_deg) + " deg (at least " + short_number(kMinCornerAngleDeg) +
           " deg is needed, model.md 6.1)";
  return "";
}

}  // namespace wheelsoil
