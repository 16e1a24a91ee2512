#include "solver/node_kernels.hpp"

#include <algorithm>

#include "solver/flanagan_belytschko.hpp"
#include "platform/multiversion.hpp"

namespace wheelsoil {

namespace {

// The forces of one interior node n: the gather of its four elements' forces (fixed order: the
// node as local node 1, 2, 3, 4), the hour-glass forces, gravity, damping, residual force. ea and
// eb: its elements i and i - 1 in the rows' arrays.
struct GatheredForce {
  double int_x, int_y;  // element forces (internal work)
  double hg_x, hg_y;    // hour-glass forces
  double x, y;          // total
};

template <bool kHourglass, bool kDamping>
[[gnu::always_inline]] inline GatheredForce gathered_force(const NodeForceArrays& a, std::size_t n,
                                                           std::size_t ea, std::size_t eb) {
  const ElementRowForces& up = a.above;
  const ElementRowForces& down = a.below;
  GatheredForce g{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double fx = 0.0, fy = 0.0;
  fx += up.f1x[ea], fy += up.f1y[ea];      // local node 1 of element (i, j)
  fx += up.f2x[eb], fy += up.f2y[eb];      // 2 of (i - 1, j)
  fx -= down.f1x[eb], fy -= down.f1y[eb];  // 3 of (i - 1, j - 1): f3 = -f1
  fx -= down.f2x[ea], fy -= down.f2y[ea];  // 4 of (i, j - 1): f4 = -f2
  g.int_x = fx, g.int_y = fy;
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
    g.hg_x = hx, g.hg_y = hy;
    fx += hx, fy += hy;
  }
  if constexpr (kDamping) {
    const double c = a.damping, m = a.mass[n];
    fx += a.fres_x[n] - c * m * a.vx[n];
    fy += a.fconst_y[n] - c * m * a.vy[n];
  } else {  // c = 0: the terms c m v above are zeros, which change no sum
    fx += a.fres_x[n];
    fy += a.fconst_y[n];
  }
  g.x = fx, g.y = fy;
  return g;
}

template <bool kHourglass, bool kDamping>
[[gnu::always_inline]] inline void node_forces(const NodeForceArrays& a, std::size_t n0,
                                               std::size_t imax) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k + 1 < imax; ++k) {  // node i = k + 1
    const std::size_t n = n0 + k;
    const GatheredForce g = gathered_force<kHourglass, kDamping>(a, n, k + 1, k);
    a.fint_x[n] = g.int_x, a.fint_y[n] = g.int_y;
    if constexpr (kHourglass) a.fhg_x[n] = g.hg_x, a.fhg_y[n] = g.hg_y;
    a.fx[n] = g.x;
    a.fy[n] = g.y;
  }
}

// Whether a node of n0 .. n0 + count - 1 has a prescribed velocity component. The kernels below
// read the one-byte flags only for a run that has one: a loop that reads them is vectorised for
// 32 of them at a time, eight vectors of doubles per iteration, which run out of registers; and
// the interior runs of a grid whose prescribed nodes lie on its sides have none.
bool any_prescribed(const std::uint8_t* fixed_x, const std::uint8_t* fixed_y, std::size_t n0,
                    std::size_t count) {
  unsigned any = 0;
  for (std::size_t k = 0; k < count; ++k) any |= unsigned(fixed_x[n0 + k] | fixed_y[n0 + k]);
  return any != 0;
}

// a = F/m of one component, zero where prescribed (with kPrescribed): the F/m of every node is
// formed unconditionally, then selected. The one form of both acceleration kernels below.
template <bool kPrescribed>
[[gnu::always_inline]] inline double acceleration(double force, double inv_mass,
                                                  std::uint8_t fixed) {
  const double free = force * inv_mass;
  return kPrescribed && fixed ? 0.0 : free;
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

template <bool kHourglass, bool kKick, bool kPrescribed>
[[gnu::always_inline]] inline void accelerations(const AccelerationArrays& a, std::size_t n0,
                                                 std::size_t count, double kick_dt,
                                                 NodeEnergyTerms& t) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t n = n0 + k;
    const double inv_m = a.inv_mass[n];
    const double ax = acceleration<kPrescribed>(a.fx[n], inv_m, a.fixed_x[n]);
    const double ay = acceleration<kPrescribed>(a.fy[n], inv_m, a.fixed_y[n]);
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

// Each node's parts of the work coefficients (NodeWorkCoefficients), before they are summed.
struct NodeWorkTerms {
  double internal_v[kNodeRun], internal_a[kNodeRun], hourglass_v[kNodeRun], hourglass_a[kNodeRun],
      constant_v[kNodeRun], constant_a[kNodeRun];
};

// The gather of node_forces and the acceleration of accelerations (the same operations: the same
// bits) of the run of `count` nodes from node n0 + k0, with the parts of their work terms.
template <bool kHourglass, bool kPrescribed>
[[gnu::always_inline]] inline void node_accelerations(const NodeForceArrays& f,
                                                      const NodeAccelerationArrays& a,
                                                      std::size_t n0, std::size_t k0,
                                                      std::size_t count, NodeWorkTerms& t) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t q = 0; q < count; ++q) {
    const std::size_t k = k0 + q, n = n0 + k;
    const GatheredForce g = gathered_force<kHourglass, false>(f, n, k + 1, k);
    const double inv_m = a.inv_mass[n];
    const double ax = acceleration<kPrescribed>(g.x, inv_m, a.fixed_x[n]);
    const double ay = acceleration<kPrescribed>(g.y, inv_m, a.fixed_y[n]);
    a.ax[n] = ax;
    a.ay[n] = ay;
    const double vbx = a.v_before_x[n], vby = a.v_before_y[n];
    t.internal_v[q] = g.int_x * vbx + g.int_y * vby;
    t.internal_a[q] = g.int_x * ax + g.int_y * ay;
    if constexpr (kHourglass) {
      t.hourglass_v[q] = g.hg_x * vbx + g.hg_y * vby;
      t.hourglass_a[q] = g.hg_x * ax + g.hg_y * ay;
    }
    const double cx = f.fres_x[n], cy = f.fconst_y[n];
    t.constant_v[q] = cx * vbx + cy * vby;
    t.constant_a[q] = cx * ax + cy * ay;
  }
}

