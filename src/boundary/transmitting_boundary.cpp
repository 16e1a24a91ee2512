#include "boundary/transmitting_boundary.hpp"

#include <cmath>

namespace wheelsoil {

EdgeForces transmitting_edge_forces(TransmittingForm form, double rho, double c_d, double c_s,
                                    double x1, double y1, double x2, double y2, double nx,
                                    double ny, double v1x, double v1y, double v2x, double v2y) {
  const double length = std::hypot(x2 - x1, y2 - y1);
  const double tx = -ny, ty = nx;  // unit tangent
  const double vn1 = v1x * nx + v1y * ny, vn2 = v2x * nx + v2y * ny;
  const double vt1 = v1x * tx + v1y * ty, vt2 = v2x * tx + v2y * ty;
  // Two-point Gauss points on [0, 1/2] and [1/2, 1] of the edge parameter s/l.
  constexpr double g = 0.28867513459481287;  // 1 / (2 sqrt 3)
  constexpr double pts_near1[2] = {0.25 - 0.5 * g, 0.25 + 0.5 * g};
  double sn1 = 0.0, st1 = 0.0, sn2 = 0.0, st2 = 0.0;
  for (double s : pts_near1) {
    const double s2 = 1.0 - s;  // mirror point on the half next to node 2
    sn1 += transmitting_traction(form, rho, c_d, vn1 + s * (vn2 - vn1));
    st1 += transmitting_traction(form, rho, c_s, vt1 + s * (vt2 - vt1));
    sn2 += transmitting_traction(form, rho, c_d, vn1 + s2 * (vn2 - vn1));
    st2 += transmitting_traction(form, rho, c_s, vt1 + s2 * (vt2 - vt1));
  }
  const double w = 0.25 * length;  // each half edge has length l/2, two points of weight l/4 each
  sn1 *= w, st1 *= w, sn2 *= w, st2 *= w;
  return {nx * sn1 + tx * st1, ny * sn1 + ty * st1, nx * sn2 + tx * st2, ny * sn2 + ty * st2};
}

}  // namespace wheelsoil
