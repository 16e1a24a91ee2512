#include "solver/element_kernels.hpp"

#include <cmath>

#include "material/incremental_rotation.hpp"
#include "solver/element_geometry.hpp"
#include "solver/flanagan_belytschko.hpp"
#include "solver/multiversion.hpp"

namespace wheelsoil {

namespace {

// The four corner values of element k of a chunk from a nodal array's row at the chunk (top)
// and the row below it (bottom).
[[gnu::always_inline]] inline void load_corners(const double* top, const double* bottom,
                                                std::size_t k, double* out) {
  out[0] = top[k], out[1] = top[k + 1], out[2] = bottom[k + 1], out[3] = bottom[k];
}

// Step 1 for one combination of kinematics and hour-glass form. The body of the SIMD loop is the
// scalar formula of each element; `GCC ivdep` states that the elements of a chunk are independent
// (the arrays of ElementFields and ElementPassArrays do not overlap).
template <bool kUpdatedLagrangian, ElementHourglass kHourglass>
[[gnu::always_inline]] inline void kinematics(const ElementPassArrays& a, const ElementFields& f, const ElementChunk& c,
                       ElementChunkScratch& s) {
  const std::size_t e0 = c.e0, n = c.count;
  const std::size_t top = c.node0, bottom = c.node0 + c.nodes_per_row;
  const double *x_top = a.x + top, *x_bottom = a.x + bottom, *y_top = a.y + top, *y_bottom = a.y + bottom;
  const double *ux_top = a.ux + top, *ux_bottom = a.ux + bottom;
  const double *uy_top = a.uy + top, *uy_bottom = a.uy + bottom;
  const double *px_top = a.ux_prev + top, *px_bottom = a.ux_prev + bottom;
  const double *py_top = a.uy_prev + top, *py_bottom = a.uy_prev + bottom;
  const double *vx_top = a.vx + top, *vx_bottom = a.vx + bottom;
  const double *vy_top = a.vy + top, *vy_bottom = a.vy + bottom;
  double* exx = f.exx + e0;
  double* eyy = f.eyy + e0;
  double* exy = f.exy + e0;
  double* sxx = f.sxx + e0;
  double* syy = f.syy + e0;
  double* sxy = f.sxy + e0;
  double* area = a.area + e0;
  double* density = a.density + e0;
  const double* area0 = a.area0 + e0;
  double* qx = a.hg_qx + e0;
  double* qy = a.hg_qy + e0;
  double* gamma[4] = {nullptr, nullptr, nullptr, nullptr};
  if constexpr (kHourglass != ElementHourglass::none)
    for (int q = 0; q < 4; ++q) gamma[q] = a.hg_gamma[q] + e0;
  const double rho0 = a.rho0, c11 = a.c11, strength = a.hourglass_strength;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    double ux[4], uy[4], x0[4], y0[4];
    load_corners(ux_top, ux_bottom, k, ux), load_corners(uy_top, uy_bottom, k, uy);
    load_corners(x_top, x_bottom, k, x0), load_corners(y_top, y_bottom, k, y0);
    ElementGeometry g;
    for (int q = 0; q < 4; ++q) g.x[q] = x0[q] + ux[q], g.y[q] = y0[q] + uy[q];
    const double ar = g.area();
    area[k] = ar;
    const double rho = rho0 * area0[k] / ar;  // mass conservation (2.24)
    density[k] = rho;
    s.dt2[k] = g.shortest_distance2() * rho / c11;
    s.dy42[k] = g.y[3] - g.y[1], s.dx42[k] = g.x[3] - g.x[1];
    s.dy13[k] = g.y[0] - g.y[2], s.dx13[k] = g.x[0] - g.x[2];
    if constexpr (!kUpdatedLagrangian) {
      // Small strain (2.64)-(2.66): the displacement gradient on the initial geometry.
      const MeanGradient g0{a.gx13[e0 + k], a.gx24[e0 + k], a.gy13[e0 + k], a.gy24[e0 + k]};
      const double nxx = g0.d_dx(ux), nyy = g0.d_dy(uy);
      const double nxy = 0.5 * ((ux[0] - ux[2]) * g0.y13 + (ux[1] - ux[3]) * g0.y24 +
                                (uy[0] - uy[2]) * g0.x13 + (uy[1] - uy[3]) * g0.x24);
      s.dexx[k] = nxx - exx[k], s.deyy[k] = nyy - eyy[k], s.dexy[k] = nxy - exy[k];
      s.spin[k] = 0.0;
      exx[k] = nxx, eyy[k] = nyy, exy[k] = nxy;
      if constexpr (kHourglass == ElementHourglass::stiffness) {
        // A linear spring on the initial geometry: Q = k_hg,0 sum gamma_0,k u_k.
        const HourglassShape shape{{gamma[0][k], gamma[1][k], gamma[2][k], gamma[3][k]}, 0.0};
        qx[k] = a.hg_stiffness0[e0 + k] * hourglass_amplitude(shape, ux);
        qy[k] = a.hg_stiffness0[e0 + k] * hourglass_amplitude(shape, uy);
      }
    } else {
      // Updated Lagrangian: D dt and W dt of the displacement increment on the mid-step
      // geometry; objective rotation of stress and strain (incremental_rotation.hpp).
      double dx[4], dy[4], px[4], py[4];
      load_corners(px_top, px_bottom, k, px), load_corners(py_top, py_bottom, k, py);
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
      double rxx = sxx[k], ryy = syy[k], rxy = sxy[k];
      rotation.tensor(rxx, ryy, rxy);
      sxx[k] = rxx, syy[k] = ryy, sxy[k] = rxy;
      double txx = exx[k], tyy = eyy[k], txy = exy[k];
      rotation.tensor(txx, tyy, txy);
      exx[k] = txx + dxdx, eyy[k] = tyy + dydy, exy[k] = txy + dexy;
      s.dexx[k] = dxdx, s.deyy[k] = dydy, s.dexy[k] = dexy, s.spin[k] = w;
      if constexpr (kHourglass == ElementHourglass::stiffness) {
        // Q accumulated from the increments on the current geometry and turned with the element.
        const MeanGradient grad = g.mean_gradient();
        const HourglassShape shape = hourglass_shape(g, grad, ar);
        for (int q = 0; q < 4; ++q) gamma[q][k] = shape.gamma[q];
        const double wq = 0.5 * (grad.d_dy(dx) - grad.d_dx(dy));
        double rx = qx[k], ry = qy[k];
        IncrementalRotation(wq).vector(rx, ry);
        const double stiffness = strength * c11 * shape.beta;
        qx[k] = rx + stiffness * hourglass_amplitude(shape, dx);
        qy[k] = ry + stiffness * hourglass_amplitude(shape, dy);
      }
    }
    if constexpr (kHourglass == ElementHourglass::viscous) {
      // Q from the velocities of this evaluation, on the current geometry.
      double vx[4], vy[4];
      load_corners(vx_top, vx_bottom, k, vx), load_corners(vy_top, vy_bottom, k, vy);
      const HourglassShape shape = hourglass_shape(g, g.mean_gradient(), ar);
      for (int q = 0; q < 4; ++q) gamma[q][k] = shape.gamma[q];
      const double damping = strength * std::sqrt(rho * c11 * ar * shape.beta);
      qx[k] = damping * hourglass_amplitude(shape, vx), qy[k] = damping * hourglass_amplitude(shape, vy);
    }
  }
}

template <bool kUpdatedLagrangian>
[[gnu::always_inline]] inline void kinematics_of_form(ElementHourglass hourglass, const ElementPassArrays& a,
                        const ElementFields& f, const ElementChunk& c, ElementChunkScratch& s) {
  switch (hourglass) {
    case ElementHourglass::none: return kinematics<kUpdatedLagrangian, ElementHourglass::none>(a, f, c, s);
    case ElementHourglass::stiffness:
      return kinematics<kUpdatedLagrangian, ElementHourglass::stiffness>(a, f, c, s);
    case ElementHourglass::viscous:
      return kinematics<kUpdatedLagrangian, ElementHourglass::viscous>(a, f, c, s);
  }
}

}  // namespace

