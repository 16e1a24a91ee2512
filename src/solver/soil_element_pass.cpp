// SoilModel: the element pass of an evaluation, by bands of rows on the thread team (architecture.md "One time step"; model.md 2.4).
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

void SoilModel::make_element_chunks() {
  // Each grid row is cut into ceil(imax / kElementChunk) chunks of nearly equal length (a row of
  // 400 elements gives 4 chunks of 100, not 3 of 128 and one of 16).
  const std::size_t imax = std::size_t(mesh_.imax), row = imax + 1;
  const std::size_t per_row = (imax + kElementChunk - 1) / kElementChunk;
  for (std::size_t j = 0; j < std::size_t(mesh_.jmax); ++j) {
    for (std::size_t c = 0; c < per_row; ++c) {
      const std::size_t i0 = c * imax / per_row, i1 = (c + 1) * imax / per_row;
      chunks_.push_back(
          {.e0 = j * imax + i0, .node0 = j * row + i0, .nodes_per_row = row, .count = i1 - i0});
    }
  }
  chunks_per_row_ = per_row;
}

TeamSlice SoilModel::element_rows_of(std::size_t member) const {
  const std::size_t rows = std::size_t(mesh_.jmax), members = team_->size();
  if (bands_.rows() != rows || bands_.members() != members)
    return team_slice(rows, member, members);
  return bands_.band(member);
}

TeamSlice SoilModel::node_rows_of(std::size_t member) const {
  const TeamSlice band = element_rows_of(member);
  return {band.begin, member + 1 == team_->size() ? std::size_t(mesh_.jmax) + 1 : band.end};
}

ThreadTeam& SoilModel::thread_team() {
  team_->resize(parallel_ ? std::size_t(omp_get_max_threads()) : 1);
  return *team_;
}

void SoilModel::reserve_row_buffers(std::size_t threads) {
  const std::size_t size = threads * 2 * kRowBufferArrays * std::size_t(mesh_.imax);
  if (row_buffers_.size() < size) row_buffers_.assign(size, 0.0);
}

ElementRowOutputs SoilModel::row_buffer(std::size_t thread, std::size_t j) {
  const std::size_t imax = std::size_t(mesh_.imax);
  double* base = row_buffers_.data() + (2 * thread + j % 2) * kRowBufferArrays * imax;
  const bool shapes = hourglass_shapes_per_step();
  return {.f1x = base,
          .f1y = base + imax,
          .f2x = base + 2 * imax,
          .f2y = base + 3 * imax,
          .c13 = shapes ? base + 4 * imax : nullptr,
          .c24 = shapes ? base + 5 * imax : nullptr};
}

ElementRowForces SoilModel::row_forces(const ElementRowOutputs& buffer, std::size_t j) const {
  ElementRowForces r{.f1x = buffer.f1x,
                     .f1y = buffer.f1y,
                     .f2x = buffer.f2x,
                     .f2y = buffer.f2y,
                     .qx = nullptr,
                     .qy = nullptr,
                     .c13 = nullptr,
                     .c24 = nullptr};
  if (hourglass_forces_active()) {
    const std::size_t e0 = j * std::size_t(mesh_.imax);
    r.qx = hg_qx_.data() + e0, r.qy = hg_qy_.data() + e0;
    r.c13 = buffer.c13 ? buffer.c13 : hg_c13_.data() + e0;  // shapes per step, else constant
    r.c24 = buffer.c24 ? buffer.c24 : hg_c24_.data() + e0;
  }
  return r;
}

ElementRowOutputs SoilModel::stored_row(std::size_t j) {
  const std::size_t e0 = j * std::size_t(mesh_.imax);
  const bool shapes = hourglass_shapes_per_step();
  return {.f1x = f1x_.data() + e0,
          .f1y = f1y_.data() + e0,
          .f2x = f2x_.data() + e0,
          .f2y = f2y_.data() + e0,
          .c13 = shapes ? hg_c13_.data() + e0 : nullptr,
          .c24 = shapes ? hg_c24_.data() + e0 : nullptr};
}

