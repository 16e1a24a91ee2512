// SoilModel: hour-glass control, its shapes and the Last-Harkness velocity correction (model.md 2.7).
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

bool SoilModel::hourglass_shapes_per_step() const {
  return hourglass_forces_active() &&
         !(settings_.hourglass == HourglassControl::flanagan_belytschko &&
           settings_.kinematics == Kinematics::small_strain);
}

bool SoilModel::hourglass_forces_active() const {
  return (settings_.hourglass == HourglassControl::flanagan_belytschko ||
          settings_.hourglass == HourglassControl::flanagan_belytschko_viscous ||
          settings_.hourglass == HourglassControl::assumed_strain) &&
         settings_.hourglass_strength > 0.0;
}

void SoilModel::initial_hourglass_shapes() {
  hg_stiffness_.assign(element_count(), 0.0);
  for (std::size_t e = 0; e < element_count(); ++e) initial_hourglass_shape(e);
}

void SoilModel::initial_hourglass_shape(std::size_t e) {
  // The constant shape and stiffness of the small-strain stiffness form (model.md 2.7.2).
  const double s = settings_.hourglass_strength, c11 = model_->constrained_modulus();
  const auto nd = mesh_.element_nodes(e);
  ElementGeometry g;
  for (int q = 0; q < 4; ++q) g.x[q] = mesh_.x[nd[q]], g.y[q] = mesh_.y[nd[q]];
  const MeanGradient grad = g.mean_gradient();
  const HourglassCoefficients c = hourglass_coefficients(g, grad);
  hg_c13_[e] = c.c13, hg_c24_[e] = c.c24;
  hg_stiffness_[e] = s * c11 * hourglass_beta(grad, area0_[e]);
}

void SoilModel::apply_hourglass_correction(double* vx, double* vy) {
  if (settings_.hourglass != HourglassControl::last_harkness || settings_.hourglass_strength == 0.0)
    return;
  const int imax = mesh_.imax, jmax = mesh_.jmax;
  const double kappa = settings_.hourglass_strength;
  const LastHarknessArrays arrays{
      .mk = {mk_[0].data(), mk_[1].data(), mk_[2].data(), mk_[3].data()},
      .hgx = hgx_.data(),
      .hgy = hgy_.data(),
      .mass = nodes_.mass.data(),
      .fixed_x = nodes_.fixed_x.data(),
      .fixed_y = nodes_.fixed_y.data(),
      .vx = vx,
      .vy = vy,
      .kappa = kappa};
  // A node on a side of the grid: the scalar form, for any set of elements.
  auto side_node = [&](int i, int j) {
    const std::size_t n = mesh_.node(i, j);
    double sx = 0.0, sy = 0.0;
    if (i < imax && j < jmax) {
      const std::size_t e = mesh_.element(i, j);
      sx += mk_[0][e] * hgx_[e], sy += mk_[0][e] * hgy_[e];
    }
    if (i > 0 && j < jmax) {
      const std::size_t e = mesh_.element(i - 1, j);
      sx -= mk_[1][e] * hgx_[e], sy -= mk_[1][e] * hgy_[e];
    }
    if (i > 0 && j > 0) {
      const std::size_t e = mesh_.element(i - 1, j - 1);
      sx += mk_[2][e] * hgx_[e], sy += mk_[2][e] * hgy_[e];
    }
    if (i < imax && j > 0) {
      const std::size_t e = mesh_.element(i, j - 1);
      sx -= mk_[3][e] * hgx_[e], sy -= mk_[3][e] * hgy_[e];
    }
    const double m = nodes_.mass[n];
    const double scale = -0.25 * kappa / m;
    const double ox = vx[n], oy = vy[n];
    if (!nodes_.fixed_x[n]) vx[n] += scale * sx;
    if (!nodes_.fixed_y[n]) vy[n] += scale * sy;
    return 0.5 * m * (ox * ox + oy * oy - vx[n] * vx[n] - vy[n] * vy[n]);
  };
  double* row_removed = row_sums_.data();
  ThreadTeam& team = thread_team();
  auto correction = [&](std::size_t t) {
    // Element hour-glass amplitudes (model.md 2.7.1), chunk by chunk.
    const auto [e0, e1] = element_rows_of(t);  // the chunks of its band's element rows
    for (std::size_t b = e0 * chunks_per_row_; b < e1 * chunks_per_row_; ++b)
      last_harkness_amplitudes_chunk(mesh_.x.data(), mesh_.y.data(), nodes_.ux.data(),
                                     nodes_.uy.data(), vx, vy, chunks_[b], hgx_.data(),
                                     hgy_.data());
    // Nodal correction: mass-weighted average of the local corrections dv_k,e = -(h/4) G_k; the
    // kinetic energy removed, summed per row (the interior nodes in four lanes).
    team.barrier();
    const auto [j0, j1] = node_rows_of(t);
    for (int j = int(j0); j < int(j1); ++j) {
      double removed = 0.0;
      if (j == 0 || j == jmax || imax < 2) {
        for (int i = 0; i <= imax; ++i) removed += side_node(i, j);
      } else {
        removed += side_node(0, j);
        LaneSum interior;  // in four lanes (node_kernels.hpp)
        for (std::size_t i = 1; i < std::size_t(imax); i += kNodeRun)
          interior_last_harkness_correction(arrays,
                                            {.n0 = mesh_.node(int(i), j),
                                             .e0 = mesh_.element(int(i), j),
                                             .imax = std::size_t(imax),
                                             .count = std::min(kNodeRun, std::size_t(imax) - i)},
                                            interior);
        removed += interior.combined();
        removed += side_node(imax, j);
      }
      row_removed[j] = removed;
    }
  };
  team.run(correction);
  energies_.hourglass += sum_rows(row_sums_);
}

}  // namespace wheelsoil
