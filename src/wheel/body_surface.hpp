#pragma once
// The surface of a body that meets the soil, as the contact interface sees it: where a point lies
// relative to it, and how curved it is there. The rigid wheel's circle implements it
// (wheel/circle_surface.hpp); a deformable tire's surface can implement it later.
namespace wheelsoil {

// Where a point lies relative to a body surface.
struct SurfaceProximity {
  double distance;  // signed distance from the surface, positive outside the body, m
  double nx, ny;    // outward unit normal of the surface at the closest point
  double to_surface_x, to_surface_y;  // displacement that moves the point onto the surface, m
};

struct SurfacePoint {
  double x, y;
};

// The point of a straight segment a + t (b - a), t in [0, 1], deepest in the body (or nearest to
// it when the segment stays outside), and where it lies relative to the surface.
struct SegmentProximity {
  double t;
  SurfaceProximity at;
};

class BodySurface {
 public:
  virtual ~BodySurface() = default;
  virtual SurfaceProximity proximity(double x, double y) const = 0;
  // Radius of curvature of the surface at the point closest to (x, y), m.
  virtual double radius_of_curvature(double x, double y) const = 0;
  // The point of the surface deepest in the soil (largest y: y points down).
  virtual SurfacePoint lowest_point() const = 0;
  // The size that the sinkage ratio (history `sinkage_ratio`) and the run guards measure a sinkage
  // in: the radius of a wheel's rim (of a deformable tire, its unloaded radius), m.
  virtual double characteristic_size() const = 0;
  virtual SegmentProximity segment_proximity(SurfacePoint a, SurfacePoint b) const = 0;
  // How deep the straight segment from a to b reaches into the body: the largest depth of any of
  // its points (0 when it stays outside), m.
  double segment_depth(SurfacePoint a, SurfacePoint b) const {
    const double distance = segment_proximity(a, b).at.distance;
    return distance < 0.0 ? -distance : 0.0;
  }
};

}  // namespace wheelsoil
