#include "solver/element_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "material/incremental_rotation.hpp"
#include "solver/assumed_strain_hourglass.hpp"
#include "solver/element_geometry.hpp"
#include "solver/element_quality.hpp"
#include "solver/flanagan_belytschko.hpp"
#include "platform/multiversion.hpp"

namespace wheelsoil {

namespace {

// The four corner values of element k of a chunk from a nodal array's row at the chunk (top)
// and the row below it (bottom).
[[gnu::always_inline]] inline void load_corners(const double* top, const double* bottom,
                                                std::size_t k, double* out) {
  out[0] = top[k], out[1] = top[k + 1], out[2] = bottom[k + 1], out[3] = bottom[k];
}

// The arrays of one chunk, offset to its first element (element arrays) and to the first
// element's node 1 in the chunk's row (top) and the row below (bottom) (nodal arrays).
struct ChunkView {
  const double *x_top, *x_bottom, *y_top, *y_bottom, *ux_top, *ux_bottom, *uy_top, *uy_bottom;
  const double *px_top, *px_bottom, *py_top, *py_bottom, *vx_top, *vx_bottom, *vy_top, *vy_bottom;
  double *exx, *eyy, *exy, *sxx, *syy, *sxy, *area, *density, *qx, *qy;
  const double *area0, *gx13, *gx24, *gy13, *gy24, *hg_stiffness0;
  const double *c13, *c24;  // constant shapes (small-strain stiffness form)
  double rho0, c11, bending, strength;

