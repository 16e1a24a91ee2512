#include "grid/orthogonal_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wheelsoil {

double PackingFunction::value(int i) const {
  return double(n) * packing_fraction(i, n, intensity);
}

double PackingFunction::first_difference(int i) const {
  return 0.5 * (value(i + 1) - value(i - 1));
}

double PackingFunction::second_difference(int i) const {
  return value(i + 1) - 2.0 * value(i) + value(i - 1);
}

OrthogonalGrid::OrthogonalGrid(GridDomain domain, int nodes_x, int nodes_y, double packing_x,
                               double packing_y)
    : domain_(std::move(domain)), f_{nodes_x - 1, packing_x}, g_{nodes_y - 1, packing_y} {
  if (nodes_x < 3 || nodes_y < 3)
    throw std::invalid_argument(
        "a generated grid needs at least 3 grid lines in each direction (one interior node), got " +
        std::to_string(nodes_x) + " x " + std::to_string(nodes_y));
  mesh_.imax = nodes_x - 1;
  mesh_.jmax = nodes_y - 1;
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  mesh_.x.assign(mesh_.node_count(), 0.0);
  mesh_.y.assign(mesh_.node_count(), 0.0);

  // Boundary nodes at the packing fractions of their curves (4.50)-(4.57).
  t_surface_.resize(std::size_t(imax) + 1);
  t_bottom_.resize(std::size_t(imax) + 1);
  t_rear_.resize(std::size_t(jmax) + 1);
  t_front_.resize(std::size_t(jmax) + 1);
  for (int i = 0; i <= imax; ++i)
    t_surface_[std::size_t(i)] = t_bottom_[std::size_t(i)] = f_.fraction(i);
  for (int j = 0; j <= jmax; ++j)
    t_rear_[std::size_t(j)] = t_front_[std::size_t(j)] = g_.fraction(j);
  t_surface_.front() = t_bottom_.front() = t_rear_.front() = t_front_.front() = 0.0;
  t_surface_.back() = t_bottom_.back() = t_rear_.back() = t_front_.back() = 1.0;

  // Transfinite interpolation with the packing fractions as blending variables; exact on the
  // sides because the corners match. With straight rear and front sides it is (4.58)-(4.59).
  const Point2 p00 = domain_.corner(0, 0), p10 = domain_.corner(1, 0);
  const Point2 p01 = domain_.corner(0, 1), p11 = domain_.corner(1, 1);
  for (int j = 0; j <= jmax; ++j) {
    const double eta = t_rear_[std::size_t(j)];
    const Point2 rear = domain_.side(Side::rear).point(eta);
    const Point2 front = domain_.side(Side::front).point(eta);
    for (int i = 0; i <= imax; ++i) {
      const double xi = t_surface_[std::size_t(i)];
      const Point2 surface = domain_.side(Side::surface).point(xi);
      const Point2 bottom = domain_.side(Side::bottom).point(xi);
      Point2 p = (1.0 - eta) * surface + eta * bottom + (1.0 - xi) * rear + xi * front -
                 ((1.0 - xi) * (1.0 - eta) * p00 + xi * (1.0 - eta) * p10 + (1.0 - xi) * eta * p01 +
                  xi * eta * p11);
      if (j == 0) p = surface;
      if (j == jmax) p = bottom;
      if (i == 0 && j > 0 && j < jmax) p = rear;
      if (i == imax && j > 0 && j < jmax) p = front;
      mesh_.x[mesh_.node(i, j)] = p.x;
      mesh_.y[mesh_.node(i, j)] = p.y;
    }
  }
}

double OrthogonalGrid::delta(int i, int j, double scale) const {
  return scale * f_.first_difference(i) / g_.first_difference(j);
}

Point2 OrthogonalGrid::node_or_ghost(int i, int j, double scale) const {
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  if (i == -1) {  // rear, (4.36)
    const double d = delta(0, j, scale);
    const Point2 in = node(1, j), up = node(0, j - 1), down = node(0, j + 1);
    return {in.x - d * (down.y - up.y), in.y + d * (down.x - up.x)};
  }
  if (i == imax + 1) {  // front, (4.37)
    const double d = delta(imax, j, scale);
    const Point2 in = node(imax - 1, j), up = node(imax, j - 1), down = node(imax, j + 1);
    return {in.x + d * (down.y - up.y), in.y - d * (down.x - up.x)};
  }
  if (j == -1) {  // surface, (4.38)
    const double d = delta(i, 0, scale);
    const Point2 in = node(i, 1), left = node(i - 1, 0), right = node(i + 1, 0);
    return {in.x + (right.y - left.y) / d, in.y - (right.x - left.x) / d};
  }
  if (j == jmax + 1) {  // bottom, (4.39)
    const double d = delta(i, jmax, scale);
    const Point2 in = node(i, jmax - 1), left = node(i - 1, jmax), right = node(i + 1, jmax);
    return {in.x - (right.y - left.y) / d, in.y + (right.x - left.x) / d};
  }
  return node(i, j);
}

