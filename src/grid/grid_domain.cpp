#include "grid/grid_domain.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace wheelsoil {

namespace {

constexpr int kCrossingSamples = 256;  // segments per analytic side for the crossing check

std::string point_text(Point2 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

double cross(Point2 a, Point2 b) {
  return a.x * b.y - a.y * b.x;
}

// Proper or touching intersection of the closed segments [p1, p2] and [q1, q2].
bool segments_intersect(Point2 p1, Point2 p2, Point2 q1, Point2 q2, double eps) {
  const double d1 = cross(p2 - p1, q1 - p1), d2 = cross(p2 - p1, q2 - p1);
  const double d3 = cross(q2 - q1, p1 - q1), d4 = cross(q2 - q1, p2 - q1);
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
      ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  auto on_segment = [eps](Point2 a, Point2 b, Point2 p, double d) {
    return std::abs(d) <= eps && p.x >= std::min(a.x, b.x) - eps &&
           p.x <= std::max(a.x, b.x) + eps && p.y >= std::min(a.y, b.y) - eps &&
           p.y <= std::max(a.y, b.y) + eps;
  };
  return on_segment(p1, p2, q1, d1) || on_segment(p1, p2, q2, d2) || on_segment(q1, q2, p1, d3) ||
         on_segment(q1, q2, p2, d4);
}

// Orients `curve` so that it starts at `corner`; throws when neither end is there.
BoundaryCurve starting_at(const BoundaryCurve& curve, Point2 corner, double tol, Side side,
                          Side neighbour, const char* corner_name) {
  if (distance(curve.start(), corner) <= tol) return curve;
  if (distance(curve.end(), corner) <= tol) return curve.reversed();
  throw std::invalid_argument(std::string("corners do not match: corner ") + corner_name + " is " +
                              point_text(corner) + " (an end of the " + side_name(neighbour) +
                              "), but the " + side_name(side) + " (" + curve.describe() +
                              ") does not end there");
}

}  // namespace

const char* side_name(Side side) {
  switch (side) {
    case Side::surface:
      return "surface";
    case Side::front:
      return "front";
    case Side::bottom:
      return "bottom";
    case Side::rear:
      return "rear";
  }
  return "?";
}

Point2 GridDomain::corner(int i_end, int j_end) const {
  if (j_end == 0) return i_end == 0 ? side(Side::surface).start() : side(Side::surface).end();
  return i_end == 0 ? side(Side::bottom).start() : side(Side::bottom).end();
}

GridDomain assemble_domain(const BoundaryCurve& surface, const BoundaryCurve& front,
                           const BoundaryCurve& bottom, const BoundaryCurve& rear) {
  // Domain size from a sampling of all sides.
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const BoundaryCurve* c : {&surface, &front, &bottom, &rear})
    for (Point2 p : c->sample(kCrossingSamples)) {
      xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    }
  GridDomain domain;
  domain.size = std::max(xmax - xmin, ymax - ymin);
  if (!(domain.size > 0.0) || !std::isfinite(domain.size))
    throw std::invalid_argument("the boundary curves enclose no area");
  const double tol = 1e-9 * domain.size;

  domain.sides[std::size_t(Side::surface)] = surface;
  const BoundaryCurve r =
      starting_at(rear, surface.start(), tol, Side::rear, Side::surface, "(0, 0)");
  const BoundaryCurve f =
      starting_at(front, surface.end(), tol, Side::front, Side::surface, "(imax, 0)");
  const BoundaryCurve b = starting_at(bottom, r.end(), tol, Side::bottom, Side::rear, "(0, jmax)");
  if (distance(b.end(), f.end()) > tol)
    throw std::invalid_argument("corners do not match: corner (imax, jmax): the front ends at " +
                                point_text(f.end()) + " but the bottom ends at " +
                                point_text(b.end()));
  domain.sides[std::size_t(Side::front)] = f;
  domain.sides[std::size_t(Side::bottom)] = b;
  domain.sides[std::size_t(Side::rear)] = r;

  // Crossing check on sampled polylines. Segments that share a corner are not compared.
  std::array<std::vector<Point2>, 4> poly;
  for (std::size_t s = 0; s < 4; ++s) poly[s] = domain.sides[s].sample(kCrossingSamples);
  const double eps = 1e-12 * domain.size * domain.size;
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t b2 = a; b2 < 4; ++b2)
      for (std::size_t p = 0; p + 1 < poly[a].size(); ++p)
        for (std::size_t q = (a == b2 ? p + 2 : 0); q + 1 < poly[b2].size(); ++q) {
          const Point2 p1 = poly[a][p], p2 = poly[a][p + 1], q1 = poly[b2][q], q2 = poly[b2][q + 1];
          // Segments that touch only at a shared end point (a corner or a vertex) are neighbours.
          const bool share_end = distance(p1, q1) <= tol || distance(p1, q2) <= tol ||
                                 distance(p2, q1) <= tol || distance(p2, q2) <= tol;
          if (share_end) continue;
          if (segments_intersect(p1, p2, q1, q2, eps)) {
            const Point2 at = 0.5 * (p1 + p2);
            throw std::invalid_argument(std::string("curves cross: the ") + side_name(Side(a)) +
                                        " (" + domain.sides[a].describe() + ") " +
                                        (a == b2
                                             ? std::string("crosses itself")
                                             : std::string("crosses the ") + side_name(Side(b2)) +
                                                   " (" + domain.sides[b2].describe() + ")") +
                                        " near " + point_text(at));
          }
        }

  // Orientation: the boundary run surface -> front -> bottom (backwards) -> rear (backwards) must
  // have positive shoelace area in the sense of (3.71), i.e. the bottom lies on the +y side.
  double area2 = 0.0;
  auto add = [&area2](const std::vector<Point2>& pts, bool backwards) {
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const Point2 p = backwards ? pts[pts.size() - 1 - k] : pts[k];
      const Point2 q = backwards ? pts[pts.size() - 2 - k] : pts[k + 1];
      area2 += p.x * q.y - q.x * p.y;
    }
  };
  add(poly[0], false), add(poly[1], false), add(poly[2], true), add(poly[3], true);
  if (!(area2 > 0.0))
    throw std::invalid_argument(
        "the sides enclose the domain the wrong way round: walking surface -> front -> bottom -> "
        "rear must turn "
        "clockwise on the screen (y down), i.e. the bottom must lie on the +y side of the surface "
        "and the front "
        "at the end of the surface");
  return domain;
}

}  // namespace wheelsoil
