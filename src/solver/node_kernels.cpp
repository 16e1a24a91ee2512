#include "solver/node_kernels.hpp"

#include "solver/flanagan_belytschko.hpp"
#include "solver/multiversion.hpp"

namespace wheelsoil {

namespace {

template <bool kHourglass, bool kDamping>
[[gnu::always_inline]] inline void node_forces(const NodeForceArrays& a, std::size_t n0,
                                               std::size_t imax) {
  const ElementRowForces& up = a.above;
  const ElementRowForces& down = a.below;
  const double c = a.damping;
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k + 1 < imax; ++k) {  // node i = k + 1
    const std::size_t n = n0 + k, ea = k + 1, eb = k;
    double fx = 0.0, fy = 0.0;
    fx += up.f1x[ea], fy += up.f1y[ea];      // local node 1 of element (i, j)
    fx += up.f2x[eb], fy += up.f2y[eb];      // 2 of (i - 1, j)
    fx -= down.f1x[eb], fy -= down.f1y[eb];  // 3 of (i - 1, j - 1): f3 = -f1
    fx -= down.f2x[ea], fy -= down.f2y[ea];  // 4 of (i, j - 1): f4 = -f2
    a.fint_x[n] = fx, a.fint_y[n] = fy;
    if constexpr (kHourglass) {  // f_k = -Q gamma_k (model.md 2.7.2)
      double hx = 0.0, hy = 0.0;
      const double g1 = hourglass_gamma(0, up.c13[ea], up.c24[ea]);
      const double g2 = hourglass_gamma(1, up.c13[eb], up.c24[eb]);
      const double g3 = hourglass_gamma(2, down.c13[eb], down.c24[eb]);
      const double g4 = hourglass_gamma(3, down.c13[ea], down.c24[ea]);
      hx -= up.qx[ea] * g1, hy -= up.qy[ea] * g1;
      hx -= up.qx[eb] * g2, hy -= up.qy[eb] * g2;
      hx -= down.qx[eb] * g3, hy -= down.qy[eb] * g3;
      hx -= down.qx[ea] * g4, hy -= down.qy[ea] * g4;
      a.fhg_x[n] = hx, a.fhg_y[n] = hy;
      fx += hx, fy += hy;
    }
    if constexpr (kDamping) {
      const double m = a.mass[n];
      fx += a.fres_x[n] - c * m * a.vx[n];
      fy += a.fconst_y[n] - c * m * a.vy[n];
    } else {  // c = 0: the terms c m v above are zeros, which change no sum
      fx += a.fres_x[n];
      fy += a.fconst_y[n];
    }
    a.fx[n] = fx;
    a.fy[n] = fy;
  }
}

// Adds t_m[0 .. count) to the four lanes of s[m] (LaneSum), t_m[k] to lane k mod 4, for the M
// terms m at once (one pass over the terms).
template <std::size_t M>
[[gnu::always_inline]] inline void add_in_lanes(const double* const (&t)[M], std::size_t count,
                                                LaneSum* const (&s)[M]) {
  double l[M][4];
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t q = 0; q < 4; ++q) l[m][q] = s[m]->lane[q];
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4)
    for (std::size_t m = 0; m < M; ++m)
      for (std::size_t q = 0; q < 4; ++q) l[m][q] += t[m][k + q];
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t q = 0; k + q < count; ++q) l[m][q] += t[m][k + q];
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t q = 0; q < 4; ++q) s[m]->lane[q] = l[m][q];
}

// Each node's share of the energy terms, before they are summed.
struct NodeEnergyTerms {
  double internal[kNodeRun], hourglass[kNodeRun], constant[kNodeRun], kinetic[kNodeRun];
};

