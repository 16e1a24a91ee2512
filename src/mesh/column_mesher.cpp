#include "mesh/column_mesher.hpp"

#include <stdexcept>
#include <string>

namespace wheelsoil {

ColumnMesher::ColumnMesher(double length, double depth, int nodes_x, int nodes_y, double packing_y, Surface surface)
    : length_(length), depth_(depth), imax_(nodes_x - 1), jmax_(nodes_y - 1), surface_(std::move(surface)) {
  if (nodes_x < 2 || nodes_y < 2)
    throw std::invalid_argument("a grid needs at least 2 grid lines in each direction, got " +
                                std::to_string(nodes_x) + " x " + std::to_string(nodes_y));
  if (!(length > 0.0) || !(depth > 0.0)) throw std::invalid_argument("domain length and depth must be positive");
  for (int j = 0; j <= jmax_; ++j) flat_y_.push_back(depth * packing_fraction(j, jmax_, packing_y));
}

void ColumnMesher::column(long long k, double* xs, double* ys) const {
  const double xk = x(k), ys_k = surface_y(xk);
  for (int j = 0; j <= jmax_; ++j) {
    xs[j] = xk;
    // On a flat surface exactly the rectangle's depth eta_j (the second term is 0).
    ys[j] = flat_y_[std::size_t(j)] + ys_k * (1.0 - flat_y_[std::size_t(j)] / depth_);
  }
}

StructuredMesh ColumnMesher::window() const {
  StructuredMesh mesh;
  mesh.imax = imax_;
  mesh.jmax = jmax_;
  mesh.x.resize(mesh.node_count());
  mesh.y.resize(mesh.node_count());
  std::vector<double> xs(std::size_t(jmax_ + 1)), ys(std::size_t(jmax_ + 1));
  for (int i = 0; i <= imax_; ++i) {
    column(i, xs.data(), ys.data());
    for (int j = 0; j <= jmax_; ++j) mesh.x[mesh.node(i, j)] = xs[std::size_t(j)], mesh.y[mesh.node(i, j)] = ys[std::size_t(j)];
  }
  return mesh;
}

SurfaceProfile ColumnMesher::runway(long long last) const {
  std::vector<double> xs, ys;
  xs.reserve(std::size_t(last + 1)), ys.reserve(std::size_t(last + 1));
  for (long long k = 0; k <= last; ++k) xs.push_back(x(k)), ys.push_back(surface_y(x(k)));
  return SurfaceProfile(std::move(xs), std::move(ys));
}

}  // namespace wheelsoil
