#pragma once
// The rim of a rigid wheel: a circle of radius r about the wheel centre, which moves with the
// body (the centre is read from the body's state at every query).
#include <cmath>

#include "wheel/body_surface.hpp"

namespace wheelsoil {

class CircleSurface final : public BodySurface {
 public:
  // `centre` points to the body's (x, y): the surface follows it without copies.
  CircleSurface(const double* centre, double radius) : centre_(centre), radius_(radius) {}
  double radius() const { return radius_; }

  SurfaceProximity proximity(double x, double y) const override {
    const double dx = x - centre_[0], dy = y - centre_[1];
    const double dist = std::hypot(dx, dy);
    if (dist == 0.0) return {-radius_, 0.0, 1.0, 0.0, 0.0};  // the centre: no normal, left in place
    // Onto the circle along n: (r / dist - 1) (dx, dy).
    const double scale = radius_ / dist - 1.0;
    return {dist - radius_, dx / dist, dy / dist, scale * dx, scale * dy};
  }
  double radius_of_curvature(double, double) const override { return radius_; }
  SurfacePoint lowest_point() const override { return {centre_[0], centre_[1] + radius_}; }
  double characteristic_size() const override { return radius_; }
  // The segment's point closest to the centre.
  SegmentProximity segment_proximity(SurfacePoint a, SurfacePoint b) const override {
    const double ex = b.x - a.x, ey = b.y - a.y, length2 = ex * ex + ey * ey;
    const double s = length2 > 0.0 ? ((centre_[0] - a.x) * ex + (centre_[1] - a.y) * ey) / length2 : 0.0;
    const double t = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    return {t, proximity(a.x + t * ex, a.y + t * ey)};
  }

 private:
  const double* centre_;
  double radius_;
};

}  // namespace wheelsoil