  ChunkView(const ElementPassArrays& a, const ElementFields& f, const ElementChunk& c) {
    const std::size_t e0 = c.e0, top = c.node0, bottom = c.node0 + c.nodes_per_row;
    x_top = a.x + top, x_bottom = a.x + bottom, y_top = a.y + top, y_bottom = a.y + bottom;
    ux_top = a.ux + top, ux_bottom = a.ux + bottom, uy_top = a.uy + top, uy_bottom = a.uy + bottom;
    px_top = a.ux_prev + top, px_bottom = a.ux_prev + bottom;
    py_top = a.uy_prev + top, py_bottom = a.uy_prev + bottom;
    vx_top = a.vx + top, vx_bottom = a.vx + bottom, vy_top = a.vy + top, vy_bottom = a.vy + bottom;
    exx = f.exx + e0, eyy = f.eyy + e0, exy = f.exy + e0;
    sxx = f.sxx + e0, syy = f.syy + e0, sxy = f.sxy + e0;
    area = a.area + e0, density = a.density + e0, qx = a.hg_qx + e0, qy = a.hg_qy + e0;
    area0 = a.area0 + e0;
    gx13 = a.gx13 + e0, gx24 = a.gx24 + e0, gy13 = a.gy13 + e0, gy24 = a.gy24 + e0;
    hg_stiffness0 = a.hg_stiffness0 + e0;
    c13 = a.hg_c13 ? a.hg_c13 + e0 : nullptr, c24 = a.hg_c24 ? a.hg_c24 + e0 : nullptr;
    rho0 = a.rho0, c11 = a.c11, bending = a.bending_modulus, strength = a.hourglass_strength;
  }
};

// Small strain (2.64)-(2.66): the displacement gradient on the initial geometry, and the
// stiffness form's Q, a linear spring on the initial geometry: Q = k_hg,0 sum gamma_0,k u_k.
template <ElementHourglass kHourglass>
[[gnu::always_inline]] inline void small_strain(const ChunkView& v, std::size_t k, const double* ux,
                                                const double* uy, ElementChunkScratch& s) {
  const MeanGradient g0{v.gx13[k], v.gx24[k], v.gy13[k], v.gy24[k]};
  const double nxx = g0.d_dx(ux), nyy = g0.d_dy(uy);
  const double nxy = 0.5 * ((ux[0] - ux[2]) * g0.y13 + (ux[1] - ux[3]) * g0.y24 +
                            (uy[0] - uy[2]) * g0.x13 + (uy[1] - uy[3]) * g0.x24);
  s.dexx[k] = nxx - v.exx[k], s.deyy[k] = nyy - v.eyy[k], s.dexy[k] = nxy - v.exy[k];
  s.spin[k] = 0.0;
  v.exx[k] = nxx, v.eyy[k] = nyy, v.exy[k] = nxy;
  if constexpr (kHourglass == ElementHourglass::stiffness) {
    const HourglassShape shape = hourglass_shape(HourglassCoefficients{v.c13[k], v.c24[k]});
    v.qx[k] = v.hg_stiffness0[k] * hourglass_amplitude(shape, ux);
    v.qy[k] = v.hg_stiffness0[k] * hourglass_amplitude(shape, uy);
  }
}

// Updated Lagrangian: D dt and W dt of the displacement increment on the mid-step geometry, the
// objective rotation of stress and strain (incremental_rotation.hpp), and the stiffness form's
// Q, accumulated from the increments on the current geometry and turned with the element.
template <ElementHourglass kHourglass>
[[gnu::always_inline]] inline void updated_lagrangian(const ChunkView& v, std::size_t k,
                                                      const ElementGeometry& g, double ar,
                                                      const double* ux, const double* uy,
                                                      ElementChunkScratch& s) {
  double dx[4], dy[4], px[4], py[4];
  load_corners(v.px_top, v.px_bottom, k, px), load_corners(v.py_top, v.py_bottom, k, py);
  ElementGeometry mid;
  for (int q = 0; q < 4; ++q) {
    dx[q] = ux[q] - px[q], dy[q] = uy[q] - py[q];
    mid.x[q] = g.x[q] - 0.5 * dx[q], mid.y[q] = g.y[q] - 0.5 * dy[q];
  }
  const MeanGradient gm = mid.mean_gradient();
  const double dxdx = gm.d_dx(dx), dxdy = gm.d_dy(dx), dydx = gm.d_dx(dy), dydy = gm.d_dy(dy);
  const double w = 0.5 * (dxdy - dydx);
  const double dexy = 0.5 * (dxdy + dydx);
  const IncrementalRotation rotation(w);
  double rxx = v.sxx[k], ryy = v.syy[k], rxy = v.sxy[k];
  rotation.tensor(rxx, ryy, rxy);
  v.sxx[k] = rxx, v.syy[k] = ryy, v.sxy[k] = rxy;
  double txx = v.exx[k], tyy = v.eyy[k], txy = v.exy[k];
  rotation.tensor(txx, tyy, txy);
  v.exx[k] = txx + dxdx, v.eyy[k] = tyy + dydy, v.exy[k] = txy + dexy;
  s.dexx[k] = dxdx, s.deyy[k] = dydy, s.dexy[k] = dexy, s.spin[k] = w;
  if constexpr (kHourglass == ElementHourglass::stiffness || kHourglass == ElementHourglass::assumed_strain) {
    const MeanGradient grad = g.mean_gradient();
    const HourglassCoefficients hc = hourglass_coefficients(g, grad);
    const HourglassShape shape = hourglass_shape(hc, grad, ar);
    s.c13[k] = hc.c13, s.c24[k] = hc.c24;
    const double wq = 0.5 * (grad.d_dy(dx) - grad.d_dx(dy));
    double rx = v.qx[k], ry = v.qy[k];
    IncrementalRotation(wq).vector(rx, ry);
    if constexpr (kHourglass == ElementHourglass::stiffness) {
      const double stiffness = v.strength * v.c11 * shape.beta;
      v.qx[k] = rx + stiffness * hourglass_amplitude(shape, dx);
      v.qy[k] = ry + stiffness * hourglass_amplitude(shape, dy);
    } else {
      add_bending_increment(bending_stiffness(g, v.strength * v.bending), hourglass_amplitude(shape, dx),
                            hourglass_amplitude(shape, dy), rx, ry);
      v.qx[k] = rx, v.qy[k] = ry;
    }
  }
}

// The viscous form's Q, from the velocities of this evaluation on the current geometry.
[[gnu::always_inline]] inline void viscous_hourglass(const ChunkView& v, std::size_t k,
                                                     const ElementGeometry& g, double ar,
                                                     double rho, ElementChunkScratch& s) {
  double vx[4], vy[4];
  load_corners(v.vx_top, v.vx_bottom, k, vx), load_corners(v.vy_top, v.vy_bottom, k, vy);
  const MeanGradient grad = g.mean_gradient();
  const HourglassCoefficients hc = hourglass_coefficients(g, grad);
  const HourglassShape shape = hourglass_shape(hc, grad, ar);
  s.c13[k] = hc.c13, s.c24[k] = hc.c24;
  const double damping = v.strength * std::sqrt(rho * v.c11 * ar * shape.beta);
  v.qx[k] = damping * hourglass_amplitude(shape, vx),
  v.qy[k] = damping * hourglass_amplitude(shape, vy);
}

// The current corners x + u of element k of the chunk, and its corner displacements u.
[[gnu::always_inline]] inline ElementGeometry current_corners(const ChunkView& v, std::size_t k, double* ux,
                                                              double* uy) {
  double x0[4], y0[4];
  load_corners(v.ux_top, v.ux_bottom, k, ux), load_corners(v.uy_top, v.uy_bottom, k, uy);
  load_corners(v.x_top, v.x_bottom, k, x0), load_corners(v.y_top, v.y_bottom, k, y0);
  ElementGeometry g;
  for (int q = 0; q < 4; ++q) g.x[q] = x0[q] + ux[q], g.y[q] = y0[q] + uy[q];
  return g;
}

// Step 1 for one combination of kinematics and hour-glass form. The body of the loop is the
// scalar formula of each element; WHEELSOIL_INDEPENDENT_ITERATIONS states that the elements of a
// chunk are independent (the arrays of ElementFields and ElementPassArrays do not overlap), and
// the loop runs in vector lanes.
template <bool kUpdatedLagrangian, ElementHourglass kHourglass>
[[gnu::always_inline]] inline void kinematics(const ElementPassArrays& a, const ElementFields& f,
                                              const ElementChunk& c, ElementChunkScratch& s) {
  const ChunkView v(a, f, c);
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < c.count; ++k) {
    double ux[4], uy[4];
    const ElementGeometry g = current_corners(v, k, ux, uy);
    const double ar = g.area();
    v.area[k] = ar;
    const double rho = v.rho0 * v.area0[k] / ar;  // mass conservation (2.24)
    v.density[k] = rho;
    s.length2_density[k] = g.shortest_distance2() * rho;
    s.min_jacobian[k] = min_corner_jacobian(g);  // model.md 2.9
    s.dy42[k] = g.y[3] - g.y[1], s.dx42[k] = g.x[3] - g.x[1];
    s.dy13[k] = g.y[0] - g.y[2], s.dx13[k] = g.x[0] - g.x[2];
    if constexpr (kUpdatedLagrangian)
      updated_lagrangian<kHourglass>(v, k, g, ar, ux, uy, s);
    else
      small_strain<kHourglass>(v, k, ux, uy, s);
    if constexpr (kHourglass == ElementHourglass::viscous) viscous_hourglass(v, k, g, ar, rho, s);
  }
}

// The shape quality of the chunk's elements on the current geometry (model.md 2.9), and the
// energy held by the stiffness form's hour-glass springs, (Qx^2 + Qy^2) / (2 k_hg) with k_hg of the
// current geometry (updated Lagrangian) or the initial one (small strain) (model.md 2.7.2), into
// the scratch arrays.
template <bool kUpdatedLagrangian, ElementHourglass kHourglass>
[[gnu::always_inline]] inline void shape_quality(const ElementPassArrays& a, const ElementFields& f,
                                                 const ElementChunk& c, ElementChunkScratch& s) {
  const ChunkView v(a, f, c);
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < c.count; ++k) {
    double ux[4], uy[4];
    const ElementGeometry g = current_corners(v, k, ux, uy);
    const ElementQuality q = element_quality(g);
    s.min_sine[k] = q.min_sine, s.max_cosine[k] = q.max_cosine;
    s.min_cosine[k] = q.min_cosine, s.aspect_ratio[k] = q.aspect_ratio;
    if constexpr (kHourglass == ElementHourglass::assumed_strain) {
      s.hourglass_energy[k] = bending_energy(bending_stiffness(g, v.strength * v.bending), v.qx[k], v.qy[k]);
    } else if constexpr (kHourglass == ElementHourglass::stiffness) {
      double stiffness = 0.0;
      if constexpr (kUpdatedLagrangian)
        stiffness = v.strength * v.c11 * hourglass_beta(g.mean_gradient(), g.area());
      else
        stiffness = v.hg_stiffness0[k];
      s.hourglass_energy[k] = 0.5 * (v.qx[k] * v.qx[k] + v.qy[k] * v.qy[k]) / stiffness;
    }
  }
}