void SoilModel::keep_for_side_nodes(std::size_t j, const ElementRowOutputs& row, bool whole_row) {
  const ElementRowOutputs to = stored_row(j);
  const std::size_t imax = std::size_t(mesh_.imax);
  auto keep = [&](std::size_t i) {
    to.f1x[i] = row.f1x[i], to.f1y[i] = row.f1y[i], to.f2x[i] = row.f2x[i], to.f2y[i] = row.f2y[i];
    if (to.c13) to.c13[i] = row.c13[i], to.c24[i] = row.c24[i];
  };
  if (whole_row) {
    for (std::size_t i = 0; i < imax; ++i) keep(i);
  } else {
    keep(0);
    keep(imax - 1);
  }
}

ElementPassArrays SoilModel::element_pass_arrays() {
  const bool shapes = hourglass_forces_active() && !hourglass_shapes_per_step();
  return {.x = mesh_.x.data(),
          .y = mesh_.y.data(),
          .ux = nodes_.ux.data(),
          .uy = nodes_.uy.data(),
          .ux_prev = ux_prev_.data(),
          .uy_prev = uy_prev_.data(),
          .vx = nodes_.vx.data(),
          .vy = nodes_.vy.data(),
          .area0 = area0_.data(),
          .gx13 = gx13_.data(),
          .gx24 = gx24_.data(),
          .gy13 = gy13_.data(),
          .gy24 = gy24_.data(),
          .hg_stiffness0 = hg_stiffness_.data(),
          .hg_c13 = shapes ? hg_c13_.data() : nullptr,
          .hg_c24 = shapes ? hg_c24_.data() : nullptr,
          .area = area_.data(),
          .density = density_.data(),
          .hg_qx = hg_qx_.data(),
          .hg_qy = hg_qy_.data(),
          .rho0 = settings_.density,
          .c11 = model_->constrained_modulus(),
          .stable_c11 = stable_modulus_ = model_->stable_step_modulus(),
          .bending_modulus = bending_modulus(),
          .hourglass_strength = settings_.hourglass_strength,
          .measure_quality = measures_quality_now()};
}

ElementHourglass SoilModel::element_hourglass() const {
  if (!hourglass_forces_active()) return ElementHourglass::none;
  switch (settings_.hourglass) {
    case HourglassControl::flanagan_belytschko_viscous: return ElementHourglass::viscous;
    case HourglassControl::assumed_strain: return ElementHourglass::assumed_strain;
    default: return ElementHourglass::stiffness;
  }
}

