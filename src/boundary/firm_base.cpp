#include "boundary/firm_base.hpp"

#include <algorithm>
#include <cmath>

namespace wheelsoil {

FirmBaseSpring firm_base_spring(double x1, double y1, double x2, double y2, double nx, double ny,
                                double base_depth, double constrained_modulus,
                                double shear_modulus) {
  const double thickness = base_depth - 0.5 * (y1 + y2);
  FirmBaseSpring s;
  s.length = std::hypot(x2 - x1, y2 - y1);
  s.nx = nx, s.ny = ny;
  s.k_normal = constrained_modulus / thickness;
  s.k_tangential = shear_modulus / thickness;
  return s;
}

EdgeForces firm_base_edge_forces(const FirmBaseSpring& s, double u1x, double u1y, double u2x,
                                 double u2y) {
  const double tx = -s.ny, ty = s.nx;
  const double un1 = u1x * s.nx + u1y * s.ny, un2 = u2x * s.nx + u2y * s.ny;
  const double ut1 = u1x * tx + u1y * ty, ut2 = u2x * tx + u2y * ty;
  const double w = 0.125 * s.length;
  const double fn1 = -s.k_normal * w * (3.0 * un1 + un2), fn2 = -s.k_normal * w * (un1 + 3.0 * un2);
  const double ft1 = -s.k_tangential * w * (3.0 * ut1 + ut2),
               ft2 = -s.k_tangential * w * (ut1 + 3.0 * ut2);
  return {s.nx * fn1 + tx * ft1, s.ny * fn1 + ty * ft1, s.nx * fn2 + tx * ft2,
          s.ny * fn2 + ty * ft2};
}

double firm_base_node_stiffness_bound(const FirmBaseSpring& s) {
  return 0.5 * s.length * std::max(s.k_normal, s.k_tangential);
}

}  // namespace wheelsoil