template <bool kUpdatedLagrangian>
[[gnu::always_inline]] inline void kinematics_of_form(ElementHourglass hourglass,
                                                      const ElementPassArrays& a,
                                                      const ElementFields& f, const ElementChunk& c,
                                                      ElementChunkScratch& s) {
  switch (hourglass) {
    case ElementHourglass::none:
      return kinematics<kUpdatedLagrangian, ElementHourglass::none>(a, f, c, s);
    case ElementHourglass::stiffness:
      return kinematics<kUpdatedLagrangian, ElementHourglass::stiffness>(a, f, c, s);
    case ElementHourglass::viscous:
      return kinematics<kUpdatedLagrangian, ElementHourglass::viscous>(a, f, c, s);
    case ElementHourglass::assumed_strain:
      if constexpr (kUpdatedLagrangian)  // refused with small strain (its frame turns with the element)
        return kinematics<kUpdatedLagrangian, ElementHourglass::assumed_strain>(a, f, c, s);
      return;
  }
}

}  // namespace

WHEELSOIL_MULTIVERSION
ChunkStability element_kinematics_chunk(bool updated_lagrangian, ElementHourglass hourglass,
                                        const ElementPassArrays& a, const ElementFields& f,
                                        const ElementChunk& c, ElementChunkScratch& s) {
  if (updated_lagrangian)
    kinematics_of_form<true>(hourglass, a, f, c, s);
  else
    kinematics_of_form<false>(hourglass, a, f, c, s);
  double min_length2_density = std::numeric_limits<double>::infinity();
  std::size_t not_positive = 0;
#pragma omp simd reduction(min : min_length2_density) reduction(+ : not_positive)
  for (std::size_t k = 0; k < c.count; ++k) {
    min_length2_density = std::min(min_length2_density, s.length2_density[k]);
    not_positive += s.min_jacobian[k] > 0.0 ? 0 : 1;
  }
  ChunkStability r{min_length2_density / a.stable_c11, not_positive};
  if (!a.measure_quality) return r;
  const bool stiffness = hourglass == ElementHourglass::stiffness;
  const bool springs = stiffness || hourglass == ElementHourglass::assumed_strain;
  if (updated_lagrangian)
    switch (hourglass) {
      case ElementHourglass::stiffness: shape_quality<true, ElementHourglass::stiffness>(a, f, c, s); break;
      case ElementHourglass::assumed_strain: shape_quality<true, ElementHourglass::assumed_strain>(a, f, c, s); break;
      default: shape_quality<true, ElementHourglass::none>(a, f, c, s);
    }
  else
    stiffness ? shape_quality<false, ElementHourglass::stiffness>(a, f, c, s)
              : shape_quality<false, ElementHourglass::none>(a, f, c, s);
  // In element order, one element after the other: the same sum on every clone.
  for (std::size_t k = 0; springs && k < c.count; ++k) r.hourglass_stored += s.hourglass_energy[k];
  double min_sine = r.min_sine, max_cosine = r.max_cosine, min_cosine = r.min_cosine, max_aspect = r.max_aspect;
#pragma omp simd reduction(min : min_sine, min_cosine) reduction(max : max_cosine, max_aspect)
  for (std::size_t k = 0; k < c.count; ++k) {
    min_sine = std::min(min_sine, s.min_sine[k]);
    max_cosine = std::max(max_cosine, s.max_cosine[k]);
    min_cosine = std::min(min_cosine, s.min_cosine[k]);
    max_aspect = std::max(max_aspect, s.aspect_ratio[k]);
  }
  r.min_sine = min_sine, r.max_cosine = max_cosine, r.min_cosine = min_cosine, r.max_aspect = max_aspect;
  return r;
}

