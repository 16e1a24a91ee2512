#pragma once
// The shape quality of one quadrilateral element (model.md 2.9): its corner Jacobians, corner
// angles and aspect ratio, from its four corner coordinates (local nodes 1..4 at array positions
// 0..3, solver/element_geometry.hpp).
//
// The corner Jacobian of local node k is the cross product of its two edges,
//   J_k = (x_{k+1} - x_k)(y_{k-1} - y_k) - (x_{k-1} - x_k)(y_{k+1} - y_k),
// positive for the node order of the mesh (the shoelace area is (J_1 + J_3)/2 = (J_2 + J_4)/2). A
// non-positive J_k is an inverted or degenerate corner even where the area is still positive. The
// scaled Jacobian J_k / (|e_a| |e_b|) is the sine of the corner angle theta_k, the cosine
// e_a . e_b / (|e_a| |e_b|) its cosine: a sliver has a corner near 0 deg and a reflex-like corner
// near 180 deg, and both have a small scaled Jacobian. The aspect ratio is l_max^2 / A (l_max the
// longest side): b/a for an a x b rectangle, and large for a flattened element of equal sides.
//
// Inline on values, to vectorise in the element pass's loops.
#include <array>
#include <cmath>

#include "solver/element_geometry.hpp"

namespace wheelsoil {

struct ElementQuality {
  double min_jacobian;  // smallest corner Jacobian J_k, m^2
  double min_sine;      // smallest scaled Jacobian, sin(theta_k) (negative for an inverted corner)
  double max_cosine;    // largest cos(theta_k): the smallest corner angle
  double min_cosine;    // smallest cos(theta_k): the largest corner angle
  double aspect_ratio;  // l_max^2 / A (infinite or negative for an element of no positive area)
};

// One corner k with its neighbours kp = k+1 and km = k-1 (constant indices, so that the element
// pass's loop keeps the corners in vector registers).
[[gnu::always_inline]] inline void add_corner(const ElementGeometry& g, int k, int kp, int km,
                                              ElementQuality& q, double& longest2) {
  const double ax = g.x[kp] - g.x[k], ay = g.y[kp] - g.y[k];
  const double bx = g.x[km] - g.x[k], by = g.y[km] - g.y[k];
  const double jacobian = ax * by - bx * ay, dot = ax * bx + ay * by;
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  const double inverse = 1.0 / std::sqrt(a2 * b2);
  const double sine = jacobian * inverse, cosine = dot * inverse;
  q.min_jacobian = jacobian < q.min_jacobian ? jacobian : q.min_jacobian;
  q.min_sine = sine < q.min_sine ? sine : q.min_sine;
  q.max_cosine = cosine > q.max_cosine ? cosine : q.max_cosine;
  q.min_cosine = cosine < q.min_cosine ? cosine : q.min_cosine;
  longest2 = a2 > longest2 ? a2 : longest2;
}

// The four corner Jacobians J_1..J_4, each as the cross product of its edges (for messages and
// reports; the passes use the forms below).
inline std::array<double, 4> corner_jacobians(const ElementGeometry& g) {
  std::array<double, 4> j{};
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    j[std::size_t(k)] = (g.x[kp] - g.x[k]) * (g.y[km] - g.y[k]) - (g.x[km] - g.x[k]) * (g.y[kp] - g.y[k]);
  }
  return j;
}

// The angle, deg, of the corner with the smallest scaled Jacobian: the one nearest 0 or 180 deg.
inline double worst_corner_angle_deg(const ElementGeometry& g) {
  double worst = 2.0, angle = 90.0;
  for (int k = 0; k < 4; ++k) {
    const int kp = (k + 1) & 3, km = (k + 3) & 3;
    const double ax = g.x[kp] - g.x[k], ay = g.y[kp] - g.y[k], bx = g.x[km] - g.x[k], by = g.y[km] - g.y[k];
    const double cross = ax * by - bx * ay, sine = cross / std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
    if (sine < worst) worst = sine, angle = std::atan2(cross, ax * bx + ay * by) * (180.0 / 3.14159265358979323846);
  }
  return angle;
}

// The smallest corner Jacobian alone, cheap enough for every step: J_1 and J_2 as cross products,
// J_3 = 2A - J_1 and J_4 = 2A - J_2 from the shoelace area (exact in exact arithmetic; in floating
// point they differ from the cross products by round-off of 2A, which decides a sign only for a
// corner within round-off of degenerate).
[[gnu::always_inline]] inline double min_corner_jacobian(const ElementGeometry& g) {
  const double j1 = (g.x[1] - g.x[0]) * (g.y[3] - g.y[0]) - (g.x[3] - g.x[0]) * (g.y[1] - g.y[0]);
  const double j2 = (g.x[2] - g.x[1]) * (g.y[0] - g.y[1]) - (g.x[0] - g.x[1]) * (g.y[2] - g.y[1]);
  const double twice_area = 2.0 * g.area(), j3 = twice_area - j1, j4 = twice_area - j2;
  const double a = j1 < j2 ? j1 : j2, b = j3 < j4 ? j3 : j4;
  return a < b ? a : b;
}

[[gnu::always_inline]] inline ElementQuality element_quality(const ElementGeometry& g) {
  ElementQuality q{1e300, 1e300, -1e300, 1e300, 0.0};
  double longest2 = 0.0;
  add_corner(g, 0, 1, 3, q, longest2);
  add_corner(g, 1, 2, 0, q, longest2);
  add_corner(g, 2, 3, 1, q, longest2);
  add_corner(g, 3, 0, 2, q, longest2);
  q.aspect_ratio = longest2 / g.area();
  q.min_jacobian = min_corner_jacobian(g);  // the every-step check's number
  return q;
}

}  // namespace wheelsoil