template <bool kKick>
[[gnu::always_inline]] inline void kick(const KickArrays& a, std::size_t n0, std::size_t count,
                                        double kick_dt, double* kinetic) {
  WHEELSOIL_INDEPENDENT_ITERATIONS
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t n = n0 + k;
    const double v1x = a.v_before_x[n] + kick_dt * a.ax[n],
                 v1y = a.v_before_y[n] + kick_dt * a.ay[n];
    kinetic[k] = 0.5 * a.mass[n] * (v1x * v1x + v1y * v1y);
    if constexpr (kKick) a.kicked_x[n] = v1x, a.kicked_y[n] = v1y;  // the arrays of v_before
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
  const bool prescribed = any_prescribed(a.fixed_x, a.fixed_y, n0, count);
  auto run = [&]<bool kHourglass, bool kKick>() {
    prescribed ? accelerations<kHourglass, kKick, true>(a, n0, count, kick_dt, terms)
               : accelerations<kHourglass, kKick, false>(a, n0, count, kick_dt, terms);
  };
  if (hourglass_forces)
    kick ? run.operator()<true, true>() : run.operator()<true, false>();
  else
    kick ? run.operator()<false, true>() : run.operator()<false, false>();
  if (hourglass_forces)
    add_in_lanes({terms.internal, terms.hourglass, terms.constant, terms.kinetic}, count,
                 {&sums.internal, &sums.hourglass, &sums.constant, &sums.kinetic});
  else
    add_in_lanes({terms.internal, terms.constant, terms.kinetic}, count,
                 {&sums.internal, &sums.constant, &sums.kinetic});
}

WHEELSOIL_MULTIVERSION
void interior_node_accelerations(const NodeForceArrays& f, const NodeAccelerationArrays& a,
                                 std::size_t n0, std::size_t imax, NodeWorkCoefficients& w) {
  NodeWorkTerms t;
  const bool hourglass = f.above.qx != nullptr;
  for (std::size_t k0 = 0; k0 + 1 < imax; k0 += kNodeRun) {
    const std::size_t count = std::min(kNodeRun, imax - 1 - k0);
    const bool prescribed = any_prescribed(a.fixed_x, a.fixed_y, n0 + k0, count);
    if (hourglass) {
      prescribed ? node_accelerations<true, true>(f, a, n0, k0, count, t)
                 : node_accelerations<true, false>(f, a, n0, k0, count, t);
      add_in_lanes(
          {t.internal_v, t.internal_a, t.hourglass_v, t.hourglass_a, t.constant_v, t.constant_a},
          count,
          {&w.internal_v, &w.internal_a, &w.hourglass_v, &w.hourglass_a, &w.constant_v,
           &w.constant_a});
    } else {
      prescribed ? node_accelerations<false, true>(f, a, n0, k0, count, t)
                 : node_accelerations<false, false>(f, a, n0, k0, count, t);
      add_in_lanes({t.internal_v, t.internal_a, t.constant_v, t.constant_a}, count,
                   {&w.internal_v, &w.internal_a, &w.constant_v, &w.constant_a});
    }
  }
}

WHEELSOIL_MULTIVERSION
void interior_kick(const KickArrays& a, std::size_t n0, std::size_t count, double kick_dt,
                   LaneSum& kinetic) {
  double terms[kNodeRun];
  a.kicked_x ? kick<true>(a, n0, count, kick_dt, terms) : kick<false>(a, n0, count, kick_dt, terms);
  add_in_lanes<1>({terms}, count, {&kinetic});
}

namespace {

template <bool kPrescribed>
[[gnu::always_inline]] inline void last_harkness_correction(const LastHarknessArrays& a,
                                                            const InteriorNodeRun& run,
                                                            double* removed) {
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
    const double nx = kPrescribed && a.fixed_x[n] ? ox : ox + scale * sx;
    const double ny = kPrescribed && a.fixed_y[n] ? oy : oy + scale * sy;
    a.vx[n] = nx, a.vy[n] = ny;
    removed[k] = 0.5 * m * (ox * ox + oy * oy - nx * nx - ny * ny);
  }
}

}  // namespace

WHEELSOIL_MULTIVERSION
void interior_last_harkness_correction(const LastHarknessArrays& a, const InteriorNodeRun& run,
                                       LaneSum& removed_sum) {
  double removed[kNodeRun];
  any_prescribed(a.fixed_x, a.fixed_y, run.n0, run.count)
      ? last_harkness_correction<true>(a, run, removed)
      : last_harkness_correction<false>(a, run, removed);
  add_in_lanes<1>({removed}, run.count, {&removed_sum});
}

WHEELSOIL_MULTIVERSION
bool nodes_finite(const double* ux, const double* uy, const double* vx, const double* vy,
                  const double* ax, const double* ay, std::size_t count) {
  double zero_if_finite = 0.0;
#pragma omp simd reduction(+ : zero_if_finite)
  for (std::size_t n = 0; n < count; ++n)
    zero_if_finite += (ux[n] + uy[n] + vx[n] + vy[n] + ax[n] + ay[n]) * 0.0;
  return zero_if_finite == 0.0;
}

}  // namespace wheelsoil