double OrthogonalGrid::scale_factor() const {
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  double sum = 0.0;
  for (int j = 1; j < jmax; ++j) {
    double length = 0.0;  // integral of |r_i| along the j-line, (4.44) left side
    for (int i = 0; i < imax; ++i) length += distance(node(i + 1, j), node(i, j));
    double integral = 0.0;  // trapezoidal rule (4.46) of f'(i) |r_j|, central differences (4.47)
    for (int i = 0; i <= imax; ++i) {
      const double weight = (i == 0 || i == imax) ? 0.5 : 1.0;
      integral += weight * f_.first_difference(i) * 0.5 * distance(node(i, j + 1), node(i, j - 1));
    }
    sum += g_.first_difference(j) * length / integral;  // (4.45)
  }
  return sum / double(jmax - 1);
}

void OrthogonalGrid::residuals(double scale, std::vector<double>& ix,
                               std::vector<double>& iy) const {
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  ix.assign(mesh_.node_count(), 0.0);
  iy.assign(mesh_.node_count(), 0.0);
  for (int j = 0; j <= jmax; ++j) {
    const double gj = g_.second_difference(j) / g_.first_difference(j);  // G (4.24)
    for (int i = 0; i <= imax; ++i) {
      const bool corner = (i == 0 || i == imax) && (j == 0 || j == jmax);
      if (corner) continue;
      const double fi = f_.second_difference(i) / f_.first_difference(i);  // F (4.23)
      const double d2 = std::pow(delta(i, j, scale), 2);
      const Point2 c = node(i, j);
      const Point2 e = node_or_ghost(i + 1, j, scale), w = node_or_ghost(i - 1, j, scale);
      const Point2 s = node_or_ghost(i, j + 1, scale), n = node_or_ghost(i, j - 1, scale);
      const std::size_t k = mesh_.node(i, j);
      ix[k] = (e.x - 2.0 * c.x + w.x) + d2 * (s.x - 2.0 * c.x + n.x) - fi * 0.5 * (e.x - w.x) -
              d2 * gj * 0.5 * (s.x - n.x);  // (4.33)
      iy[k] = (e.y - 2.0 * c.y + w.y) + d2 * (s.y - 2.0 * c.y + n.y) - fi * 0.5 * (e.y - w.y) -
              d2 * gj * 0.5 * (s.y - n.y);  // (4.34)
    }
  }
}

void OrthogonalGrid::generalised_forces(double scale, std::vector<double>& fx,
                                        std::vector<double>& fy) const {
  residuals(scale, fx, fy);
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  auto project = [&](Side side, double t, std::size_t k) {
    const Point2 d = domain_.side(side).derivative(t);
    const double length = std::hypot(d.x, d.y);
    fx[k] = length > 0.0 ? (fx[k] * d.x + fy[k] * d.y) / length : 0.0;
    fy[k] = 0.0;
  };
  for (int i = 1; i < imax; ++i) {
    project(Side::surface, t_surface_[std::size_t(i)], mesh_.node(i, 0));
    project(Side::bottom, t_bottom_[std::size_t(i)], mesh_.node(i, jmax));
  }
  for (int j = 1; j < jmax; ++j) {
    project(Side::rear, t_rear_[std::size_t(j)], mesh_.node(0, j));
    project(Side::front, t_front_[std::size_t(j)], mesh_.node(imax, j));
  }
}

double OrthogonalGrid::displace(const std::vector<double>& dx, const std::vector<double>& dy) {
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  double largest = 0.0;
  for (int j = 1; j < jmax; ++j)
    for (int i = 1; i < imax; ++i) {
      const std::size_t k = mesh_.node(i, j);
      mesh_.x[k] += dx[k];
      mesh_.y[k] += dy[k];
      largest = std::max({largest, std::abs(dx[k]), std::abs(dy[k])});
    }
  // Side nodes slide along their curves; each stays between the midpoints towards its neighbours
  // (old parameters), so the node order on a side never changes.
  auto slide = [&](Side side, std::vector<double>& t, auto node_of) {
    const std::vector<double> old = t;
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
      const std::size_t n = node_of(int(k));
      const Point2 d = domain_.side(side).derivative(old[k]);
      const double speed = std::hypot(d.x, d.y);
      if (!(speed > 0.0)) continue;
      const double lo = 0.5 * (old[k - 1] + old[k]), hi = 0.5 * (old[k] + old[k + 1]);
      t[k] = std::clamp(old[k] + dx[n] / speed, lo, hi);
      const Point2 p = domain_.side(side).point(t[k]);
      largest = std::max({largest, std::abs(p.x - mesh_.x[n]), std::abs(p.y - mesh_.y[n])});
      mesh_.x[n] = p.x;
      mesh_.y[n] = p.y;
    }
  };
  slide(Side::surface, t_surface_, [&](int i) { return mesh_.node(i, 0); });
  slide(Side::bottom, t_bottom_, [&](int i) { return mesh_.node(i, jmax); });
  slide(Side::rear, t_rear_, [&](int j) { return mesh_.node(0, j); });
  slide(Side::front, t_front_, [&](int j) { return mesh_.node(imax, j); });
  return largest;
}

}  // namespace wheelsoil
