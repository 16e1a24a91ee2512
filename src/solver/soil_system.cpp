#include "solver/soil_system.hpp"

namespace wheelsoil {

std::vector<DofBlock> SoilSystem::dof_blocks() {
  NodalState& s = soil_.nodes();
  const std::size_t n = soil_.node_count();
  soil_.enforce_prescribed(s.vx.data(), s.vy.data());
  std::vector<DofBlock> blocks{{s.ux.data(), s.vx.data(), s.ax.data(), n},
                               {s.uy.data(), s.vy.data(), s.ay.data(), n}};
  if (coupling_)
    for (const DofBlock& b : coupling_->dof_blocks()) blocks.push_back(b);
  return blocks;
}

void SoilSystem::compute_accelerations(double t, double kick_dt,
                                       const std::vector<const double*>& v_before) {
  if (coupling_) coupling_->couple(soil_, t, kick_dt, v_before);
  soil_.accelerations_from_forces(kick_dt, v_before[0], v_before[1]);
}

void SoilSystem::correct_velocities(const std::vector<double*>& v) {
  soil_.apply_hourglass_correction(v[0], v[1]);
  if (coupling_) coupling_->after_velocity_update(soil_, v);
}

}  // namespace wheelsoil
