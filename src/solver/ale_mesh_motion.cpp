#include "solver/ale_mesh_motion.hpp"

#include <algorithm>
#include <cstddef>
#include <cmath>

namespace wheelsoil {

AleMeshMotion::AleMeshMotion(const StructuredMesh& initial, AleSettings settings)
    : imax_(initial.imax), jmax_(initial.jmax), settings_(settings) {
  x0_.resize(std::size_t(imax_ + 1));
  for (int i = 0; i <= imax_; ++i) x0_[std::size_t(i)] = initial.x[initial.node(i, 0)];
  fraction_.assign(std::size_t(jmax_ + 1), 0.0);
  for (int j = 0; j <= jmax_; ++j) {
    double sum = 0.0;
    for (int i = 0; i <= imax_; ++i) {
      const double top = initial.y[initial.node(i, 0)], bottom = initial.y[initial.node(i, jmax_)];
      sum += (initial.y[initial.node(i, j)] - top) / (bottom - top);
    }
    fraction_[std::size_t(j)] = sum / double(imax_ + 1);
  }
  cap_.assign(initial.node_count(), 0.0);
  shortest_.assign(initial.node_count(), 0.0);
  tx_.assign(initial.node_count(), 0.0), ty_.assign(initial.node_count(), 0.0);
  // The Laplacian's weights: the inverse initial distances to the four neighbours, normalised, so
  // that the initial grid (a tensor product of graded lines) is its fixed point.
  weights_.assign(initial.node_count(), Weights{});
  for (int j = 1; j < jmax_; ++j)
    for (int i = 1; i < imax_; ++i) weights_[initial.node(i, j)] = laplacian_weights(initial, i, j);
  mark_remapped(initial.x, initial.y);
}

AleMeshMotion::Weights AleMeshMotion::laplacian_weights(const StructuredMesh& initial, int i, int j) {
  const std::size_t n = initial.node(i, j);
  auto inverse = [&](std::size_t m) { return 1.0 / std::hypot(initial.x[m] - initial.x[n], initial.y[m] - initial.y[n]); };
  Weights w{inverse(n - 1), inverse(n + 1), inverse(initial.node(i, j - 1)), inverse(initial.node(i, j + 1))};
  const double sum = w.left + w.right + w.up + w.down;
  return {w.left / sum, w.right / sum, w.up / sum, w.down / sum};
}

void AleMeshMotion::shift_window(const StructuredMesh& reference) {
  // Per node: the positions of the last remap and the Laplacian's weights move with their column;
  // the entering column was last "remapped" at its reference positions, and the old front column,
  // now inside, takes the weights of its reference neighbours.
  auto shift = [](auto& v) {
    if (v.size() > 1) std::copy(v.begin() + 1, v.end(), v.begin());
  };
  shift(last_x_), shift(last_y_), shift(weights_);
  for (int j = 0; j <= jmax_; ++j) {
    const std::size_t n = reference.node(imax_, j);
    last_x_[n] = reference.x[n], last_y_[n] = reference.y[n];
    weights_[n] = Weights{};
    if (j > 0 && j < jmax_) weights_[reference.node(imax_ - 1, j)] = laplacian_weights(reference, imax_ - 1, j);
  }
  for (int i = 0; i <= imax_; ++i) x0_[std::size_t(i)] = reference.x[reference.node(i, 0)];
  shortest_edges(last_x_, last_y_);
  for (std::size_t n = 0; n < shortest_.size(); ++n) {
    const double l = settings_.trigger_move * shortest_[n];
    trigger2_[n] = l * l;
  }
}

void AleMeshMotion::shortest_edges(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t row = std::size_t(imax_ + 1);
  std::fill(shortest_.begin(), shortest_.end(), 1e300);
  for (int j = 0; j < jmax_; ++j)
    for (int i = 0; i < imax_; ++i) {
      const std::size_t n[4] = {std::size_t(j) * row + std::size_t(i), std::size_t(j) * row + std::size_t(i) + 1,
                                std::size_t(j + 1) * row + std::size_t(i) + 1, std::size_t(j + 1) * row + std::size_t(i)};
      double shortest2 = 1e300;
      for (int k = 0; k < 4; ++k) {
        const std::size_t a = n[k], b = n[(k + 1) % 4];
        const double dx = x[b] - x[a], dy = y[b] - y[a];
        shortest2 = std::min(shortest2, dx * dx + dy * dy);
      }
      const double shortest = std::sqrt(shortest2);
      for (std::size_t a : n) shortest_[a] = std::min(shortest_[a], shortest);
    }
}

void AleMeshMotion::mark_remapped(const std::vector<double>& x, const std::vector<double>& y) {
  last_x_ = x, last_y_ = y;
  shortest_edges(x, y);
  trigger2_.resize(shortest_.size());
  for (std::size_t n = 0; n < shortest_.size(); ++n) {
    const double l = settings_.trigger_move * shortest_[n];
    trigger2_[n] = l * l;
  }
}

bool AleMeshMotion::moved_beyond_trigger(const double* x, const double* y) const {
  if (!(settings_.trigger_move > 0.0)) return false;
  for (std::size_t n = 0; n < last_x_.size(); ++n) {
    const double dx = x[n] - last_x_[n], dy = y[n] - last_y_[n];
    if (dx * dx + dy * dy > trigger2_[n]) return true;
  }
  return false;
}

void AleMeshMotion::relocate_surface(const std::vector<SurfaceNodeRule>& surface,
                                     std::vector<double>& x, std::vector<double>& y) const {
  // One after the other, each along the chord of its neighbours as they are by then: the area
  // under the polygon, linear in one node's coordinates, does not change along that chord.
  for (int i = 1; i < imax_; ++i) {
    if (surface[std::size_t(i)] == SurfaceNodeRule::held) continue;
    const std::size_t n = std::size_t(i);
    const double dx = x[n + 1] - x[n - 1], dy = y[n + 1] - y[n - 1];
    const double chord = std::hypot(dx, dy);
    if (!(chord > 0.0)) continue;
    // The arc lengths to the neighbours in the initial grid's proportion: the node at the
    // fraction w of the way along the surface from its rear to its front neighbour.
    const double rear = std::hypot(x[n] - x[n - 1], y[n] - y[n - 1]);
    const double front = std::hypot(x[n + 1] - x[n], y[n + 1] - y[n]);
    const double w = (x0_[n] - x0_[n - 1]) / (x0_[n + 1] - x0_[n - 1]);
    const double t = std::clamp(w * (rear + front) - rear, -cap_[n], cap_[n]);  // along the unit chord
    x[n] += t * dx / chord, y[n] += t * dy / chord;
  }
}

void AleMeshMotion::relocate(const std::vector<SurfaceNodeRule>& surface, std::vector<double>& x,
                             std::vector<double>& y) {
  const std::size_t row = std::size_t(imax_ + 1);
  // The caps from the current mesh: max_move of the shortest edge of each node's elements.
  shortest_edges(x, y);
  for (std::size_t n = 0; n < cap_.size(); ++n) cap_[n] = settings_.max_move * shortest_[n];
  relocate_surface(surface, x, y);
  // The interior's targets from the positions after the surface's relocation (Jacobi), then the
  // capped moves.
  for (int j = 1; j < jmax_; ++j)
    for (int i = 1; i < imax_; ++i) {
      const std::size_t n = std::size_t(j) * row + std::size_t(i);
      if (settings_.smoother == AleSmoother::columns) {
        const std::size_t top = std::size_t(i), bottom = std::size_t(jmax_) * row + std::size_t(i);
        const double s = fraction_[std::size_t(j)];
        tx_[n] = (1.0 - s) * x[top] + s * x[bottom], ty_[n] = (1.0 - s) * y[top] + s * y[bottom];
      } else {
        const Weights& w = weights_[n];
        tx_[n] = w.left * x[n - 1] + w.right * x[n + 1] + w.up * x[n - row] + w.down * x[n + row];
        ty_[n] = w.left * y[n - 1] + w.right * y[n + 1] + w.up * y[n - row] + w.down * y[n + row];
      }
    }
  for (int j = 1; j < jmax_; ++j)
    for (int i = 1; i < imax_; ++i) {
      const std::size_t n = std::size_t(j) * row + std::size_t(i);
      const double dx = tx_[n] - x[n], dy = ty_[n] - y[n], d = std::sqrt(dx * dx + dy * dy);
      if (d < kSmallestMove * shortest_[n]) continue;  // close enough: the elements stay as they are
      const double scale = d > cap_[n] ? cap_[n] / d : 1.0;
      x[n] += scale * dx, y[n] += scale * dy;
    }
}

}  // namespace wheelsoil
