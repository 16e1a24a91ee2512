#pragma once
// Principal values of a plane-strain symmetric tensor (xx, yy, xy in the plane, zz out of it) and
// the rebuilding of a co-axial tensor from new principal values (model.md 3.3).
//
// In the plane, the principal directions are at angle theta to x with
//   cos 2theta = (a_xx - a_yy) / (2 r),  sin 2theta = a_xy / r,  r = |((a_xx - a_yy)/2, a_xy)|,
// the in-plane principal values are m +- r (m the in-plane mean), and zz is itself principal. A
// tensor with the same principal directions and principal values (b1, b2, bzz) (b1 along theta)
// is b_xx = (b1 + b2)/2 + (b1 - b2)/2 cos 2theta, b_yy = (b1 + b2)/2 - (b1 - b2)/2 cos 2theta,
// b_xy = (b1 - b2)/2 sin 2theta. An in-plane isotropic tensor (r = 0) takes theta = 0.
#include <algorithm>
#include <cmath>
#include <utility>

namespace wheelsoil {

struct PlanePrincipalFrame {
  double cos2 = 1.0, sin2 = 0.0;  // cos 2theta, sin 2theta of the first in-plane direction
};

// Three principal values in descending order s[0] >= s[1] >= s[2], and where each came from:
// index 0 and 1 the in-plane values along theta and theta + 90 degrees, 2 the out-of-plane zz.
struct SortedPrincipal {
  double s[3];
  int source[3];
};

struct PlaneTensor {
  double xx, yy, xy, zz;
};

inline PlanePrincipalFrame principal_frame(const PlaneTensor& a) {
  const double half_diff = 0.5 * (a.xx - a.yy);
  const double r = std::hypot(half_diff, a.xy);
  if (!(r > 0.0)) return {};
  return {half_diff / r, a.xy / r};
}

// The principal values of `a` in frame `f` (the one principal_frame(a) gives), sorted.
inline SortedPrincipal sorted_principal(const PlaneTensor& a, const PlanePrincipalFrame& f) {
  const double mean = 0.5 * (a.xx + a.yy);
  const double r = 0.5 * (a.xx - a.yy) * f.cos2 + a.xy * f.sin2;  // >= 0 in its own frame
  SortedPrincipal p{{mean + r, mean - r, a.zz}, {0, 1, 2}};
  auto order = [&](int i, int j) {
    if (p.s[i] < p.s[j]) std::swap(p.s[i], p.s[j]), std::swap(p.source[i], p.source[j]);
  };
  order(0, 1), order(1, 2), order(0, 1);
  return p;
}

// The largest and the smallest principal value of `a` from its invariants, without the frame:
// m + r and m - r in the plane (r = sqrt(((xx - yy)/2)^2 + xy^2)) against zz. Branch-free, so that
// a loop over elements vectorises; within a few ulps of the stress scale of sorted_principal's
// values (its r comes through hypot and the frame).
inline void extreme_principal(const PlaneTensor& a, double& largest, double& smallest) {
  const double mean = 0.5 * (a.xx + a.yy), half_diff = 0.5 * (a.xx - a.yy);
  const double r = std::sqrt(half_diff * half_diff + a.xy * a.xy);
  largest = std::max(mean + r, a.zz);
  smallest = std::min(mean - r, a.zz);
}

// The tensor with principal values `sorted` (in the order and sources of `p`) in frame `f`.
inline PlaneTensor from_principal(const double sorted[3], const SortedPrincipal& p,
                                  const PlanePrincipalFrame& f) {
  double v[3];
  for (int i = 0; i < 3; ++i) v[p.source[i]] = sorted[i];
  const double mean = 0.5 * (v[0] + v[1]), r = 0.5 * (v[0] - v[1]);
  return {mean + r * f.cos2, mean - r * f.cos2, r * f.sin2, v[2]};
}

}  // namespace wheelsoil