template <bool kHourglass, bool kKick>
[[gnu::always_inline]] inline void accelerations(const AccelerationArrays& a, std::size_t n0,
                                                 std::size_t count, double kick_dt,
                                                 NodeEnergyTerms& t) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t n = n0 + k;
    const double inv_m = a.inv_mass[n];
    const double free_ax = a.fx[n] * inv_m, free_ay = a.fy[n] * inv_m;  // loaded unconditionally,
    const double ax = a.fixed_x[n] ? 0.0 : free_ax;                     // then selected
    const double ay = a.fixed_y[n] ? 0.0 : free_ay;
    a.ax[n] = ax;
    a.ay[n] = ay;
    const double vcx = a.v_before_x[n] + 0.5 * kick_dt * ax,
                 vcy = a.v_before_y[n] + 0.5 * kick_dt * ay;
    t.internal[k] = (a.fint_x[n] * vcx + a.fint_y[n] * vcy) * kick_dt;
    if constexpr (kHourglass) t.hourglass[k] = (a.fhg_x[n] * vcx + a.fhg_y[n] * vcy) * kick_dt;
    const double m = a.mass[n];
    t.constant[k] = (a.fres_x[n] * vcx + a.fconst_y[n] * vcy) * kick_dt;
    const double v1x = vcx + 0.5 * kick_dt * ax, v1y = vcy + 0.5 * kick_dt * ay;
    t.kinetic[k] = 0.5 * m * (v1x * v1x + v1y * v1y);
    if constexpr (kKick) {  // after the node's last read of v_before (the same array)
      a.kicked_x[n] = a.v_before_x[n] + kick_dt * ax;
      a.kicked_y[n] = a.v_before_y[n] + kick_dt * ay;
    }
  }
}

}  // namespace

WHEELSOIL_MULTIVERSION
void interior_node_forces(const NodeForceArrays& a, std::size_t n0, std::size_t imax) {
  const bool damping = a.damping != 0.0;
  if (a.above.qx)
    damping ? node_forces<true, true>(a, n0, imax) : node_forces<true, false>(a, n0, imax);
  else
    damping ? node_forces<false, true>(a, n0, imax) : node_forces<false, false>(a, n0, imax);
}

WHEELSOIL_MULTIVERSION
void interior_accelerations(const AccelerationArrays& a, std::size_t n0, std::size_t count,
                            double kick_dt, bool hourglass_forces, NodeEnergySums& sums) {
  NodeEnergyTerms terms;
  const bool kick = a.kicked_x != nullptr;
  if (hourglass_forces)
    kick ? accelerations<true, true>(a, n0, count, kick_dt, terms)
         : accelerations<true, false>(a, n0, count, kick_dt, terms);
  else
    kick ? accelerations<false, true>(a, n0, count, kick_dt, terms)
         : accelerations<false, false>(a, n0, count, kick_dt, terms);
  if (hourglass_forces)
    add_in_lanes({terms.internal, terms.hourglass, terms.constant, terms.kinetic}, count,
                 {&sums.internal, &sums.hourglass, &sums.constant, &sums.kinetic});
  else
    add_in_lanes({terms.internal, terms.constant, terms.kinetic}, count,
                 {&sums.internal, &sums.constant, &sums.kinetic});
}

WHEELSOIL_MULTIVERSION
void interior_last_harkness_correction(const LastHarknessArrays& a, const InteriorNodeRun& run,
                                       LaneSum& removed_sum) {
  double removed[kNodeRun];
  const std::size_t n0 = run.n0, ea = run.e0, eb = run.e0 - 1, ec = run.e0 - run.imax - 1,
                    ed = run.e0 - run.imax;
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < run.count; ++k) {
    const std::size_t n = n0 + k;
    double sx = 0.0, sy = 0.0;
    sx += a.mk[0][ea + k] * a.hgx[ea + k], sy += a.mk[0][ea + k] * a.hgy[ea + k];
    sx -= a.mk[1][eb + k] * a.hgx[eb + k], sy -= a.mk[1][eb + k] * a.hgy[eb + k];
    sx += a.mk[2][ec + k] * a.hgx[ec + k], sy += a.mk[2][ec + k] * a.hgy[ec + k];
    sx -= a.mk[3][ed + k] * a.hgx[ed + k], sy -= a.mk[3][ed + k] * a.hgy[ed + k];
    const double m = a.mass[n];
    const double scale = -0.25 * a.kappa / m;
    const double ox = a.vx[n], oy = a.vy[n];
    const double nx = a.fixed_x[n] ? ox : ox + scale * sx;
    const double ny = a.fixed_y[n] ? oy : oy + scale * sy;
    a.vx[n] = nx, a.vy[n] = ny;
    removed[k] = 0.5 * m * (ox * ox + oy * oy - nx * nx - ny * ny);
  }
  add_in_lanes<1>({removed}, run.count, {&removed_sum});
}

}  // namespace wheelsoil
