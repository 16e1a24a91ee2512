#pragma once
// What an explicit time integrator needs from a mechanical system (MFEM-style split: the physics
// gives forces, accelerations and a stable time step; the integrator advances the state).
#include <cstddef>
#include <vector>

namespace wheelsoil {

// A contiguous run of degrees of freedom: displacement d, velocity v (the velocity at which the
// velocity-dependent forces are evaluated) and acceleration a.
struct DofBlock {
  double* d = nullptr;
  double* v = nullptr;
  double* a = nullptr;
  std::size_t size = 0;
};

class ExplicitSystem {
 public:
  virtual ~ExplicitSystem() = default;
  // The degrees of freedom, in a fixed order (stable pointers for the life of the system).
  virtual std::vector<DofBlock> dof_blocks() = 0;
  // Forces for the current d and v at time t; dt_since_last: time since the previous call (0 for
  // the first). Returns the stable time step (without safety factor).
  virtual double compute_forces(double t, double dt_since_last) = 0;
  // Accelerations from the forces of the last compute_forces. The next velocity update will be
  // v_new = v_before[b][i] + kick_dt * a, with v_before the integrator's velocities before that
  // update; constraints imposed at velocity level (contact) use them.
  virtual void compute_accelerations(double t, double kick_dt,
                                     const std::vector<const double*>& v_before) = 0;
  // Correction of freshly updated velocities (hour-glass control), one array per DofBlock.
  virtual void correct_velocities(const std::vector<double*>& v) = 0;
};

}  // namespace wheelsoil