WHEELSOIL_MULTIVERSION
void element_forces_chunk(const ElementFields& f, const ElementChunk& c,
                          const ElementChunkScratch& s, const ElementRowOutputs& out) {
  // f_k = -A sigma grad N_k (3.80)-(3.87), as ElementGeometry::nodal_forces.
  const std::size_t e0 = c.e0;
  const double* sxx = f.sxx + e0;
  const double* syy = f.syy + e0;
  const double* sxy = f.sxy + e0;
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < c.count; ++k) {
    const ElementNodalForces r =
        element_nodal_forces(s.dy42[k], s.dx42[k], s.dy13[k], s.dx13[k], sxx[k], syy[k], sxy[k]);
    out.f1x[k] = r.f1x, out.f1y[k] = r.f1y, out.f2x[k] = r.f2x, out.f2y[k] = r.f2y;
  }
  if (out.c13) {
    WHEELSOIL_INDEPENDENT_ITERATIONS
    for (std::size_t k = 0; k < c.count; ++k) out.c13[k] = s.c13[k], out.c24[k] = s.c24[k];
  }
}

WHEELSOIL_MULTIVERSION
void last_harkness_amplitudes_chunk(const double* x, const double* y, const double* ux,
                                    const double* uy, const double* vx, const double* vy,
                                    const ElementChunk& c, double* hgx, double* hgy) {
  const std::size_t top = c.node0, bottom = c.node0 + c.nodes_per_row;
  double* ox = hgx + c.e0;
  double* oy = hgy + c.e0;
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < c.count; ++k) {
    double x0[4], y0[4], dx[4], dy[4], u[4], v[4];
    load_corners(x + top, x + bottom, k, x0), load_corners(y + top, y + bottom, k, y0);
    load_corners(ux + top, ux + bottom, k, dx), load_corners(uy + top, uy + bottom, k, dy);
    load_corners(vx + top, vx + bottom, k, u), load_corners(vy + top, vy + bottom, k, v);
    ElementGeometry g;
    for (int q = 0; q < 4; ++q) g.x[q] = x0[q] + dx[q], g.y[q] = y0[q] + dy[q];
    const MeanGradient grad = g.mean_gradient();
    const double gam_x = g.x[0] - g.x[1] + g.x[2] - g.x[3],
                 gam_y = g.y[0] - g.y[1] + g.y[2] - g.y[3];
    const double dudx = grad.d_dx(u), dudy = grad.d_dy(u);
    const double dvdx = grad.d_dx(v), dvdy = grad.d_dy(v);
    ox[k] = (u[0] - u[1] + u[2] - u[3]) - gam_x * dudx - gam_y * dudy;
    oy[k] = (v[0] - v[1] + v[2] - v[3]) - gam_x * dvdx - gam_y * dvdy;
  }
}

}  // namespace wheelsoil
