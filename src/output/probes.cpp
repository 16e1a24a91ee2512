#include "output/probes.hpp"

#include "output/history.hpp"
#include "output/number_text.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wheelsoil {

std::size_t locate_element(const StructuredMesh& mesh, double x, double y) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const auto nd = mesh.element_nodes(e);
    bool inside = true;
    double xc = 0.0, yc = 0.0;
    for (int k = 0; k < 4; ++k) {
      const std::size_t a = nd[std::size_t(k)], b = nd[std::size_t((k + 1) % 4)];
      // Positive-area orientation: the interior is where this cross product is >= 0.
      const double cross = (mesh.x[b] - mesh.x[a]) * (y - mesh.y[a]) - (mesh.y[b] - mesh.y[a]) * (x - mesh.x[a]);
      if (cross < 0.0) inside = false;
      xc += 0.25 * mesh.x[a], yc += 0.25 * mesh.y[a];
    }
    if (inside) return e;
    const double d = std::hypot(x - xc, y - yc);
    if (d < best_d) best_d = d, best = e;
  }
  return best;
}

ProbeWriter::ProbeWriter(const SoilModel& soil, const std::vector<std::array<double, 2>>& probes) {
  const StructuredMesh& mesh = soil.mesh();
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    xmin = std::min(xmin, mesh.x[n]), xmax = std::max(xmax, mesh.x[n]);
    ymin = std::min(ymin, mesh.y[n]), ymax = std::max(ymax, mesh.y[n]);
  }
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const double x = probes[p][0], y = probes[p][1];
    if (x < xmin || x > xmax || y < ymin || y > ymax)
      throw std::invalid_argument("probe " + std::to_string(p) + " at (" + std::to_string(x) + ", " +
                                  std::to_string(y) + ") m lies outside the soil domain");
    std::size_t node = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      const double d = std::hypot(mesh.x[n] - x, mesh.y[n] - y);
      if (d < best) best = d, node = n;
    }
    probes_.push_back({x, y, node, locate_element(mesh, x, y), mesh.x[node]});
  }
}

ProbeWriter::~ProbeWriter() {
  if (file_) std::fclose(file_);
}

void ProbeWriter::open(const std::filesystem::path& file, long offset) {
  if (probes_.empty()) return;
  file_ = open_csv(file, "time,probe,x,y,ux,uy,vx,vy,sxx,syy,sxy", offset);
}

long ProbeWriter::position() {
  if (!file_) return -1;
  std::fflush(file_);
  return std::ftell(file_);
}

void ProbeWriter::write(const SoilModel& soil, double time) {
  if (!file_) return;
  const NodalState& s = soil.nodes();
  row_.clear();  // keeps its capacity
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    const Probe& q = probes_[p];
    append_number(row_, time, 9);
    row_ += ',';
    append_number(row_, (long long)p);
    // A window that follows the wheel carries its probes with it: their runway x grows.
    const double x = q.x + (soil.mesh().x[q.node] - q.node_x0);
    for (double v : {x, q.y, s.ux[q.node], s.uy[q.node], s.vx[q.node], s.vy[q.node], soil.sxx()[q.element],
                     soil.syy()[q.element], soil.sxy()[q.element]}) {
      row_ += ',';
      append_number(row_, v, 9);
    }
    row_ += '\n';
  }
  std::fwrite(row_.data(), 1, row_.size(), file_);
}

void ProbeWriter::flush() {
  if (file_) std::fflush(file_);
}

}  // namespace wheelsoil