void SoilModel::element_pass(double dt_since_last, const SoilDrift* drift) {
  // Generalised hour-glass forces Q of the Flanagan-Belytschko forms (model.md 2.7.2), in the
  // kinematics of each chunk:
  //  - stiffness form, small strain: a linear spring on the initial geometry, Q = k_hg,0 q with
  //    q = sum gamma_0,k u_k, like the small-strain stress (an exactly conservative force); gamma_0
  //    and k_hg,0 are constant (initial_hourglass_shapes);
  //  - stiffness form, updated Lagrangian: Q accumulated from the displacement increments on the
  //    current geometry and turned with the element (Hughes-Winget, as the stress): a Q left in
  //    place while the element turns would push along the wrong axis;
  //  - viscous form: Q from the velocities of this evaluation, on the current geometry.
  //
  // The threads take bands of whole grid rows. Once a thread has a row of elements, it gathers
  // the forces of the interior nodes between that row and the one before, if that one is its own
  // too: the element forces go from the element pass to the nodes through a buffer of two rows
  // in the cache, not through memory. The whole-mesh arrays keep what the nodes on the sides and
  // between the bands need (node_pass): the first and last row of each band and the first and
  // last element of every row.
  //
  // With a drift, each thread drifts the node rows of its band, row j + 1 just before element row j
  // reads it; the first row of each band before a barrier, since the band before reads it too
  // (and the last node row of the grid with the last band).
  const bool updated_lagrangian = settings_.kinematics == Kinematics::updated_lagrangian;
  const ElementHourglass hourglass = element_hourglass();
  const ElementPassArrays arrays = element_pass_arrays();
  ElementFields f = fields_view();
  const std::size_t rows = std::size_t(mesh_.jmax);
  ThreadTeam& team = thread_team();
  reserve_row_buffers(team.size());
  if (bands_.rows() != rows || bands_.members() != team.size()) bands_.reset(rows, team.size());
  std::fill(interior_row_done_.begin(), interior_row_done_.end(), 0);
  NodeForceArrays gather = node_force_arrays();
  auto band = [&](std::size_t t) {
    const auto [j0, j1] = element_rows_of(t);
    if (drift) {
      if (j0 < j1) drift_node_row(*drift, j0);
      team.barrier();
    }
    const auto began = std::chrono::steady_clock::now();
    for (std::size_t j = j0; j < j1; ++j) {
      if (drift && (j + 1 < j1 || j + 1 == rows)) drift_node_row(*drift, j + 1);
      const ElementRowOutputs row = row_buffer(t, j);
      for (std::size_t b = j * chunks_per_row_; b < (j + 1) * chunks_per_row_; ++b)
        element_chunk_pass(b, updated_lagrangian, hourglass, arrays, f, dt_since_last,
                           offset(row, chunks_[b].e0 - j * std::size_t(mesh_.imax)));
      keep_for_side_nodes(j, row, j == j0 || j + 1 == j1);
      if (j > j0 && mesh_.imax >= 2) {
        NodeForceArrays a = gather;
        a.above = row_forces(row, j);
        a.below = row_forces(row_buffer(t, j - 1), j - 1);
        gather_interior_row(a, j);
        interior_row_done_[j] = 1;
      }
      // The displacement increments of the next evaluation: node row j once both its element
      // rows j - 1 and j have read ux_prev (the first row of a band, and the last node row, once
      // every thread is through, below).
      if (updated_lagrangian && j > j0) keep_displacement_of_node_row(j);
    }
    bands_.record(t,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
    if (updated_lagrangian) {
      team.barrier();
      keep_displacement_of_node_row(j0);
      if (t + 1 == team.size()) keep_displacement_of_node_row(rows);
    }
  };
  team.run(band);
  bands_.rebalance();
}

void SoilModel::drift_node_row(const SoilDrift& drift, std::size_t j) {
  const std::size_t n0 = j * std::size_t(mesh_.imax + 1), count = std::size_t(mesh_.imax + 1);
  drift_and_extrapolate(nodes_.ux.data() + n0, nodes_.vx.data() + n0, drift.v_half_x + n0,
                        nodes_.ax.data() + n0, drift.dt, count);
  drift_and_extrapolate(nodes_.uy.data() + n0, nodes_.vy.data() + n0, drift.v_half_y + n0,
                        nodes_.ay.data() + n0, drift.dt, count);
}

void SoilModel::keep_displacement_of_node_row(std::size_t j) {
  const std::ptrdiff_t n0 = std::ptrdiff_t(j) * (mesh_.imax + 1), n1 = n0 + (mesh_.imax + 1);
  std::copy(nodes_.ux.begin() + n0, nodes_.ux.begin() + n1, ux_prev_.begin() + n0);
  std::copy(nodes_.uy.begin() + n0, nodes_.uy.begin() + n1, uy_prev_.begin() + n0);
}

void SoilModel::element_chunk_pass(std::size_t b, bool updated_lagrangian,
                                   ElementHourglass hourglass, const ElementPassArrays& arrays,
                                   ElementFields& f, double dt, const ElementRowOutputs& out) {
  const ElementChunk& chunk = chunks_[b];
  ElementChunkScratch scratch;
  const ChunkStability stability =
      element_kinematics_chunk(updated_lagrangian, hourglass, arrays, f, chunk, scratch);
  // Constitutive update of the chunk (model.md 3).
  const StrainIncrementBlock inc{.begin = chunk.e0,
                                 .end = chunk.e0 + chunk.count,
                                 .dexx = scratch.dexx,
                                 .deyy = scratch.deyy,
                                 .dexy = scratch.dexy,
                                 .spin_dt = updated_lagrangian ? scratch.spin : nullptr,
                                 .area = area_.data(),
                                 .dt = dt};
  model_->update_stress(inc, f);
  element_forces_chunk(f, chunk, scratch, out);
  // The chunk's first inverted element (a corner Jacobian not positive, model.md 2.9), if the
  // kinematics counted any. The element that has the smallest step is found when asked
  // (critical_element), and so is the worst-shaped one (mesh_quality).
  std::int64_t inverted = -1;
  for (std::size_t k = 0; stability.not_positive > 0 && k < chunk.count; ++k) {
    if (!(element_quality(current_geometry(chunk.e0 + k)).min_jacobian > 0.0)) {
      inverted = std::int64_t(chunk.e0 + k);
      break;
    }
  }
  block_min_dt2_[b] = stability.min_dt2;
  block_inverted_[b] = inverted;
  if (arrays.measure_quality) block_quality_[b] = stability;
}

}  // namespace wheelsoil