WHEELSOIL_MULTIVERSION
void element_kinematics_chunk(bool updated_lagrangian, ElementHourglass hourglass,
                              const ElementPassArrays& a, const ElementFields& f,
                              const ElementChunk& c, ElementChunkScratch& s) {
  if (updated_lagrangian) kinematics_of_form<true>(hourglass, a, f, c, s);
  else kinematics_of_form<false>(hourglass, a, f, c, s);
}

WHEELSOIL_MULTIVERSION
void element_forces_chunk(const ElementFields& f, const ElementChunk& c,
                          const ElementChunkScratch& s, double* f1x, double* f1y, double* f2x,
                          double* f2y) {
  // f_k = -A sigma grad N_k (3.80)-(3.87), as ElementGeometry::nodal_forces.
  const std::size_t e0 = c.e0;
  const double* sxx = f.sxx + e0;
  const double* syy = f.syy + e0;
  const double* sxy = f.sxy + e0;
  double* o1x = f1x + e0;
  double* o1y = f1y + e0;
  double* o2x = f2x + e0;
  double* o2y = f2y + e0;
#pragma GCC ivdep
  for (std::size_t k = 0; k < c.count; ++k) {
    o1x[k] = 0.5 * (sxx[k] * s.dy42[k] - sxy[k] * s.dx42[k]);
    o1y[k] = 0.5 * (sxy[k] * s.dy42[k] - syy[k] * s.dx42[k]);
    o2x[k] = 0.5 * (sxx[k] * s.dy13[k] - sxy[k] * s.dx13[k]);
    o2y[k] = 0.5 * (sxy[k] * s.dy13[k] - syy[k] * s.dx13[k]);
  }
}

