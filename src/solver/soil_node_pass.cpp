// SoilModel: the node pass, the accelerations and the kick (model.md 2.5, 2.8).
#include "solver/soil_model.hpp"

#include <malloc.h>
#include <omp.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include "boundary/transmitting_boundary.hpp"
#include "material/incremental_rotation.hpp"
#include "material/plastic_state.hpp"
#include "solver/dof_updates.hpp"
#include "solver/element_geometry.hpp"
#include "solver/element_quality.hpp"
#include "solver/flanagan_belytschko.hpp"
#include "solver/node_kernels.hpp"
#include "solver/soil_sides.hpp"

namespace wheelsoil {

NodeForceArrays SoilModel::node_force_arrays() {
  return {.above = {},
          .below = {},
          .mass = nodes_.mass.data(),
          .vx = nodes_.vx.data(),
          .vy = nodes_.vy.data(),
          .fres_x = fres_x_.data(),
          .fconst_y = fconst_y_.data(),
          .fint_x = fint_x_.data(),
          .fint_y = fint_y_.data(),
          .fhg_x = fhg_x_.data(),
          .fhg_y = fhg_y_.data(),
          .fx = nodes_.fx.data(),
          .fy = nodes_.fy.data(),
          .damping = settings_.damping};
}

void SoilModel::gather_interior_row(const NodeForceArrays& a, std::size_t j) {
  const std::size_t n0 = mesh_.node(1, int(j)), imax = std::size_t(mesh_.imax);
  if (!interior_accelerated_) return interior_node_forces(a, n0, imax);
  const NodeAccelerationArrays acc{.inv_mass = inv_mass_.data(),
                                   .fixed_x = nodes_.fixed_x.data(),
                                   .fixed_y = nodes_.fixed_y.data(),
                                   .v_before_x = accelerated_with_.v_half_x,
                                   .v_before_y = accelerated_with_.v_half_y,
                                   .ax = nodes_.ax.data(),
                                   .ay = nodes_.ay.data()};
  row_work_[j] = NodeWorkCoefficients{};
  interior_node_accelerations(a, acc, n0, imax, row_work_[j]);
}

void SoilModel::node_pass(std::optional<double> boundary_time) {
  // The nodes the element pass did not gather: the sides of the grid, and the rows between the
  // threads' bands, on the team, each member the node rows of its band. The interior nodes of
  // the rows between bands first (no boundary force acts on them; they get their accelerations
  // here too when the element pass makes them, gather_interior_row), and the forces of the
  // boundary edges that start in its rows at `boundary_time`, if given (their nodes' data were
  // written on its own processor). After a barrier, each member adds the edges' forces at the
  // boundary nodes of its rows, edge by edge in edge order (the sums of a node shared by two
  // edges are those of one thread), then makes the side nodes, which add the boundary forces.
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  const NodeForceArrays gather = node_force_arrays();
  ThreadTeam& team = thread_team();
  auto rows = [&](std::size_t m) {
    const auto [j0, j1] = node_rows_of(m);
    for (std::size_t j = std::max<std::size_t>(j0, 1);
         imax >= 2 && j < std::min(j1, std::size_t(jmax)); ++j)
      if (!interior_row_done_[j]) {
        NodeForceArrays a = gather;
        a.above = row_forces(stored_row(j), j);
        a.below = row_forces(stored_row(j - 1), j - 1);
        gather_interior_row(a, j);
      }
    if (boundary_time) {
      const std::size_t row = std::size_t(imax) + 1;
      boundary_edge_terms(*boundary_time, j0 * row, j1 * row);
      team.barrier();
      add_boundary_edge_terms(*boundary_time, j0 * row, j1 * row);
    }
    for (int j = int(j0); j < int(j1); ++j) {
      if (j == 0 || j == jmax || imax < 2) {
        for (int i = 0; i <= imax; ++i) side_node_force(i, j);
      } else {
        side_node_force(0, j);
        side_node_force(imax, j);
      }
    }
  };
  team.run(rows);
}

// Any node: the scalar form of accelerations_from_forces, with the dashpots of the boundary and
// the damping; adds the node's energy terms to r.
void SoilModel::any_node_acceleration(int i, int j, double kick_dt, const double* vbx,
                                      const double* vby, double* kicked_x, double* kicked_y,
                                      RowEnergy& r) {
  const double c = settings_.damping;
  const bool hourglass_forces = hourglass_forces_active();
  const std::size_t n = mesh_.node(i, j);
  const double m = nodes_.mass[n];
  const bool on_boundary = on_boundary_[n] != 0;  // the boundary arrays are read only there
  const double dash_x = on_boundary ? dash_x_[n] : 0.0, dash_y = on_boundary ? dash_y_[n] : 0.0;
  const double dx = dash_x + c * m, dy = dash_y + c * m;
  const bool implicit = !coupled_[n] && (dx > 0.0 || dy > 0.0);
  double ax = 0.0, ay = 0.0, ex = 0.0, ey = 0.0;  // e: the velocity the forces used
  if (implicit) {
    const double vx = nodes_.vx[n], vy = nodes_.vy[n];
    if (!nodes_.fixed_x[n]) ax = (nodes_.fx[n] + dx * (vx - vbx[n])) / (m + 0.5 * kick_dt * dx);
    if (!nodes_.fixed_y[n]) ay = (nodes_.fy[n] + dy * (vy - vby[n])) / (m + 0.5 * kick_dt * dy);
    ex = vbx[n] + 0.5 * kick_dt * ax, ey = vby[n] + 0.5 * kick_dt * ay;
    if (on_boundary) {
      const double bx = fbnd_x_[n] + dash_x * (vx - ex), by = fbnd_y_[n] + dash_y * (vy - ey);
      r.boundary -= (bx * ex + by * ey) * kick_dt;
    }
  } else {
    const double inv_m = inv_mass_[n];
    if (!nodes_.fixed_x[n]) ax = nodes_.fx[n] * inv_m;
    if (!nodes_.fixed_y[n]) ay = nodes_.fy[n] * inv_m;
    if (c > 0.0 || on_boundary) ex = nodes_.vx[n], ey = nodes_.vy[n];
    if (on_boundary)
      r.boundary -= (fbnd_x_[n] * (vbx[n] + 0.5 * kick_dt * ax) +
                     fbnd_y_[n] * (vby[n] + 0.5 * kick_dt * ay)) *
                    kick_dt;
  }
  nodes_.ax[n] = ax;
  nodes_.ay[n] = ay;
  const double vcx = vbx[n] + 0.5 * kick_dt * ax, vcy = vby[n] + 0.5 * kick_dt * ay;
  if (c > 0.0) r.damping += c * m * (ex * vcx + ey * vcy) * kick_dt;
  if (on_boundary) {
    r.load += (fload_x_[n] * vcx + fload_y_[n] * vcy) * kick_dt;
    r.base -= (fbase_x_[n] * vcx + fbase_y_[n] * vcy) * kick_dt;  // stored in the springs
  }
  r.internal -= (fint_x_[n] * vcx + fint_y_[n] * vcy) * kick_dt;
  if (hourglass_forces) r.hourglass -= (fhg_x_[n] * vcx + fhg_y_[n] * vcy) * kick_dt;
  r.constant += (fres_x_[n] * vcx + fconst_y_[n] * vcy) * kick_dt;
  const double v1x = vcx + 0.5 * kick_dt * ax, v1y = vcy + 0.5 * kick_dt * ay;
  r.kinetic += 0.5 * m * (v1x * v1x + v1y * v1y);
  if (kicked_x) kicked_x[n] = vbx[n] + kick_dt * ax, kicked_y[n] = vby[n] + kick_dt * ay;
}

AccelerationArrays SoilModel::acceleration_arrays(const double* vbx, const double* vby,
                                                  double* kicked_x, double* kicked_y) {
  return {.fx = nodes_.fx.data(),
          .fy = nodes_.fy.data(),
          .mass = nodes_.mass.data(),
          .inv_mass = inv_mass_.data(),
          .fixed_x = nodes_.fixed_x.data(),
          .fixed_y = nodes_.fixed_y.data(),
          .v_before_x = vbx,
          .v_before_y = vby,
          .fint_x = fint_x_.data(),
          .fint_y = fint_y_.data(),
          .fhg_x = fhg_x_.data(),
          .fhg_y = fhg_y_.data(),
          .fres_x = fres_x_.data(),
          .fconst_y = fconst_y_.data(),
          .ax = nodes_.ax.data(),
          .ay = nodes_.ay.data(),
          .kicked_x = kicked_x,
          .kicked_y = kicked_y};
}

void SoilModel::accelerations_from_forces(double kick_dt, const double* vbx, const double* vby,
                                          double* kicked_x, double* kicked_y) {
  // The velocity-proportional forces (transmitting-boundary dashpots, mass-proportional damping)
  // were evaluated with the integer-step velocity v; their part proportional to the node's own
  // velocity is re-evaluated at the centred velocity of the coming update,
  // v_c = v_before + (kick/2) a, which makes the dashpots unconditionally stable (explicitly,
  // a boundary corner node is unstable once D dt / m exceeds 1, which a safety factor of 0.5
  // reaches on a square grid):
  //   m a = F + D (v - v_c)  =>  a = (F + D (v - v_before)) / (m + D kick/2).
  // Energies: every force F is booked with its discrete work over the update, F . v_c kick, so
  // that the kinetic energy after the update equals the kinetic energy before it plus the work
  // of all forces, exactly (the energy statement of the scheme; model.md 12 energy columns).
  // Nodes coupled to the wheel keep a = F/m (its equations used F).
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  const double c = settings_.damping;
  const bool hourglass_forces = hourglass_forces_active();
  // Interior nodes of an undamped soil (no dashpot there): the vector kernel, whose terms are
  // summed in four lanes over the row (node_kernels.hpp, LaneSum); or, when the element pass
  // made their accelerations and work coefficients, the kick.
  if (interior_accelerated_ &&
      (vbx != accelerated_with_.v_half_x || vby != accelerated_with_.v_half_y))
    throw std::logic_error(
        "SoilModel::accelerations_from_forces: the velocities before the update must be the "
        "half-step velocities of the drift of the last evaluate_forces");
  const AccelerationArrays arrays = acceleration_arrays(vbx, vby, kicked_x, kicked_y);
  auto interior_nodes = [&](int j, RowEnergy& r) {
    if (interior_accelerated_) return interior_kick_and_work(j, kick_dt, arrays, r);
    NodeEnergySums sums;
    for (std::size_t i = 1; i < std::size_t(imax); i += kNodeRun)
      interior_accelerations(arrays, mesh_.node(int(i), j),
                             std::min(kNodeRun, std::size_t(imax) - i), kick_dt, hourglass_forces,
                             sums);
    r.internal -= sums.internal.combined();
    if (hourglass_forces) r.hourglass -= sums.hourglass.combined();
    r.constant += sums.constant.combined();
    r.kinetic += sums.kinetic.combined();
  };
  auto row = [&](int j) {
    RowEnergy r;
    if (j == 0 || j == jmax || imax < 2 || c != 0.0) {
      for (int i = 0; i <= imax; ++i)
        any_node_acceleration(i, j, kick_dt, vbx, vby, kicked_x, kicked_y, r);
    } else {
      any_node_acceleration(0, j, kick_dt, vbx, vby, kicked_x, kicked_y, r);
      interior_nodes(j, r);
      any_node_acceleration(imax, j, kick_dt, vbx, vby, kicked_x, kicked_y, r);
    }
    double* terms = &row_energy_[kEnergyTerms * std::size_t(j)];
    terms[0] = r.boundary, terms[1] = r.damping, terms[2] = r.load, terms[3] = r.internal,
    terms[4] = r.constant, terms[5] = r.kinetic, terms[6] = r.hourglass, terms[7] = r.base;
  };
  ThreadTeam& team = thread_team();
  auto rows = [&](std::size_t t) {
    const auto [j0, j1] = node_rows_of(t);
    for (std::size_t j = j0; j < j1; ++j) row(int(j));
  };
  team.run(rows);
  double total[kEnergyTerms] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (int j = 0; j <= jmax; ++j)  // in row order: the same sums for any thread count
    for (std::size_t k = 0; k < kEnergyTerms; ++k)
      total[k] += row_energy_[kEnergyTerms * std::size_t(j) + k];
  energies_.boundary += total[0];
  energies_.damping += total[1];
  energies_.surface_load_work += total[2];
  energies_.internal_work += total[3];
  energies_.constant_force_work += total[4];
  kinetic_after_update_ = total[5];
  energies_.hourglass += total[6];
  energies_.base += total[7];
}

void SoilModel::interior_kick_and_work(int j, double kick_dt, const AccelerationArrays& arrays,
                                       RowEnergy& r) const {
  const KickArrays kick{.mass = arrays.mass,
                        .ax = arrays.ax,
                        .ay = arrays.ay,
                        .v_before_x = arrays.v_before_x,
                        .v_before_y = arrays.v_before_y,
                        .kicked_x = arrays.kicked_x,
                        .kicked_y = arrays.kicked_y};
  LaneSum kinetic;
  const std::size_t imax = std::size_t(mesh_.imax);
  for (std::size_t i = 1; i < imax; i += kNodeRun)
    interior_kick(kick, mesh_.node(int(i), j), std::min(kNodeRun, imax - i), kick_dt, kinetic);
  r.kinetic += kinetic.combined();
  // The work of each force over the update, F . (v_before + (kick/2) a) kick, from the row's
  // sums of F . v_before and F . a (node_kernels.hpp, NodeWorkCoefficients).
  const NodeWorkCoefficients& w = row_work_[std::size_t(j)];
  auto work = [kick_dt](const LaneSum& v, const LaneSum& a) {
    return (v.combined() + 0.5 * kick_dt * a.combined()) * kick_dt;
  };
  r.internal -= work(w.internal_v, w.internal_a);
  if (hourglass_forces_active()) r.hourglass -= work(w.hourglass_v, w.hourglass_a);
  r.constant += work(w.constant_v, w.constant_a);
}

void SoilModel::enforce_prescribed(double* vx, double* vy) const {
  const std::size_t nn = node_count();
  for (std::size_t n = 0; n < nn; ++n) {
    if (nodes_.fixed_x[n]) vx[n] = 0.0;
    if (nodes_.fixed_y[n]) vy[n] = 0.0;
  }
}

}  // namespace wheelsoil
