#pragma once
// The computational domain of a body-fitted grid: four boundary curves that meet at four
// prescribed corners (model.md 6.2, 6.4).
//
//        (0,0) ---- surface, j = 0 ----> (imax,0)        x to the right, y down
//          |                                |
//     rear, i = 0                     front, i = imax
//          v                                v
//     (0,jmax) --- bottom, j = jmax ---> (imax,jmax)
//
// After assembly every side runs in the direction of increasing i or j, as drawn: surface and
// bottom from i = 0 to imax, rear and front from j = 0 to jmax.
#include <array>

#include "grid/boundary_curve.hpp"

namespace wheelsoil {

enum class Side { surface = 0, front = 1, bottom = 2, rear = 3 };
const char* side_name(Side side);

struct GridDomain {
  std::array<BoundaryCurve, 4> sides;  // indexed by Side
  double size = 1.0;                   // largest extent of the bounding box, m (tolerance scale)

  const BoundaryCurve& side(Side s) const { return sides[std::size_t(s)]; }
  Point2 corner(int i_end, int j_end) const;  // i_end, j_end in {0, 1}: (0,0), (imax,0), ...
};

// Orients the sides as drawn above (the surface must run from the rear to the front; the other
// sides may be given either way round), then checks, throwing std::invalid_argument with a
// message that names the sides and the points:
//  - adjacent sides end at the same corner (to 1e-9 of the domain size);
//  - no side crosses another side or itself (apart from the shared corners);
//  - the sides enclose the domain the right way round (the bottom on the +y side of the
//    surface), so that the elements (model.md 2.1) have positive area.
GridDomain assemble_domain(const BoundaryCurve& surface, const BoundaryCurve& front,
                           const BoundaryCurve& bottom, const BoundaryCurve& rear);

}  // namespace wheelsoil