WHEELSOIL_MULTIVERSION
void last_harkness_amplitudes_chunk(const double* x, const double* y, const double* ux,
                                    const double* uy, const double* vx, const double* vy,
                                    const ElementChunk& c, double* hgx, double* hgy) {
  const std::size_t top = c.node0, bottom = c.node0 + c.nodes_per_row;
  double* ox = hgx + c.e0;
  double* oy = hgy + c.e0;
#pragma GCC ivdep
  for (std::size_t k = 0; k < c.count; ++k) {
    double x0[4], y0[4], dx[4], dy[4], u[4], v[4];
    load_corners(x + top, x + bottom, k, x0), load_corners(y + top, y + bottom, k, y0);
    load_corners(ux + top, ux + bottom, k, dx), load_corners(uy + top, uy + bottom, k, dy);
    load_corners(vx + top, vx + bottom, k, u), load_corners(vy + top, vy + bottom, k, v);
    ElementGeometry g;
    for (int q = 0; q < 4; ++q) g.x[q] = x0[q] + dx[q], g.y[q] = y0[q] + dy[q];
    const MeanGradient grad = g.mean_gradient();
    const double gam_x = g.x[0] - g.x[1] + g.x[2] - g.x[3], gam_y = g.y[0] - g.y[1] + g.y[2] - g.y[3];
    const double dudx = grad.d_dx(u), dudy = grad.d_dy(u);
    const double dvdx = grad.d_dx(v), dvdy = grad.d_dy(v);
    ox[k] = (u[0] - u[1] + u[2] - u[3]) - gam_x * dudx - gam_y * dudy;
    oy[k] = (v[0] - v[1] + v[2] - v[3]) - gam_x * dvdx - gam_y * dvdy;
  }
}

}  // namespace wheelsoil
