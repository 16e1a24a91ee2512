#pragma once
// The undisturbed soil surface y0(x): the initial positions of the surface nodes (j = 0),
// interpolated linearly between them. Sinkage and the touch-down point are measured from it.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "mesh/structured_mesh.hpp"

namespace wheelsoil {

class SurfaceProfile {
 public:
  explicit SurfaceProfile(const StructuredMesh& mesh) {
    for (int i = 0; i <= mesh.imax; ++i) {
      x_.push_back(mesh.x[mesh.node(i, 0)]);
      y_.push_back(mesh.y[mesh.node(i, 0)]);
    }
  }
  // Surface nodes at x (ascending) and y.
  SurfaceProfile(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {}
  // y0 at x; the end values beyond the ends.
  double y_at(double x) const {
    if (x <= x_.front()) return y_.front();
    if (x >= x_.back()) return y_.back();
    const auto it = std::upper_bound(x_.begin(), x_.end(), x);
    const std::size_t k = std::size_t(it - x_.begin());
    const double s = (x - x_[k - 1]) / (x_[k] - x_[k - 1]);
    return y_[k - 1] + s * (y_[k] - y_[k - 1]);
  }
  std::size_t size() const { return x_.size(); }
  double x(std::size_t i) const { return x_[i]; }
  double y(std::size_t i) const { return y_[i]; }
  double front() const { return x_.back(); }  // largest x (the end the wheel travels towards)
  double rear() const { return x_.front(); }

 private:
  std::vector<double> x_, y_;
};

}  // namespace wheelsoil
