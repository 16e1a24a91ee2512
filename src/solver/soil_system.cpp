#include "solver/soil_system.hpp"

#include <algorithm>

namespace wheelsoil {

std::vector<DofBlock> SoilSystem::dof_blocks() {
  NodalState& s = soil_.nodes();
  const std::size_t n = soil_.node_count();
  soil_.enforce_prescribed(s.vx.data(), s.vy.data());
  std::vector<DofBlock> blocks{{"soil.x", s.ux.data(), s.vx.data(), s.ax.data(), n},
                               {"soil.y", s.uy.data(), s.vy.data(), s.ay.data(), n}};
  for (Body* body : bodies_)
    for (DofBlock& b : body->dof_blocks()) blocks.push_back(std::move(b));
  layout_ = DofLayout(blocks);
  soil_x_ = layout_.index("soil.x");
  soil_y_ = layout_.index("soil.y");
  for (Coupling* c : couplings_) c->bind(layout_);
  return blocks;
}

double SoilSystem::compute_forces(double t, double dt_since_last) {
  return with_bodies_stable_step(soil_.evaluate_forces(t, dt_since_last));
}

double SoilSystem::drift_and_compute_forces(double t, double dt,
                                            const std::vector<DofBlock>& blocks,
                                            const std::vector<const double*>& v_half) {
  for (std::size_t b = 0; b < blocks.size(); ++b)
    if (is_body_block(b))
      drift_and_extrapolate(blocks[b].d, blocks[b].v, v_half[b], blocks[b].a, dt, blocks[b].size);
  const SoilDrift drift{.v_half_x = v_half[soil_x_], .v_half_y = v_half[soil_y_], .dt = dt};
  return with_bodies_stable_step(soil_.evaluate_forces(t, dt, &drift));
}

double SoilSystem::with_bodies_stable_step(double stable) const {
  for (const Body* b : bodies_) stable = std::min(stable, b->stable_time_step());
  for (const Coupling* c : couplings_) stable = std::min(stable, c->stable_time_step());
  return stable;
}

void SoilSystem::compute_accelerations(double t, double kick_dt,
                                       const std::vector<const double*>& v_before) {
  couple_and_accelerate(t, kick_dt, v_before, nullptr, nullptr);
}

void SoilSystem::compute_accelerations_and_kick(double t, double kick_dt,
                                                const std::vector<DofBlock>& blocks,
                                                const std::vector<const double*>& v_before,
                                                const std::vector<double*>& v_half) {
  couple_and_accelerate(t, kick_dt, v_before, v_half[soil_x_], v_half[soil_y_]);
  for (std::size_t b = 0; b < blocks.size(); ++b)
    if (is_body_block(b)) kick_velocities(v_half[b], blocks[b].a, kick_dt, blocks[b].size);
}

void SoilSystem::couple_and_accelerate(double t, double kick_dt,
                                       const std::vector<const double*>& v_before, double* kicked_x,
                                       double* kicked_y) {
  for (Coupling* c : couplings_) c->couple(soil_, t, kick_dt, v_before);
  soil_.accelerations_from_forces(kick_dt, v_before[soil_x_], v_before[soil_y_], kicked_x,
                                  kicked_y);
}

void SoilSystem::correct_velocities(const std::vector<double*>& v) {
  soil_.apply_hourglass_correction(v[soil_x_], v[soil_y_]);
  for (Coupling* c : couplings_) c->after_velocity_update(soil_, v);
}

}  // namespace wheelsoil
