#pragma once
// What an explicit time integrator needs from a mechanical system (the split of MFEM: the physics
// gives forces, accelerations and a stable time step; the integrator advances the state).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "solver/dof_updates.hpp"

namespace wheelsoil {

// A named, contiguous run of degrees of freedom: displacement d, velocity v (the velocity at
// which the velocity-dependent forces are evaluated) and acceleration a.
struct DofBlock {
  std::string name;  // unique in a system: "soil.x", "soil.y", "wheel", ...
  double* d = nullptr;
  double* v = nullptr;
  double* a = nullptr;
  std::size_t size = 0;
};

// The positions of the named DofBlocks of a system in the arrays that the integrator passes to
// it. Bodies and couplings look their blocks up by name once, when they are bound to a system.
class DofLayout {
 public:
  DofLayout() = default;
  // Throws std::logic_error when two blocks have the same name (two bodies of one instance name).
  explicit DofLayout(const std::vector<DofBlock>& blocks) {
    for (const DofBlock& b : blocks) {
      if (has(b.name))
        throw std::logic_error("two degree-of-freedom blocks are named '" + b.name +
                               "': every body of a system needs a name of its own");
      names_.push_back(b.name);
    }
  }
  // Position of the block `name`; throws std::logic_error when the system has none.
  std::size_t index(std::string_view name) const {
    for (std::size_t k = 0; k < names_.size(); ++k)
      if (names_[k] == name) return k;
    throw std::logic_error("the system has no degree-of-freedom block named '" + std::string(name) +
                           "'");
  }
  bool has(std::string_view name) const {
    for (const std::string& n : names_)
      if (n == name) return true;
    return false;
  }
  std::size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
};

class ExplicitSystem {
 public:
  virtual ~ExplicitSystem() = default;
  // The degrees of freedom, in a fixed order (stable pointers for the life of the system).
  virtual std::vector<DofBlock> dof_blocks() = 0;
  // Forces for the current d and v at time t; dt_since_last: time since the previous call (0 for
  // the first). Returns the stable time step (without safety factor).
  virtual double compute_forces(double t, double dt_since_last) = 0;
  // The form of compute_forces of the central difference: first the drift of every block,
  // d[b][i] += dt v_half[b][i], and the velocity the forces are evaluated at, v[b][i] =
  // v_half[b][i] + (dt/2) a[b][i] (3.25); then compute_forces(t, dt). A system may drift each part
  // of its state in the pass that first reads it (the same operations); this default drifts
  // every block first.
  virtual double drift_and_compute_forces(double t, double dt, const std::vector<DofBlock>& blocks,
                                          const std::vector<const double*>& v_half) {
    for (std::size_t b = 0; b < blocks.size(); ++b)
      drift_and_extrapolate(blocks[b].d, blocks[b].v, v_half[b], blocks[b].a, dt, blocks[b].size);
    return compute_forces(t, dt);
  }
  // Accelerations from the forces of the last compute_forces. The next velocity update will be
  // v_new = v_before[b][i] + kick_dt * a, with v_before the integrator's velocities before that
  // update, one array per DofBlock in the order of dof_blocks(); constraints imposed at velocity
  // level (contact) use them.
  virtual void compute_accelerations(double t, double kick_dt,
                                     const std::vector<const double*>& v_before) = 0;
  // The form of compute_accelerations of the central difference: the accelerations, then the kick
  // v_half[b][i] += kick_dt a[b][i] of every block (blocks: those of dof_blocks(); v_before[b] and
  // v_half[b] are the same array, read before it is kicked). A system may do both in one pass
  // over its arrays; this default does one after the other.
  virtual void compute_accelerations_and_kick(double t, double kick_dt,
                                              const std::vector<DofBlock>& blocks,
                                              const std::vector<const double*>& v_before,
                                              const std::vector<double*>& v_half) {
    compute_accelerations(t, kick_dt, v_before);
    for (std::size_t b = 0; b < blocks.size(); ++b)
      kick_velocities(v_half[b], blocks[b].a, kick_dt, blocks[b].size);
  }
  // Correction of freshly updated velocities (hour-glass control, contact impulses), one array per
  // DofBlock.
  virtual void correct_velocities(const std::vector<double*>& v) = 0;
};

}  // namespace wheelsoil
